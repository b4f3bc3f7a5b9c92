#include <rbpf/annealed_ga/AnnealedGaFilter.h>
#include <rbpf/annealed_ga/Diagnostics.h>
#include <rbpf/core/Errors.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/io/Source.h>
#include "Datasets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

const std::string kAces = rbpf::test::radish("aces.clf.gz");

/// annealed-ga at 8 particles with `seed`, its defaults but for `settings` (name, value).
filter::EngineConfig acesConfig(std::uint64_t seed,
                                const std::vector<std::pair<std::string, std::string>>& settings) {
    filter::EngineConfig config;
    config.particles = 8;
    config.seed = seed;
    config.params = ParamSet(annealedGaParamSpecs());
    for (const auto& [name, value] : settings) config.params.setFromText(name, value, name);
    return config;
}

struct RunResult {
    std::vector<TimedPose> path;
    std::size_t ga_rounds = 0, resamplings = 0, failures = 0, updates = 0;
};

RunResult run(const std::string& mode, std::uint64_t seed, std::size_t steps) {
    auto engine = makeAnnealedGaEngine(acesConfig(seed, {{"mode", mode}}));
    auto source = io::openSource(kAces);
    RunResult r;
    for (std::size_t i = 0; i < steps; ++i) {
        const auto step = source->next();
        if (!step) break;
        const filter::StepStats s = engine->process(*step);
        EXPECT_EQ(s.particles, 8u);
        EXPECT_LE(s.match_failures, 8u);
        if (!(s.flags & (filter::StepStats::kSkipped | filter::StepStats::kEmptyScan)) && i > 0) {
            ++r.updates;
            EXPECT_GE(s.n_eff, 1.0);
            EXPECT_LE(s.n_eff, 8.0);
            const double alpha = s.diagnostic(diag::kAlphaMean);
            EXPECT_TRUE(std::isfinite(alpha));
            EXPECT_GE(alpha, 0.02);
            EXPECT_LE(alpha, 1.0);
        }
        if (s.diagnostic(diag::kGaRound) == 1.0) {
            ++r.ga_rounds;
            EXPECT_GT(s.diagnostic(diag::kClassHigh), 0.0);
            EXPECT_EQ(s.diagnostic(diag::kClassHigh) + s.diagnostic(diag::kClassMedium) +
                          s.diagnostic(diag::kClassLow),
                      8.0);
        }
        r.resamplings += s.resampled ? 1 : 0;
        r.failures += s.match_failures;
    }
    // Weights stay a distribution after the GA.
    const auto snap = engine->snapshot();
    double sum = 0.0;
    for (const auto& p : snap->particles) sum += p.weight;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    r.path = snap->best_path;
    return r;
}

bool samePath(const std::vector<TimedPose>& a, const std::vector<TimedPose>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t != b[i].t || a[i].pose.x != b[i].pose.x || a[i].pose.y != b[i].pose.y ||
            a[i].pose.theta != b[i].pose.theta)
            return false;
    return true;
}

TEST(AnnealedGaEngine, SameSeedSamePathBothModes) {
    for (const std::string mode : {"P", "S"}) {
        const RunResult a = run(mode, 5, 80);
        const RunResult b = run(mode, 5, 80);
        const RunResult c = run(mode, 6, 80);
        ASSERT_EQ(a.path.size(), 80u);
        EXPECT_TRUE(samePath(a.path, b.path)) << "mode " << mode;
        EXPECT_FALSE(samePath(a.path, c.path)) << "mode " << mode;
        EXPECT_GT(a.updates, 30u);
        EXPECT_GT(a.ga_rounds, 0u) << "mode " << mode;
        std::printf("mode %s: %zu updates, %zu GA rounds, %zu systematic, %zu match failures\n",
                    mode.c_str(), a.updates, a.ga_rounds, a.resamplings, a.failures);
        if (mode == "S") {
            EXPECT_EQ(a.ga_rounds, a.resamplings);
        }
    }
}

struct WeightingRun {
    std::size_t updates = 0, skipped = 0, ga_rounds = 0;
    double n_eff_sum = 0.0;
    double tempering_min = 1.0;
};

WeightingRun runWeighting(const std::string& temper_cess, std::size_t steps) {
    auto engine = makeAnnealedGaEngine(acesConfig(4, {{"temper_cess", temper_cess}}));
    auto source = io::openSource(kAces);
    WeightingRun r;
    for (std::size_t i = 0; i < steps; ++i) {
        const auto step = source->next();
        if (!step) break;
        const filter::StepStats s = engine->process(*step);
        if (i == 0) continue;
        if (s.flags & filter::StepStats::kSkipped) {
            ++r.skipped;
            continue;
        }
        ++r.updates;
        r.n_eff_sum += s.n_eff;
        r.ga_rounds += s.diagnostic(diag::kGaRound) == 1.0 ? 1 : 0;
        if (temper_cess == "0") {
            EXPECT_TRUE(std::isnan(s.tempering)) << "step " << i;
        } else {
            EXPECT_GT(s.tempering, 0.0) << "step " << i;
            EXPECT_LE(s.tempering, 1.0) << "step " << i;
            r.tempering_min = std::min(r.tempering_min, s.tempering);
        }
    }
    return r;
}

TEST(AnnealedGaEngine, DefaultsUpdateOnEveryMovingScanAndTemperTheWeights) {
    const ParamSet ps(annealedGaParamSpecs());
    EXPECT_DOUBLE_EQ(ps.getDouble("linear_update"), 0.05);
    EXPECT_DOUBLE_EQ(ps.getDouble("angular_update"), 0.025);
    EXPECT_DOUBLE_EQ(ps.getDouble("temper_cess"), 0.9);
    const std::size_t n = 60;
    const WeightingRun on = runWeighting("0.9", n), off = runWeighting("0", n);
    std::printf(
        "aces, %zu scans: %zu updates; GA rounds %zu tempered, %zu untempered; mean "
        "N_eff %.2f / %.2f of 8; smallest exponent %.4f\n",
        n, on.updates, on.ga_rounds, off.ga_rounds, on.n_eff_sum / on.updates,
        off.n_eff_sum / off.updates, on.tempering_min);
    // aces' scans are 0.7 m apart: every one of them is an update.
    EXPECT_EQ(on.skipped, 0u);
    EXPECT_EQ(on.updates, n - 1);
    // The raw increments collapse the weights; tempered, the GA is needed far less often.
    EXPECT_LT(on.tempering_min, 0.5);
    EXPECT_GT(on.n_eff_sum, 1.3 * off.n_eff_sum);
    EXPECT_LT(2 * on.ga_rounds, off.ga_rounds);
}

TEST(AnnealedGaEngine, RejectsInconsistentAlphaBounds) {
    filter::EngineConfig config;
    config.params = ParamSet(annealedGaParamSpecs());
    config.params.setFromText("alpha_min", "0.7", "alpha_min");
    try {
        makeAnnealedGaEngine(config);
        FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("alpha_min"), std::string::npos) << e.what();
    }
}

TEST(AnnealedGaEngine, ParamSpecsCoverSectionTwelve) {
    const ParamSet ps(annealedGaParamSpecs());
    EXPECT_EQ(ps.getString("mode"), "S");  // docs/TUNING.md; P is the paper's method
    EXPECT_EQ(ps.getString("alpha_schedule"), "quality");
    EXPECT_EQ(ps.getString("proposal_form"), "linear");
    EXPECT_DOUBLE_EQ(ps.getDouble("alpha_max"), 0.6);
    EXPECT_DOUBLE_EQ(ps.getDouble("alpha_min"), 0.02);
    EXPECT_DOUBLE_EQ(ps.getDouble("alpha_gamma"), 0.9);
    EXPECT_DOUBLE_EQ(ps.getDouble("grid_linear_range"), 0.05);
    EXPECT_DOUBLE_EQ(ps.getDouble("grid_angular_step"), 0.025);
    EXPECT_DOUBLE_EQ(ps.getDouble("mutation_kappa"), 1.5);
    EXPECT_DOUBLE_EQ(ps.getDouble("ga_pm_floor"), 0.005);
    EXPECT_DOUBLE_EQ(ps.getDouble("beta"), 0.5);
    ParamSet set(annealedGaParamSpecs());
    set.setFromText("alpha", "0", "alpha");  // the GMapping-style ablation
    set.setFromText("alpha_schedule", "constant", "alpha_schedule");
    EXPECT_EQ(annealedGaParamsFrom(set).proposal.alpha, 0.0);
    EXPECT_THROW(set.setFromText("mode", "Q", "mode"), ConfigError);
}

TEST(AnnealedGaEngine, DrawsDefaultsTo16AndIsChecked) {
    ParamSet set(annealedGaParamSpecs());
    EXPECT_EQ(annealedGaParamsFrom(set).proposal.draws, 16);
    set.setFromText("draws", "1", "draws");  // the paper's single draw
    EXPECT_EQ(annealedGaParamsFrom(set).proposal.draws, 1);
    for (const char* bad : {"0", "1025", "2.5"}) {
        try {
            set.setFromText("draws", bad, "--set draws");
            FAIL() << "draws = " << bad << " was accepted";
        } catch (const ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find("draws"), std::string::npos) << e.what();
        }
    }
}

struct TrackedRun {
    std::vector<TimedPose> path;
    std::vector<bool> skipped;
};

TrackedRun runAces(bool track_skipped, std::size_t steps) {
    // GMapping's thresholds, so that aces has skipped scans to track.
    const filter::EngineConfig config =
        acesConfig(3, {{"track_skipped", track_skipped ? "true" : "false"},
                       {"linear_update", "1"},
                       {"angular_update", "0.5"}});
    EXPECT_EQ(annealedGaParamsFrom(config.params).proposal.track_skipped, track_skipped);
    auto engine = makeAnnealedGaEngine(config);
    auto source = io::openSource(kAces);
    TrackedRun r;
    for (std::size_t i = 0; i < steps; ++i) {
        const auto step = source->next();
        if (!step) break;
        r.skipped.push_back((engine->process(*step).flags & filter::StepStats::kSkipped) != 0);
    }
    r.path = engine->snapshot()->best_path;
    return r;
}

TEST(AnnealedGaEngine, TrackSkippedMatchesSkippedScansAndLeavesTheFilterAlone) {
    const std::size_t n = 200;
    const TrackedRun off = runAces(false, n), on = runAces(true, n);
    const auto ref = eval::readTrajectory(std::string(RBPF_DATASETS_DIR) + "/radish/aces.ref.txt");
    ASSERT_EQ(off.path.size(), n);
    ASSERT_EQ(on.path.size(), n);
    ASSERT_GE(ref.size(), n);
    // The heading change from the previous scan against the reference's (GMapping-corrected),
    // in degrees, over the skipped scans only.
    const auto turnError = [&](const std::vector<TimedPose>& path, std::size_t k) {
        const double d = wrapAngle((path[k].pose.theta - path[k - 1].pose.theta) -
                                   (ref[k].pose.theta - ref[k - 1].pose.theta));
        return std::fabs(d) * 180.0 / M_PI;
    };
    double err_off = 0.0, err_on = 0.0;
    std::size_t skipped = 0, moved = 0;
    for (std::size_t k = 1; k < n; ++k) {
        ASSERT_NEAR(ref[k].t, off.path[k].t, 1e-3);
        ASSERT_EQ(on.skipped[k], off.skipped[k]);
        const Pose2 &a = on.path[k].pose, &b = off.path[k].pose;
        if (!off.skipped[k]) {
            // Updates are untouched: the same draws, weights and maps give the same poses.
            EXPECT_EQ(a.x, b.x) << "step " << k;
            EXPECT_EQ(a.y, b.y) << "step " << k;
            EXPECT_EQ(a.theta, b.theta) << "step " << k;
            continue;
        }
        ++skipped;
        moved += (a.x != b.x || a.y != b.y || a.theta != b.theta) ? 1 : 0;
        err_off += turnError(off.path, k);
        err_on += turnError(on.path, k);
    }
    err_off /= static_cast<double>(skipped);
    err_on /= static_cast<double>(skipped);
    std::printf(
        "aces, %zu skipped scans of %zu (%zu moved): heading error %.2f deg by odometry, "
        "%.2f deg matched\n",
        skipped, n, moved, err_off, err_on);
    EXPECT_GE(skipped, 15u);
    EXPECT_GE(moved, skipped - 2);
    // Seeds 1-20 of the full log give ratios of 0.23-0.43.
    EXPECT_LT(err_on, 0.6 * err_off);
}

}  // namespace
}  // namespace rbpf::annealed_ga

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>
#include <rbpf/filter/BasicFilter.h>
#include <rbpf/filter/RbpfEngine.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/mrpt/Grids.h>

#include <gtest/gtest.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using namespace rbpf::filter;
using rbpf::Pose2;

namespace {

struct Segment {
    double x0, y0, x1, y1;
};

// A 12 m x 3 m corridor with a few notches, so the along-corridor position is observable.
std::vector<Segment> corridor() {
    std::vector<Segment> w{
        {0, -1.5, 12, -1.5}, {0, 1.5, 12, 1.5}, {0, -1.5, 0, 1.5}, {12, -1.5, 12, 1.5}};
    for (double cx : {2.5, 5.5, 8.5}) {
        w.push_back({cx, 1.5, cx, 1.1});
        w.push_back({cx, 1.1, cx + 0.6, 1.1});
        w.push_back({cx + 0.6, 1.1, cx + 0.6, 1.5});
    }
    for (double cx : {4.0, 7.0, 10.0}) {
        w.push_back({cx, -1.5, cx, -1.2});
        w.push_back({cx, -1.2, cx + 0.4, -1.2});
        w.push_back({cx + 0.4, -1.2, cx + 0.4, -1.5});
    }
    return w;
}

double castRay(const std::vector<Segment>& world, double ox, double oy, double a) {
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : world) {
        const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
        const double den = dx * ey - dy * ex;
        if (std::fabs(den) < 1e-12) continue;
        const double t = ((s.x0 - ox) * ey - (s.y0 - oy) * ex) / den;
        const double u = ((s.x0 - ox) * dy - (s.y0 - oy) * dx) / den;
        if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    return best;
}

struct Recording {
    std::vector<rbpf::io::Step> steps;
    std::vector<Pose2> truth;
};

// 90 steps of 0.1 m along the corridor; odometry over-reads distance by 5 % and drifts
// 0.04 rad per metre to the left.
Recording simulate() {
    const auto world = corridor();
    Recording run;
    Pose2 truth{1.0, 0.0, 0.0}, odo = truth;
    for (int k = 0; k < 90; ++k) {
        if (k > 0) {
            const double th = 0.1 * std::sin(k / 10.0);
            const Pose2 next{truth.x + 0.1 * std::cos(th), truth.y + 0.1 * std::sin(th), th};
            const Pose2 u = next.ominus(truth);
            odo = odo.oplus({u.x * 1.05, u.y, u.theta + 0.004});
            truth = next;
        }
        rbpf::io::Step s;
        s.index = static_cast<std::size_t>(k);
        s.timestamp = 100.0 + 0.2 * k;
        s.odometry = odo;
        s.has_odometry = true;
        s.scan.timestamp = s.timestamp;
        s.scan.angle_min = static_cast<float>(-M_PI / 2);
        s.scan.angle_increment = static_cast<float>(M_PI / 180);
        s.scan.max_range = 8.0f;
        for (int b = 0; b <= 180; ++b) {
            const double r = castRay(world, truth.x, truth.y, truth.theta + s.scan.angle(b));
            const bool ok = r < 8.0;
            s.scan.ranges.push_back(static_cast<float>(ok ? r : 8.0));
            s.scan.valid.push_back(ok ? 1 : 0);
        }
        run.steps.push_back(std::move(s));
        run.truth.push_back(truth);
    }
    return run;
}

EngineConfig config(std::uint64_t seed, std::size_t particles = 30) {
    EngineConfig c;
    c.particles = particles;
    c.seed = seed;
    c.params = rbpf::ParamSet(basicFilterParams());
    // Update every 0.5 m of the 0.1 m steps (the defaults, 1 m / 0.5 rad, suit the radish logs).
    c.params.setFromText("linear_update", "0.5", "linear_update");
    c.params.setFromText("angular_update", "0.25", "angular_update");
    return c;
}

double dist(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

TEST(RbpfParams, CommonParamsRoundTripAndNameTheKey) {
    rbpf::ParamSet ps(rbpfCommonParams());
    ps.setFromText("lf_std_hit", "0.2", "filter.params.lf_std_hit");
    ps.setFromText("lf_decimation", "4", "filter.params.lf_decimation");
    const RbpfParams p = fromParamSet(ps);
    EXPECT_DOUBLE_EQ(p.likelihood.std_hit, 0.2);
    EXPECT_EQ(p.likelihood.decimation, 4);
    EXPECT_DOUBLE_EQ(p.resolution, 0.05);
    EXPECT_DOUBLE_EQ(p.beta, 0.5);
    EXPECT_DOUBLE_EQ(p.motion.srt, 0.2);
    try {
        ps.setFromText("beta", "2", "filter.params.beta");
        FAIL() << "beta = 2 must be rejected";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("filter.params.beta"), std::string::npos);
    }
}

TEST(BasicEngine, MapsASyntheticCorridorAndBeatsOdometry) {
    const Recording run = simulate();
    auto engine = makeBasicEngine(config(3));
    std::size_t skipped = 0, resampled = 0, updates = 0;
    double sq = 0.0;
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        const StepStats s = engine->process(run.steps[k]);
        EXPECT_EQ(s.index, k);
        EXPECT_EQ(s.particles, 30u);
        EXPECT_GE(s.distinct_ancestors, 1u);
        EXPECT_LE(s.distinct_ancestors, 30u);
        if (s.flags & StepStats::kSkipped) {
            ++skipped;
            EXPECT_TRUE(std::isnan(s.n_eff));
        } else if (k > 0) {
            ++updates;
            EXPECT_GE(s.n_eff, 1.0);
            EXPECT_LE(s.n_eff, 30.0);
        }
        resampled += s.resampled ? 1 : 0;
        sq += std::pow(dist(s.best_pose, run.truth[k]), 2);
    }
    const double rmse = std::sqrt(sq / run.steps.size());
    const auto snap = engine->snapshot();
    ASSERT_TRUE(snap->map);
    ASSERT_EQ(snap->best_path.size(), run.steps.size());
    ASSERT_EQ(snap->odometry.size(), run.steps.size());
    ASSERT_EQ(snap->particles.size(), 30u);
    EXPECT_EQ(snap->step, run.steps.size());
    double wsum = 0;
    for (const auto& p : snap->particles) wsum += p.weight;
    EXPECT_NEAR(wsum, 1.0, 1e-9);

    const Pose2 end = snap->best_path.back().pose, truth_end = run.truth.back();
    const double odo_err = dist(snap->odometry.back().pose, truth_end);
    std::cout << "updates " << updates << " skipped " << skipped << " resampled " << resampled
              << " path RMSE " << rmse << " m; end error " << dist(end, truth_end)
              << " m (odometry " << odo_err << " m), heading error "
              << rbpf::wrapAngle(end.theta - truth_end.theta) << " rad\n";
    EXPECT_EQ(updates + skipped + 1, run.steps.size());
    EXPECT_GE(updates, 15u);  // 0.5 m linear_update, 0.1 m per step
    EXPECT_LE(updates, 19u);
    EXPECT_GT(resampled, 0u);
    EXPECT_GT(odo_err, 1.0) << "the test needs a drifting odometry";
    EXPECT_LT(dist(end, truth_end), 0.45);
    EXPECT_LT(std::fabs(rbpf::wrapAngle(end.theta - truth_end.theta)), 0.05);
    EXPECT_LT(rmse, 0.3);

    // The map: the corridor centre free, its side wall occupied (MRPT cells hold p(free)).
    const auto grid = rbpf::map::toMrptGrid(*snap->map);
    EXPECT_GT(grid->getPos(6.0f, 0.0f), 0.7f);
    float wall = 1.0f;
    for (float y = 1.2f; y < 1.8f; y += 0.05f) wall = std::min(wall, grid->getPos(7.0f, y));
    EXPECT_LT(wall, 0.4f) << "the side wall at y = 1.5 m (+-0.3 m of drift)";

    // Shared tiles are counted once: far less than 30 independent copies.
    const auto* rbpf_engine = dynamic_cast<const RbpfEngine*>(engine.get());
    ASSERT_NE(rbpf_engine, nullptr);
    const MemoryStats m = engine->memory();
    const double one_map = double(rbpf_engine->particles()[0].map.bytes());
    EXPECT_GT(m.map_bytes_per_particle, 0.0);
    EXPECT_LT(m.map_bytes_total, 0.5 * 30 * one_map);
    EXPECT_NEAR(m.map_bytes_per_particle * 30, m.map_bytes_total, 1e-6);
}

TEST(BasicEngine, SameSeedSameStateWhateverTheThreadCount) {
    const Recording run = simulate();
    // The whole filter state (every particle's pose, weight, map and path) as bytes.
    auto finalState = [&](std::uint64_t seed, const char* threads) {
        EngineConfig c = config(seed, 12);
        c.params.setFromText("threads", threads, "threads");
        auto e = makeBasicEngine(c);
        for (const auto& s : run.steps) e->process(s);
        rbpf::BinaryWriter out;
        e->writeState(out);
        return out.take();
    };
    const std::string one = finalState(9, "1");
    // 0: one per core; 12: one per particle; 16: more threads than particles.
    for (const char* threads : {"2", "2", "3", "5", "0", "12", "16"})
        EXPECT_TRUE(finalState(9, threads) == one) << threads << " threads: another state";
    EXPECT_FALSE(finalState(10, "2") == one) << "another seed must give another state";
}

TEST(BasicEngine, EmptyScanOnlyMovesParticles) {
    Recording run = simulate();
    auto e = makeBasicEngine(config(1, 5));
    e->process(run.steps[0]);
    rbpf::io::Step empty = run.steps[10];
    std::fill(empty.scan.valid.begin(), empty.scan.valid.end(), 0);
    std::fill(empty.scan.ranges.begin(), empty.scan.ranges.end(), 0.0f);
    const StepStats s = e->process(empty);
    EXPECT_TRUE(s.flags & StepStats::kEmptyScan);
    EXPECT_NEAR(s.best_pose.x, run.steps[10].odometry.x, 1e-9);
    EXPECT_EQ(e->snapshot()->best_path.size(), 2u);
}

// 10^4 steps back and forth along the corridor (2000 weight updates): the log-weights never
// underflow to a distribution of NaNs, N_eff stays in [1, N], the robot stays in the corridor.
TEST(BasicEngine, TenThousandStepsKeepAFiniteDistributionAndTheRobotInTheCorridor) {
    const Recording one_way = simulate();  // 90 steps of 0.1 m
    auto e = makeBasicEngine(config(2, 4));
    std::size_t updates = 0;
    for (std::size_t k = 0; k < 10000; ++k) {
        // There and back: the odometry and scans of the recording, played forwards then backwards.
        const std::size_t lap = k / one_way.steps.size(), at = k % one_way.steps.size();
        rbpf::io::Step step = one_way.steps[lap % 2 == 0 ? at : one_way.steps.size() - 1 - at];
        step.index = k;
        step.timestamp = step.scan.timestamp = 100.0 + 0.2 * static_cast<double>(k);
        const StepStats s = e->process(step);
        if (k == 0 || (s.flags & StepStats::kSkipped)) continue;  // step 0 only starts the map
        ++updates;
        ASSERT_TRUE(std::isfinite(s.n_eff)) << "step " << k;
        ASSERT_GE(s.n_eff, 1.0 - 1e-9) << "step " << k;
        ASSERT_LE(s.n_eff, 4.0 + 1e-9) << "step " << k;
    }
    EXPECT_GT(updates, 1000u);
    const auto snap = e->snapshot();
    double sum = 0.0;
    for (const auto& p : snap->particles) {
        ASSERT_TRUE(std::isfinite(p.weight));
        ASSERT_TRUE(std::isfinite(p.pose.x) && std::isfinite(p.pose.y));
        sum += p.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    const Pose2 end = snap->best_path.back().pose;
    EXPECT_GT(end.x, -0.5);
    EXPECT_LT(end.x, 12.5);
    EXPECT_LT(std::fabs(end.y), 2.0);
}

// A log whose first records carry no odometry (a driver that starts late): those steps are
// flagged, the filter holds still on them and carries on once odometry arrives.
TEST(BasicEngine, FirstStepsWithoutOdometryAreFlaggedAndHarmless) {
    Recording run = simulate();
    for (std::size_t k = 0; k < 3; ++k) {
        run.steps[k].has_odometry = false;
        run.steps[k].odometry = Pose2{};
    }
    auto e = makeBasicEngine(config(3, 5));
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        const StepStats s = e->process(run.steps[k]);
        EXPECT_EQ((s.flags & StepStats::kNoOdometry) != 0, k < 3) << "step " << k;
        ASSERT_TRUE(std::isfinite(s.best_pose.x) && std::isfinite(s.best_pose.theta)) << k;
    }
    const auto snap = e->snapshot();
    EXPECT_EQ(snap->best_path.size(), run.steps.size());
    // From the first step with odometry on, the path travels as the robot did, no worse than
    // the odometry (5 % long, drifting) does.
    const auto error = [&](const Pose2& from, const Pose2& to) {
        const Pose2 moved = to.ominus(from), truly = run.truth.back().ominus(run.truth[3]);
        return std::hypot(moved.x - truly.x, moved.y - truly.y);
    };
    const double filter_error = error(snap->best_path[3].pose, snap->best_path.back().pose);
    const double odometry_error = error(run.steps[3].odometry, run.steps.back().odometry);
    EXPECT_LE(filter_error, odometry_error + 0.05) << "odometry " << odometry_error;
}

TEST(BasicEngine, RestoredStateReplaysToTheSamePath) {
    const Recording run = simulate();
    auto e = makeBasicEngine(config(4, 12));
    std::shared_ptr<const rbpf::filter::EngineState> at40;
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        e->process(run.steps[k]);
        if (k == 40) at40 = e->saveState();
    }
    ASSERT_TRUE(at40);
    const auto first = e->snapshot()->best_path;

    e->restoreState(*at40);
    EXPECT_EQ(e->snapshot()->step, 41u);
    for (std::size_t k = 41; k < run.steps.size(); ++k) e->process(run.steps[k]);
    const auto again = e->snapshot()->best_path;
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].pose.x, again[i].pose.x) << i;
        EXPECT_EQ(first[i].pose.theta, again[i].pose.theta) << i;
    }
}

TEST(BasicEngine, RejectsAStateOfAnotherParticleCount) {
    const Recording run = simulate();
    auto a = makeBasicEngine(config(4, 12));
    auto b = makeBasicEngine(config(4, 5));
    a->process(run.steps[0]);
    EXPECT_THROW(b->restoreState(*a->saveState()), rbpf::RuntimeError);
}

namespace {

/// The motion-model proposal, plus a refine() that puts every particle at the true pose of a
/// skipped scan; it records what the engine hands it (threads = 1, so plain members do).
class TruthRefiner : public MotionProposal {
   public:
    TruthRefiner(const std::vector<Pose2>& truth, bool on) : truth_(truth), on_(on) {}
    bool refines() const override { return on_; }
    bool refine(const StepContext& ctx, const Particle& p, Pose2& pose) const override {
        ++refine_calls;
        // The guess: the particle's pose so far moved by this scan's odometry.
        const Pose2 inc = ctx.step->odometry.ominus(last_odometry);
        const Pose2 expect = p.tracked ? p.track.oplus(inc) : p.pose.oplus(ctx.u);
        bad_guesses += std::hypot(pose.x - expect.x, pose.y - expect.y) > 1e-9 ? 1 : 0;
        pose = truth_[ctx.step_index];
        return true;
    }
    void propose(const StepContext& ctx, Particle& p, Random& rng) const override {
        // After refined scans the update still predicts from x_{t-1} and the odometry.
        if (p.tracked) ++tracked_at_update;
        MotionProposal::propose(ctx, p, rng);
    }
    const std::vector<Pose2>& truth_;
    bool on_;
    mutable std::size_t refine_calls = 0, bad_guesses = 0, tracked_at_update = 0;
    Pose2 last_odometry;  ///< set by the test before each Step
};

}  // namespace

TEST(RbpfEngine, RefinedSkippedScansMovePosesButNotWeightsOrTheFilter) {
    const Recording run = simulate();
    EngineConfig c = config(9, 6);
    c.params.setFromText("threads", "1", "threads");
    const RbpfParams params = fromParamSet(c.params);
    auto* refiner = new TruthRefiner(run.truth, true);
    RbpfEngine tracked(params, 6, 9, std::unique_ptr<Proposal>(refiner),
                       std::make_unique<SystematicResampler>(params.beta));
    auto plain = makeBasicEngine(c);  // the same filter without refine()

    std::size_t skipped = 0, updates_after_skips = 0;
    bool after_skip = false;
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        std::vector<double> w_before;
        for (const auto& p : tracked.particles()) w_before.push_back(p.log_weight);
        refiner->last_odometry = k > 0 ? run.steps[k - 1].odometry : Pose2{};
        const StepStats s = tracked.process(run.steps[k]);
        const StepStats b = plain->process(run.steps[k]);
        if (s.flags & StepStats::kSkipped) {
            ++skipped;
            after_skip = true;
            EXPECT_EQ(s.best_pose.x, run.truth[k].x) << "step " << k;
            EXPECT_EQ(s.best_pose.theta, run.truth[k].theta) << "step " << k;
            for (std::size_t i = 0; i < w_before.size(); ++i)
                EXPECT_EQ(tracked.particles()[i].log_weight, w_before[i]) << "step " << k;
        } else {
            // Updates are the basic filter's, draw for draw: refine() touched only the path.
            EXPECT_EQ(s.best_pose.x, b.best_pose.x) << "step " << k;
            EXPECT_EQ(s.best_pose.y, b.best_pose.y) << "step " << k;
            EXPECT_EQ(s.best_pose.theta, b.best_pose.theta) << "step " << k;
            for (const auto& p : tracked.particles()) EXPECT_FALSE(p.tracked) << "step " << k;
            if (k > 0 && after_skip) ++updates_after_skips;
            after_skip = false;
        }
    }
    EXPECT_GT(skipped, 50u);
    EXPECT_GT(updates_after_skips, 10u);
    EXPECT_EQ(refiner->refine_calls, 6 * skipped);
    EXPECT_EQ(refiner->bad_guesses, 0u);
    EXPECT_EQ(refiner->tracked_at_update, 6 * updates_after_skips);
    const auto path = tracked.snapshot()->best_path;
    ASSERT_EQ(path.size(), run.steps.size());
    EXPECT_EQ(path[3].pose.x, run.truth[3].x)
        << "step 3 was skipped: the path keeps the refined pose";

    // refines() false: refine() is never called and the path is the basic filter's exactly.
    auto* idle = new TruthRefiner(run.truth, false);
    RbpfEngine untracked(params, 6, 9, std::unique_ptr<Proposal>(idle),
                         std::make_unique<SystematicResampler>(params.beta));
    for (const auto& step : run.steps) untracked.process(step);
    EXPECT_EQ(idle->refine_calls, 0u);
    const auto a = untracked.snapshot()->best_path, b = plain->snapshot()->best_path;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].pose.x, b[k].pose.x) << "step " << k;
        EXPECT_EQ(a[k].pose.theta, b[k].pose.theta) << "step " << k;
    }
}

TEST(BasicEngine, ResampledCopiesTakeOneInsertAndHoldTheCellsTheirOwnWouldGive) {
    const Recording run = simulate();
    EngineConfig c = config(3, 20);
    c.params.setFromText("threads", "2", "threads");
    const RbpfParams params = fromParamSet(c.params);
    auto engine = makeBasicEngine(c);
    auto* rbpf_engine = dynamic_cast<RbpfEngine*>(engine.get());
    ASSERT_NE(rbpf_engine, nullptr);
    std::size_t copies_checked = 0;
    for (const auto& step : run.steps) {
        const std::vector<Particle> before = rbpf_engine->particles();
        const StepStats stats = engine->process(step);
        if (stats.flags & StepStats::kSkipped) continue;
        const auto& after = rbpf_engine->particles();
        for (std::size_t i = 0; i < after.size(); ++i) {
            // Each particle's map is its ancestor's map with this scan inserted at its pose.
            rbpf::map::TiledGrid expected = before[after[i].ancestor].map;
            double usable = 0.0;
            for (const double r :
                 {params.max_usable_range, static_cast<double>(step.scan.max_usable_range),
                  static_cast<double>(step.scan.max_range)})
                if (r > 0.0) usable = usable > 0.0 ? std::min(usable, r) : r;
            expected.insertScan(after[i].pose, step.scan.sensor_pose, step.scan.ranges,
                                step.scan.valid, step.scan.angle_min, step.scan.angle_increment,
                                usable, step.scan.max_range, params.occupancy);
            int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
            ASSERT_TRUE(expected.bounds(x0, y0, x1, y1));
            bool same = true;
            for (int y = y0 - 32; y < y1 + 32 && same; ++y)
                for (int x = x0 - 32; x < x1 + 32 && same; ++x)
                    same = expected.raw(x, y) == after[i].map.raw(x, y);
            EXPECT_TRUE(same) << "step " << step.index << ", particle " << i;
            // Copies of one ancestor at one pose: one insert, whose tiles they share.
            for (std::size_t j = 0; j < i; ++j)
                if (after[j].ancestor == after[i].ancestor && after[j].pose.x == after[i].pose.x &&
                    after[j].pose.y == after[i].pose.y &&
                    after[j].pose.theta == after[i].pose.theta) {
                    EXPECT_EQ(after[j].map.contentId(), after[i].map.contentId());
                    const int cx = after[i].map.cellX(after[i].pose.x);
                    const int cy = after[i].map.cellY(after[i].pose.y);
                    EXPECT_TRUE(after[i].map.sharesTileWith(after[j].map, cx, cy));
                    ++copies_checked;
                    break;
                }
        }
    }
    EXPECT_GT(copies_checked, 20u) << "the basic filter's resampling makes copies";
}

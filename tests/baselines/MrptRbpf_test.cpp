// The mrpt-rbpf adapter: configuration from MRPT's shipped .ini and from parameters, errors,
// and the engine contract on the first scans of aces.
#include "Datasets.h"
#include "TempDir.h"

#include <MrptRbpfConfig.h>
#include <MrptRbpfEngine.h>

#include <rbpf/core/Errors.h>
#include <rbpf/io/Source.h>

#include <rbpf/map/GridCells.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mr = rbpf::mrpt_rbpf;
namespace fs = std::filesystem;
using mrpt::bayes::CParticleFilter;
using mrpt::maps::COccupancyGridMap2D;
using rbpf::test::TempDir;

namespace {

const std::string kShippedIni =
    "/usr/share/mrpt/config_files/rbpf-slam/gridmapping_optimal_sampling.ini";
const std::string kAces = rbpf::test::radish("aces.clf.gz");

rbpf::filter::EngineConfig configWith(std::size_t particles,
                                      const std::vector<std::pair<std::string, std::string>>& kv) {
    rbpf::filter::EngineConfig c;
    c.particles = particles;
    c.seed = 5;
    c.params = rbpf::ParamSet(mr::mrptRbpfParams());
    for (const auto& [k, v] : kv) c.params.setFromText(k, v, "filter.params." + k);
    return c;
}

const COccupancyGridMap2D::TMapDefinition* gridDefinition(const mr::MrptRbpfConfig& c) {
    for (const auto& def : c.options.mapsInitializers)
        if (auto g = dynamic_cast<const COccupancyGridMap2D::TMapDefinition*>(def.get())) return g;
    return nullptr;
}

std::vector<rbpf::io::Step> firstSteps(std::size_t n) {
    auto src = rbpf::io::openSource(kAces);
    std::vector<rbpf::io::Step> steps;
    while (steps.size() < n) {
        auto s = src->next();
        if (!s) break;
        steps.push_back(std::move(*s));
    }
    return steps;
}

}  // namespace

TEST(MrptRbpfConfig, ReadsTheShippedIniAsRbpfSlamDoes) {
    const auto c = mr::makeMrptRbpfConfig(configWith(30, {{"ini_file", kShippedIni}}));
    const auto& pf = c.options.PF_options;
    // The .ini says PF_algorithm=3: MRPT's 0-based enum, i.e. pfAuxiliaryPFOptimal.
    EXPECT_EQ(pf.PF_algorithm, CParticleFilter::pfAuxiliaryPFOptimal);
    EXPECT_EQ(pf.resamplingMethod, CParticleFilter::prMultinomial);
    EXPECT_EQ(pf.sampleSize, 30u) << "--particles overrides the .ini's sampleSize=25";
    EXPECT_DOUBLE_EQ(pf.BETA, 0.5);
    EXPECT_DOUBLE_EQ(pf.powFactor, 0.01);
    EXPECT_EQ(pf.pfAuxFilterOptimal_MaximumSearchSamples, 400u);
    EXPECT_FLOAT_EQ(c.options.insertionLinDistance, 1.0f);
    EXPECT_NEAR(c.options.insertionAngDistance, 40.0 * M_PI / 180.0, 1e-6);
    EXPECT_NEAR(c.options.localizeAngDistance, 40.0 * M_PI / 180.0, 1e-6);
    const auto* grid = gridDefinition(c);
    ASSERT_NE(grid, nullptr);
    EXPECT_FLOAT_EQ(grid->resolution, 0.07f);
    EXPECT_FLOAT_EQ(grid->likelihoodOpts.LF_stdHit, 0.20f);
    EXPECT_EQ(grid->likelihoodOpts.LF_decimation, 5u);
    EXPECT_FLOAT_EQ(grid->insertionOpts.maxDistanceInsertion, 35.0f);
    EXPECT_NE(c.source.find(kShippedIni), std::string::npos);
}

TEST(MrptRbpfConfig, EnumNamesInAnIniAreAccepted) {
    const TempDir dir;
    const fs::path ini =
        dir.write("names.ini",
                  "[S]\nPF_algorithm=pfOptimalProposal\nresamplingMethod=prSystematic\n"
                  "adaptiveSampleSize=0\nsampleSize=7\nBETA=0.3\n"
                  "insertionAngDistance_deg=20\nlocalizeAngDistance_deg=10\n"
                  "pfOptimalProposal_mapSelection=0\n"
                  "occupancyGrid_count=1\n[S_occupancyGrid_00_creationOpts]\n"
                  "resolution=0.1\n");
    const auto c =
        mr::makeMrptRbpfConfig(configWith(12, {{"ini_file", ini.string()}, {"ini_section", "S"}}));
    EXPECT_EQ(c.options.PF_options.PF_algorithm, CParticleFilter::pfOptimalProposal);
    EXPECT_EQ(int(CParticleFilter::pfOptimalProposal), 2) << "MRPT's enum counts from 0";
    EXPECT_EQ(c.options.PF_options.resamplingMethod, CParticleFilter::prSystematic);
    EXPECT_DOUBLE_EQ(c.options.PF_options.BETA, 0.3);
    EXPECT_EQ(c.options.PF_options.sampleSize, 12u);
    ASSERT_NE(gridDefinition(c), nullptr);
    EXPECT_FLOAT_EQ(gridDefinition(c)->resolution, 0.1f);
}

TEST(MrptRbpfConfig, FromParameters) {
    const auto d = mr::makeMrptRbpfConfig(configWith(30, {}));
    EXPECT_EQ(d.options.PF_options.PF_algorithm, CParticleFilter::pfOptimalProposal);
    EXPECT_EQ(d.source, "parameters");
    const std::vector<std::pair<std::string, CParticleFilter::TParticleFilterAlgorithm>> algos = {
        {"pfStandardProposal", CParticleFilter::pfStandardProposal},
        {"pfAuxiliaryPFStandard", CParticleFilter::pfAuxiliaryPFStandard},
        {"pfOptimalProposal", CParticleFilter::pfOptimalProposal},
        {"pfAuxiliaryPFOptimal", CParticleFilter::pfAuxiliaryPFOptimal}};
    for (const auto& [name, value] : algos)
        EXPECT_EQ(mr::makeMrptRbpfConfig(configWith(30, {{"pf_algorithm", name}}))
                      .options.PF_options.PF_algorithm,
                  value)
            << name;
    const auto c = mr::makeMrptRbpfConfig(configWith(20, {{"resampling", "prStratified"},
                                                          {"beta", "0.25"},
                                                          {"pow_factor", "0.5"},
                                                          {"resolution", "0.1"},
                                                          {"localize_lin_distance", "0.7"},
                                                          {"insertion_ang_distance", "0.3"},
                                                          {"lf_std_hit", "0.2"},
                                                          {"lf_decimation", "4"},
                                                          {"icp_min_quality", "0.5"},
                                                          {"motion_model", "thrun"},
                                                          {"thrun_alfa1", "0.1"}}));
    const auto& pf = c.options.PF_options;
    EXPECT_EQ(pf.resamplingMethod, CParticleFilter::prStratified);
    EXPECT_DOUBLE_EQ(pf.BETA, 0.25);
    EXPECT_DOUBLE_EQ(pf.powFactor, 0.5);
    EXPECT_EQ(pf.sampleSize, 20u);
    EXPECT_FLOAT_EQ(c.options.localizeLinDistance, 0.7f);
    EXPECT_FLOAT_EQ(c.options.insertionAngDistance, 0.3f);
    EXPECT_FLOAT_EQ(c.options.predictionOptions.ICPGlobalAlign_MinQuality, 0.5f);
    ASSERT_NE(gridDefinition(c), nullptr);
    EXPECT_FLOAT_EQ(gridDefinition(c)->resolution, 0.1f);
    EXPECT_FLOAT_EQ(gridDefinition(c)->likelihoodOpts.LF_stdHit, 0.2f);
    EXPECT_EQ(gridDefinition(c)->likelihoodOpts.LF_decimation, 4u);
    EXPECT_EQ(c.motion.modelSelection, mrpt::obs::CActionRobotMovement2D::mmThrun);
    EXPECT_FLOAT_EQ(c.motion.thrunModel.alfa1_rot_rot, 0.1f);
}

TEST(MrptRbpfConfig, ErrorsNameTheFileSectionOrKey) {
    try {
        mr::makeMrptRbpfConfig(configWith(5, {{"ini_file", "/nonexistent/x.ini"}}));
        FAIL() << "no IoError";
    } catch (const rbpf::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/x.ini"), std::string::npos);
    }
    try {
        mr::makeMrptRbpfConfig(configWith(5, {{"ini_file", kShippedIni}, {"ini_section", "Nope"}}));
        FAIL() << "no ConfigError";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("ini_section"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("[Nope]"), std::string::npos) << e.what();
    }
    const TempDir dir;
    const fs::path ini =
        dir.write("nobeta.ini", "[MappingApplication]\nadaptiveSampleSize=0\nsampleSize=5\n");
    try {
        mr::makeMrptRbpfConfig(configWith(5, {{"ini_file", ini.string()}}));
        FAIL() << "no ConfigError";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(ini.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("BETA"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find("backtrace"), std::string::npos) << e.what();
    }
    auto c = configWith(5, {});
    EXPECT_THROW(c.params.setFromText("pf_algorithm", "3", "filter.params.pf_algorithm"),
                 rbpf::ConfigError)
        << "numbers are ambiguous: names only";
}

TEST(MrptRbpfEngine, RejectsMapsWithoutAGrid) {
    // The shipped .ini with its grid replaced by a points map.
    std::ifstream shipped(kShippedIni);
    std::string text;
    for (std::string line; std::getline(shipped, line);) {
        if (line.rfind("occupancyGrid_count", 0) == 0) line = "occupancyGrid_count=0";
        if (line.rfind("pointsMap_count", 0) == 0) line = "pointsMap_count=1";
        text += line + "\n";
    }
    ASSERT_NE(text.find("occupancyGrid_count=0"), std::string::npos);
    const TempDir dir;
    const fs::path ini = dir.write("nogrid.ini", text);
    try {
        mr::makeMrptRbpfEngine(configWith(5, {{"ini_file", ini.string()}}));
        FAIL() << "no ConfigError";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("no occupancy grid"), std::string::npos) << e.what();
    }
}

class MrptRbpfOnAces : public ::testing::TestWithParam<std::string> {};

TEST_P(MrptRbpfOnAces, OnePosePerStepAndAProperParticleSet) {
    const auto steps = firstSteps(120);
    ASSERT_EQ(steps.size(), 120u);
    const std::size_t n = 10;
    auto run = [&](std::vector<rbpf::filter::StepStats>& stats) {
        auto engine = mr::makeMrptRbpfEngine(configWith(n, {{"pf_algorithm", GetParam()}}));
        for (const auto& s : steps) stats.push_back(engine->process(s));
        return engine->snapshot();
    };
    std::vector<rbpf::filter::StepStats> stats;
    const auto snap = run(stats);
    ASSERT_EQ(snap->best_path.size(), steps.size());
    ASSERT_EQ(snap->odometry.size(), steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i)
        EXPECT_DOUBLE_EQ(snap->best_path[i].t, steps[i].timestamp);
    ASSERT_TRUE(snap->map);
    EXPECT_NEAR(snap->map->resolution, 0.05, 1e-6);
    EXPECT_GT(snap->map->size_x, 100u);
    ASSERT_EQ(snap->particles.size(), n);
    double sum = 0;
    for (const auto& p : snap->particles) sum += p.weight;
    EXPECT_NEAR(sum, 1.0, 1e-9);

    std::size_t updates = 0, skipped = 0, empty = 0;
    for (const auto& s : stats) {
        EXPECT_EQ(s.particles, n);
        if (std::isfinite(s.n_eff)) {
            ++updates;
            EXPECT_GE(s.n_eff, 1.0 - 1e-9);
            EXPECT_LE(s.n_eff, n + 1e-9);
        }
        if (s.flags & rbpf::filter::StepStats::kSkipped) ++skipped;
        if (s.flags & rbpf::filter::StepStats::kEmptyScan) ++empty;
    }
    EXPECT_GT(updates, 5u);
    EXPECT_GT(skipped, 0u);
    EXPECT_EQ(updates + skipped + empty, steps.size());
    // The filter moved with the robot: the end is far from the start, as odometry says.
    const auto& a = snap->best_path.front().pose;
    const auto& b = snap->best_path.back().pose;
    const auto& oa = snap->odometry.front().pose;
    const auto& ob = snap->odometry.back().pose;
    const double travelled = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_NEAR(travelled, std::hypot(ob.x - oa.x, ob.y - oa.y), 0.3 * travelled + 0.5);
    EXPECT_GT(travelled, 1.0);

    std::vector<rbpf::filter::StepStats> again;
    const auto snap2 = run(again);
    ASSERT_EQ(snap2->best_path.size(), snap->best_path.size());
    EXPECT_DOUBLE_EQ(snap2->best_path.back().pose.x, b.x) << "same seed, same path";
    EXPECT_DOUBLE_EQ(snap2->best_path.back().pose.y, b.y);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, MrptRbpfOnAces,
                         ::testing::Values("pfStandardProposal", "pfOptimalProposal"));

TEST(MrptRbpfEngine, RunsAsConfiguredByTheShippedIni) {
    // pfAuxiliaryPFOptimal on a 7 cm grid, as gridmapping_optimal_sampling.ini says.
    const auto steps = firstSteps(40);
    auto engine = mr::makeMrptRbpfEngine(configWith(4, {{"ini_file", kShippedIni}}));
    std::size_t resampled = 0;
    for (const auto& s : steps) {
        const auto st = engine->process(s);
        EXPECT_EQ(st.particles, 4u);
        resampled += st.resampled ? 1 : 0;
    }
    const auto snap = engine->snapshot();
    EXPECT_EQ(snap->best_path.size(), steps.size());
    ASSERT_TRUE(snap->map);
    EXPECT_NEAR(snap->map->resolution, 0.07, 1e-6);
    EXPECT_GT(resampled, 0u) << "the auxiliary PF draws a new set on every update";
    const auto* mrpt_engine = dynamic_cast<const mr::MrptRbpfEngine*>(engine.get());
    ASSERT_NE(mrpt_engine, nullptr);
    EXPECT_EQ(mrpt_engine->updates(), resampled);
}

TEST(MrptRbpfEngine, StopsWhenTheGridsOutgrowMaxMapMb) {
    EXPECT_GT(mr::physicalMemoryBytes(), 0.0);
    EXPECT_DOUBLE_EQ(mr::makeMrptRbpfConfig(configWith(4, {})).max_map_bytes,
                     0.5 * mr::physicalMemoryBytes())
        << "0: half of this machine's memory";
    // The grids grow as aces is explored; a limit between the worst cases at the first and the
    // last step stops the run at the first step past it. The worst case is every particle
    // holding a copy of the largest grid, as one resampling could leave them.
    const auto steps = firstSteps(200);
    constexpr double kMb = 1024.0 * 1024.0;
    std::vector<double> worst;
    {
        const auto config = configWith(4, {});
        mr::MrptRbpfEngine engine(mr::makeMrptRbpfConfig(config), config.seed);
        for (const auto& s : steps) {
            engine.process(s);
            worst.push_back(engine.worstCaseMapBytes());
            ASSERT_GE(worst.back(), engine.memory().map_bytes_total);
            ASSERT_LE(worst.back(), engine.memory().map_bytes_total * 4.0);
        }
    }
    const double limit_mb = std::ceil(0.5 * (worst.front() + worst.back()) / kMb);
    ASSERT_LT(worst.front(), limit_mb * kMb);
    ASSERT_GT(worst.back(), limit_mb * kMb) << "the grids did not grow: no limit to test";
    std::size_t first_over = 0;
    while (worst[first_over] <= limit_mb * kMb) ++first_over;

    auto engine = mr::makeMrptRbpfEngine(
        configWith(4, {{"max_map_mb", std::to_string(static_cast<long>(limit_mb))}}));
    std::size_t i = 0;
    try {
        for (; i < steps.size(); ++i) engine->process(steps[i]);
        FAIL() << "no RuntimeError";
    } catch (const rbpf::RuntimeError& e) {
        EXPECT_EQ(i, first_over);
        const std::string what = e.what();
        EXPECT_NE(what.find("step " + std::to_string(steps[i].index) + ":"), std::string::npos)
            << what;
        EXPECT_NE(what.find("max_map_mb"), std::string::npos) << what;
        EXPECT_NE(what.find("a resampling that copied the largest to every particle"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find(std::to_string(static_cast<long>(limit_mb)) + " MB"), std::string::npos)
            << what;
    }
}

// Particles scattered metres apart (a 5 m motion-noise floor, never resampled) grow grids of
// different sizes. The limit lies between what they hold and what they would hold were every
// particle a copy of the largest: the run stops there, before a resampling could make the copies
// (intel, N = 15, seed 3 went from 43 MB to 3230 MB of grids in one step, and the kernel killed
// the run in the next).
TEST(MrptRbpfEngine, StopsBeforeAResamplingCouldCopyTheLargestGridToEveryParticle) {
    const auto scattered = [](const std::string& max_map_mb) {
        return configWith(6, {{"pf_algorithm", "pfStandardProposal"},
                              {"beta", "0"},
                              {"gauss_min_std_xy", "5"},
                              {"max_map_mb", max_map_mb}});
    };
    const auto config = scattered("100000");
    const auto steps = firstSteps(60);
    constexpr double kMb = 1024.0 * 1024.0;
    std::vector<double> total, worst;
    {
        mr::MrptRbpfEngine engine(mr::makeMrptRbpfConfig(config), config.seed);
        for (const auto& s : steps) {
            engine.process(s);
            total.push_back(engine.memory().map_bytes_total);
            worst.push_back(engine.worstCaseMapBytes());
        }
    }
    // Between the final total and the final worst case, in whole MB.
    const double limit_mb = std::floor(0.5 * (total.back() + worst.back()) / kMb);
    ASSERT_GT(limit_mb * kMb, total.back()) << "the grids are alike: nothing to test";
    ASSERT_LT(limit_mb * kMb, worst.back());
    std::size_t first_over = 0;
    while (worst[first_over] <= limit_mb * kMb) ++first_over;
    ASSERT_LE(total[first_over], limit_mb * kMb);

    const auto limited = scattered(std::to_string(static_cast<long>(limit_mb)));
    mr::MrptRbpfEngine engine(mr::makeMrptRbpfConfig(limited), limited.seed);
    std::size_t i = 0;
    try {
        for (; i < steps.size(); ++i) engine.process(steps[i]);
        FAIL() << "no RuntimeError";
    } catch (const rbpf::RuntimeError& e) {
        EXPECT_EQ(i, first_over);
        EXPECT_NE(
            std::string(e.what()).find("a resampling that copied the largest to every particle"),
            std::string::npos)
            << e.what();
    }
}

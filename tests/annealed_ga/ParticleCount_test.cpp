// More particles must not make annealed-ga worse on average (docs/TUNING.md): a simulated lab with
// odometry far worse than the motion model assumes, mapped at N = 8 and N = 30 over fixed seeds.
#include <TempDir.h>
#include <rbpf/annealed_ga/AnnealedGaFilter.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/io/Source.h>
#include <rbpf/sim/Simulator.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

/// bench/robust.yaml's lab-noisy world: three laps, odometry noise five times the simulator's
/// default and 3 % long.
std::string simulateLab(const test::TempDir& dir) {
    sim::SimConfig c;
    const std::vector<std::pair<std::string, std::string>> keys = {{"world", "lab"},
                                                                   {"seed", "6"},
                                                                   {"rate", "5"},
                                                                   {"laps", "3"},
                                                                   {"wheel-radius-error", "0.03"},
                                                                   {"srr", "0.1"},
                                                                   {"srt", "0.05"},
                                                                   {"str", "0.025"},
                                                                   {"stt", "0.1"}};
    for (const auto& [k, v] : keys) c.set(k, v, "test");
    c.validate();
    sim::runSimulation(c, dir.path());
    return dir.path();
}

double meanAte(const std::string& sim_dir, std::size_t particles, const std::vector<int>& seeds) {
    const auto truth = eval::readTrajectory(sim_dir + "/groundtruth.txt");
    double sum = 0.0;
    for (int seed : seeds) {
        filter::EngineConfig config;
        config.particles = particles;
        config.seed = static_cast<std::uint64_t>(seed);
        config.params = ParamSet(annealedGaParamSpecs());
        config.params.setFromText("threads", "1", "threads");
        auto engine = makeAnnealedGaEngine(config);
        auto source = io::openSource(sim_dir + "/sim.rawlog");
        while (const auto step = source->next()) engine->process(*step);
        const double ate = eval::computeAte(engine->snapshot()->best_path, truth).rmse;
        std::printf("lab-noisy N = %zu seed %d: ATE %.4f m\n", particles, seed, ate);
        sum += ate;
    }
    return sum / static_cast<double>(seeds.size());
}

TEST(AnnealedGaParticles, ThirtyParticlesAreNotWorseThanEightOnHardOdometry) {
    const test::TempDir dir;
    const std::string sim = simulateLab(dir);
    const std::vector<int> seeds = {1, 2, 3};
    const double n8 = meanAte(sim, 8, seeds), n30 = meanAte(sim, 30, seeds);
    std::printf("mean ATE: %.4f m at N = 8, %.4f m at N = 30\n", n8, n30);
    // Odometry alone is metres off after three laps; a working filter keeps a few centimetres.
    EXPECT_LT(n8, 0.1);
    EXPECT_LT(n30, 0.1);
    // 5 mm allows for the spread of three seeds, not for a worse filter.
    EXPECT_LE(n30, n8 + 0.005);
}

}  // namespace
}  // namespace rbpf::annealed_ga

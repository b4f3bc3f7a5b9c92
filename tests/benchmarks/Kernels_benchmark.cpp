// The hot kernels of the grid filters, measured with Google Benchmark (docs/PERFORMANCE.md):
// the scan likelihood (E2) of one pose (on a map read before, and on one not), a scan inserted into
// a particle's map, one particle's annealed-ga proposal, and a particle copied then written (its
// first tile cloned). All on the annealed-ga tests' room (tests/annealed_ga/RoomWorld.h), with a
// 180-beam scan. CI builds and runs them once (a few milliseconds each) so they keep building and
// running; the figures come from `build/bin/kernel_benchmarks` run on its own.
#include "RoomWorld.h"

#include <rbpf/annealed_ga/AnnealedProposal.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using rbpf::Pose2;
using namespace rbpf::annealed_ga;

const Pose2 kPrev{1.2, 1.4, 0.3};
const Pose2 kU{0.3, 0.0, 0.05};

/// The room as a filter's map: the walls drawn, then a few scans inserted (free space too).
rbpf::map::TiledGrid roomMap() {
    rbpf::map::TiledGrid g = test::roomGrid();
    for (const Pose2& at : {kPrev, Pose2{2.0, 2.2, -1.0}, Pose2{0.8, 0.7, 1.5}}) {
        std::vector<float> ranges;
        std::vector<unsigned char> valid;
        for (int k = 0; k < 180; ++k) {
            const double r =
                test::castRay(at.x, at.y, at.theta - M_PI / 2 + (k + 0.5) * M_PI / 180);
            ranges.push_back(static_cast<float>(r));
            valid.push_back(std::isfinite(r) ? 1 : 0);
        }
        g.insertScan(at, {}, ranges, valid, -M_PI / 2 + 0.5 * M_PI / 180, M_PI / 180, 0.0, 30.0,
                     {});
    }
    return g;
}

void scanLikelihood(benchmark::State& state) {
    const rbpf::map::TiledGrid map = roomMap();
    test::RoomContext room(kPrev.oplus(kU), kU);
    Pose2 x = kPrev.oplus(kU);
    for (auto _ : state) {
        benchmark::DoNotOptimize(room.field.logLikelihood(map, room.points, x));
        x.x += 1e-4;  // a neighbouring pose each time, as the proposal's grid evaluates
        if (x.x > kPrev.x + 0.3) x.x = kPrev.x;
    }
    state.counters["points"] = static_cast<double>(room.points.size());
}
BENCHMARK(scanLikelihood);

// As scanLikelihood, but every call finds a map it has not read (a cell written with a change of
// 0: the same cells, a new content id), so no distance is memoised: every point is searched, as
// for the first pose a proposal tries on a particle's map.
void scanLikelihoodOnANewMap(benchmark::State& state) {
    rbpf::map::TiledGrid map = roomMap();
    test::RoomContext room(kPrev.oplus(kU), kU);
    Pose2 x = kPrev.oplus(kU);
    for (auto _ : state) {
        map.addLogOdds(0, 0, 0.0, 3.5);
        benchmark::DoNotOptimize(room.field.logLikelihood(map, room.points, x));
        x.x += 1e-4;
        if (x.x > kPrev.x + 0.3) x.x = kPrev.x;
    }
    state.counters["points"] = static_cast<double>(room.points.size());
}
BENCHMARK(scanLikelihoodOnANewMap);

void scanInsertion(benchmark::State& state) {
    const rbpf::map::TiledGrid map = roomMap();
    std::vector<float> ranges;
    std::vector<unsigned char> valid;
    const Pose2 at = kPrev.oplus(kU);
    for (int k = 0; k < 180; ++k) {
        const double r = test::castRay(at.x, at.y, at.theta - M_PI / 2 + (k + 0.5) * M_PI / 180);
        ranges.push_back(static_cast<float>(r));
        valid.push_back(std::isfinite(r) ? 1 : 0);
    }
    for (auto _ : state) {
        rbpf::map::TiledGrid copy = map;  // a particle's map shares its tiles: the insert clones
        copy.insertScan(at, {}, ranges, valid, -M_PI / 2 + 0.5 * M_PI / 180, M_PI / 180, 0.0, 30.0,
                        {});
        benchmark::DoNotOptimize(copy.tileCount());
    }
}
BENCHMARK(scanInsertion);

void proposalOfOneParticle(benchmark::State& state) {
    const rbpf::map::TiledGrid map = roomMap();
    test::RoomContext room(kPrev.oplus(kU), kU);
    const AnnealedProposal proposal{ProposalParams{}};
    const rbpf::filter::Particle start = test::roomParticle(kPrev, map);
    std::uint64_t draw = 0;
    for (auto _ : state) {
        rbpf::filter::Particle p = start;
        rbpf::filter::Random rng = rbpf::filter::Random::stream(1, ++draw, 0);
        proposal.propose(room.ctx, p, rng);
        benchmark::DoNotOptimize(p.log_weight);
    }
}
BENCHMARK(proposalOfOneParticle);

void particleCopy(benchmark::State& state) {
    rbpf::filter::Particle p = test::roomParticle(kPrev, roomMap());
    for (auto _ : state) {
        rbpf::filter::Particle copy = p;
        copy.map.addLogOdds(10, 10, 0.1, 3.5);  // the first write clones one shared tile
        benchmark::DoNotOptimize(copy.map.tileCount());
    }
}
BENCHMARK(particleCopy);

}  // namespace

BENCHMARK_MAIN();

// Every spec shipped in bench/ loads and finds its datasets, so the commands the README and the
// spec headers give run as written.
#include <rbpf/bench/BenchSpec.h>

#include <gtest/gtest.h>

#include "Datasets.h"

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

LARGE_LOG_TEST(ShippedSpecs, EveryBenchSpecLoadsAndFindsItsDatasets) {
    std::size_t specs = 0;
    for (const auto& entry : fs::directory_iterator(RBPF_BENCH_SPEC_DIR)) {
        if (entry.path().extension() != ".yaml") continue;
        SCOPED_TRACE(entry.path().string());
        ++specs;
        rbpf::bench::BenchSpec spec;
        ASSERT_NO_THROW(spec = rbpf::bench::loadBenchSpec(entry.path().string()));
        EXPECT_FALSE(spec.filters.empty());
        EXPECT_FALSE(spec.particles.empty());
        ASSERT_NO_THROW(rbpf::bench::resolveDatasets(spec, "/nonexistent-out", RBPF_DATASETS_DIR));
        for (const auto& d : spec.datasets) {
            SCOPED_TRACE(d.name);
            if (d.simulated) continue;
            EXPECT_TRUE(fs::exists(d.reference_odometry ? d.source_log : d.log));
            EXPECT_FALSE(d.reference.empty()) << "nothing to score against";
        }
    }
    EXPECT_GE(specs, 9u);
}

}  // namespace

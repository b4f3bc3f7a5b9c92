// A run that dies by a signal is recorded as failed with the signal named, and the bench goes on.
#include "TempDir.h"

#include <rbpf/bench/BenchRunner.h>
#include <rbpf/bench/BenchSpec.h>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace rbpf::bench;

namespace {

TEST(BenchRunner, ARunKilledByASignalIsNamedInItsError) {
    const rbpf::test::TempDir scratch;
    const fs::path& dir = scratch.dir();
    // Stands in for `rbpf`: seed 1 is killed as the out-of-memory killer would, seed 2 fails
    // with a message, as a run of a diverged filter might.
    const fs::path exe = dir / "fake-rbpf";
    std::ofstream(exe)
        << "#!/bin/sh\n"
           "case \"$*\" in *\"--seed 1\"*) echo 'mapping...' >&2; kill -KILL $$;; esac\n"
           "echo 'rbpf map: error: out of luck' >&2; exit 3\n";
    ::chmod(exe.c_str(), 0755);
    std::ofstream(dir / "log.clf") << "FLASER 3 1 1 1 0 0 0 0 0 0 1.0 host 1.0\n";
    std::ofstream(dir / "spec.yaml") << "name: killed\n"
                                        "description: runs that die\n"
                                        "datasets:\n"
                                        "  - name: tiny\n"
                                        "    log: log.clf\n"
                                        "filters: [basic]\n"
                                        "particles: [1]\n"
                                        "seeds: [1, 2]\n";
    BenchSpec spec = loadBenchSpec((dir / "spec.yaml").string());
    BenchOptions options;
    options.out_dir = (dir / "out").string();
    options.exe = exe.string();
    resolveDatasets(spec, options.out_dir, "");
    const auto results = runBenchmark(spec, options);
    ASSERT_EQ(results.size(), 2u);
    EXPECT_FALSE(results[0].ok);
    EXPECT_EQ(results[0].exit_code, 128 + 9);
    EXPECT_EQ(results[0].error.rfind("killed by signal 9 (", 0), 0u) << results[0].error;
    EXPECT_NE(results[0].error.find("out-of-memory killer"), std::string::npos);
    EXPECT_NE(results[0].error.find("mapping..."), std::string::npos) << "stderr kept";
    EXPECT_FALSE(results[1].ok);
    EXPECT_EQ(results[1].exit_code, 3);
    EXPECT_EQ(results[1].error.find("signal"), std::string::npos) << results[1].error;
    EXPECT_NE(results[1].error.find("out of luck"), std::string::npos) << results[1].error;
}

}  // namespace

// `rbpf bench` stopped by SIGINT or SIGTERM keeps what finished: no new run starts, the running
// ones write what they mapped (reported as interrupted, not scored), results.csv and report.md
// are written, exit 4.
#include "Datasets.h"
#include "ReadFile.h"
#include "TempDir.h"
#include "TimingSlack.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

TEST(BenchInterruptCli, SigintKeepsTheFinishedRunsAndReportsThem) {
    rbpf::test::TempDir dir;
    const std::string spec = dir.file("long.yaml");
    {
        std::ofstream out(spec);
        out << "name: long\ndatasets:\n  - radish: intel\ndatasets_dir: " << RBPF_DATASETS_DIR
            << "\nfilters:\n  - label: ga\n    filter: annealed-ga\n    params: {threads: 1}\n"
               "particles: [30]\nseeds: [1, 2, 3, 4]\n"
               "map_args: [--set, output.octomap=false]\n";
    }
    const std::string out = dir.file("out"), err = dir.file("stderr");
    const std::string exe = std::string(RBPF_BIN_DIR) + "/rbpf";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group: the signal below reaches the bench only
        std::freopen(err.c_str(), "w", stderr);
        std::freopen("/dev/null", "w", stdout);
        ::execl(exe.c_str(), exe.c_str(), "bench", spec.c_str(), "--out", out.c_str(), "-j", "1",
                "--quiet", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Until the first run has finished (its report.json), then 2 s into the second (each takes
    // about 5 s on one thread), interrupt.
    const auto first =
        std::filesystem::path(out) / "runs" / "intel" / "ga" / "N30" / "s1" / "report.json";
    const int polls = static_cast<int>(600 * kTimingSlack);  // 60 s (x10 under the sanitizers)
    for (int i = 0; i < polls && !std::filesystem::exists(first); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(std::filesystem::exists(first)) << rbpf::test::readFile(err);
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ::kill(pid, SIGINT);
    int status = 0;
    bool reaped = false;
    for (int i = 0; i < polls && !reaped; ++i) {
        reaped = ::waitpid(pid, &status, WNOHANG) == pid;
        if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!reaped) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
    }
    const std::string text = rbpf::test::readFile(err);
    ASSERT_TRUE(reaped) << "the bench did not stop within 60 s of SIGINT: " << text;
    ASSERT_TRUE(WIFEXITED(status)) << text;
    EXPECT_EQ(WEXITSTATUS(status), 4) << text;
    EXPECT_NE(text.find("rbpf bench: interrupted:"), std::string::npos) << text;
    const std::string csv = rbpf::test::readFile(out + "/results.csv");
    EXPECT_NE(csv.find("\"intel\",\"ga\",\"annealed-ga\",30,1,ok"), std::string::npos) << csv;
    EXPECT_NE(csv.find("interrupted with the bench"), std::string::npos) << csv;
    EXPECT_NE(csv.find("not run: the bench was interrupted"), std::string::npos) << csv;
    EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));
    // The interrupted run wrote what it had mapped.
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "runs" / "intel" / "ga" /
                                        "N30" / "s2" / "map.png"));
}

// `rbpf map` keeps its work. Stopped by SIGTERM or SIGINT: the step in hand is finished, every
// output of what was mapped is written, report.json says why it stopped, exit 4; a second signal
// (of either kind) ends the process at once. A log cut short: what was read before the cut is
// mapped, exit 5.
#include "Datasets.h"
#include "Eventually.h"
#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

// Starts `rbpf map` on intel at `particles` particles into `out` (stderr to `log`), with
// --checkpoint `checkpoint` when given; returns its pid.
pid_t startMap(const std::string& out, const std::string& log, const char* particles = "30",
               const std::string& checkpoint = {}) {
    const std::string exe = std::string(RBPF_BIN_DIR) + "/rbpf";
    const std::string input = rbpf::test::radish("intel.clf.gz");
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::freopen(log.c_str(), "w", stderr);
        std::freopen("/dev/null", "w", stdout);
        if (checkpoint.empty())
            ::execl(exe.c_str(), exe.c_str(), "map", input.c_str(), "--out", out.c_str(),
                    "--particles", particles, "--set", "output.octomap=false",
                    static_cast<char*>(nullptr));
        else
            ::execl(exe.c_str(), exe.c_str(), "map", input.c_str(), "--out", out.c_str(),
                    "--particles", particles, "--set", "output.octomap=false", "--checkpoint",
                    checkpoint.c_str(), "--checkpoint-every", "100", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    return pid;
}

// CPU seconds (user and system, from /proc) process `pid` has used; -1 once it has ended.
double cpuSeconds(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat;
    if (!std::getline(in, stat)) return -1.0;
    // Fields after the command name (which ends with the last ')'): state is field 3, utime and
    // stime fields 14 and 15.
    std::istringstream rest(stat.substr(stat.rfind(')') + 2));
    std::string field;
    double ticks = 0.0;
    for (int f = 3; f <= 15 && rest >> field; ++f) {
        if (f == 3 && field == "Z") return -1.0;
        if (f == 14 || f == 15) ticks += std::stod(field);
    }
    return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// Until process `pid` has used `seconds` of CPU, or has ended: a signal sent then finds the run
// under way whatever the machine's speed. False when 60 s passed first.
bool underWay(pid_t pid, double seconds) {
    return rbpf::test::eventually(
        [&] {
            const double used = cpuSeconds(pid);
            return used < 0.0 || used >= seconds;
        },
        60.0);
}

// Waits up to 60 s for `pid`; its wait status, or -1 (then it is killed).
int reap(pid_t pid) {
    int status = 0;
    for (int i = 0; i < 3000; ++i) {
        if (::waitpid(pid, &status, WNOHANG) == pid) return status;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -1;
}

}  // namespace

TEST(MapInterruptCli, SigtermWritesWhatWasMappedAndSaysSo) {
    rbpf::test::TempDir dir;
    const std::string out = dir.file("intel");
    const pid_t pid = startMap(out, dir.file("stderr"));
    ASSERT_GT(pid, 0);
    EXPECT_TRUE(underWay(pid, 1.0));  // of about 5 s the whole run takes
    ::kill(pid, SIGTERM);
    const int status = reap(pid);
    const std::string err = rbpf::test::readFile(dir.file("stderr"));
    ASSERT_TRUE(WIFEXITED(status)) << "status " << status << ": " << err;
    EXPECT_EQ(WEXITSTATUS(status), 4) << err;
    EXPECT_NE(err.find("interrupted (SIGTERM) after"), std::string::npos) << err;
    for (const char* f : {"map.png", "map.pgm", "map.yaml", "map.gridmap", "map.simplemap",
                          "map-figure.png", "trajectory.txt", "trajectory.tum",
                          "trajectory-online.txt", "odometry.txt", "report.json"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    const auto report = nlohmann::json::parse(rbpf::test::readFile(out + "/report.json"));
    EXPECT_EQ(report["stop_reason"], "interrupted (SIGTERM)");
    const std::size_t steps = report["totals"]["steps"].get<std::size_t>();
    std::printf(
        "intel, 30 particles, SIGTERM after 1 s of CPU: %zu of 910 scans mapped and written\n",
        steps);
    EXPECT_GT(steps, 5u);
    EXPECT_LT(steps, 910u);
    EXPECT_EQ(rbpf::test::countDataLines(out + "/trajectory-online.txt"), steps);
    EXPECT_EQ(rbpf::test::countDataLines(out + "/odometry.txt"), steps);
}

TEST(MapInterruptCli, ASecondSignalStopsAtOnce) {
    rbpf::test::TempDir dir;
    const std::string out = dir.file("intel");
    const pid_t pid = startMap(out, dir.file("stderr"));
    ASSERT_GT(pid, 0);
    EXPECT_TRUE(underWay(pid, 1.0));
    ::kill(pid, SIGINT);
    ::kill(pid, SIGTERM);  // while the first is still being handled
    const int status = reap(pid);
    ASSERT_TRUE(WIFSIGNALED(status))
        << "status " << status << ": " << rbpf::test::readFile(dir.file("stderr"));
    EXPECT_TRUE(WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT) << WTERMSIG(status);
}

// With --checkpoint, the interrupted run's session file resumes it (`--resume`) to the very
// trajectory of the run nobody stopped; the resumed run's options cannot ask for another run.
TEST(MapInterruptCli, ACheckpointedRunStoppedBySigtermResumesToTheUninterruptedTrajectory) {
    rbpf::test::TempDir dir;
    const std::string intel = rbpf::test::radish("intel.clf.gz");
    const auto full = rbpf::test::runRbpf("map " + rbpf::test::shellQuote(intel) +
                                          " --particles 8 --quiet --set output.octomap=false" +
                                          " --out " + rbpf::test::shellQuote(dir.file("full")));
    ASSERT_EQ(full.exit_code, 0) << full.err;

    const std::string session = dir.file("intel.rbpfs"), part = dir.file("part");
    const pid_t pid = startMap(part, dir.file("stderr"), "8", session);
    ASSERT_GT(pid, 0);
    // The first checkpoint, at scan 100 of 910.
    EXPECT_TRUE(rbpf::test::eventually([&] { return std::filesystem::exists(session); }, 60.0));
    ::kill(pid, SIGTERM);
    const int status = reap(pid);
    const std::string err = rbpf::test::readFile(dir.file("stderr"));
    ASSERT_TRUE(WIFEXITED(status)) << "status " << status << ": " << err;
    ASSERT_EQ(WEXITSTATUS(status), 4) << err;
    const auto stopped = nlohmann::json::parse(rbpf::test::readFile(part + "/report.json"));
    const std::size_t at = stopped["totals"]["steps"].get<std::size_t>();
    ASSERT_LT(at, 910u) << "the run ended before the signal";

    const auto resumed =
        rbpf::test::runRbpf("map --resume " + rbpf::test::shellQuote(session) + " --out " +
                            rbpf::test::shellQuote(dir.file("resumed")));
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_NE(resumed.err.find("resuming " + session + " at scan " + std::to_string(at) + " of "),
              std::string::npos)
        << resumed.err;
    const std::string a = rbpf::test::readFile(dir.file("full") + "/trajectory.txt");
    const std::string b = rbpf::test::readFile(dir.file("resumed") + "/trajectory.txt");
    EXPECT_EQ(rbpf::test::countDataLines(dir.file("resumed") + "/trajectory.txt"), 910u);
    EXPECT_TRUE(a == b) << "trajectory.txt of the resumed run differs from the uninterrupted one";
    const auto report =
        nlohmann::json::parse(rbpf::test::readFile(dir.file("resumed") + "/report.json"));
    EXPECT_EQ(report["resumed"]["at_step"].get<std::size_t>(), at);
    EXPECT_EQ(report["totals"]["steps"].get<std::size_t>(), 910u);
    std::printf("intel, 8 particles: SIGTERM at scan %zu, resumed to 910: trajectory.txt %s\n", at,
                a == b ? "identical" : "DIFFERENT");

    const auto other =
        rbpf::test::runRbpf("map --resume " + rbpf::test::shellQuote(session) +
                            " --filter basic --out " + rbpf::test::shellQuote(dir.file("other")));
    EXPECT_EQ(other.exit_code, 1);  // wrong arguments
    EXPECT_NE(other.err.find("option --filter basic: " + session +
                             " holds a run of annealed-ga, 8 particles, seed 1"),
              std::string::npos)
        << other.err;
    const auto set =
        rbpf::test::runRbpf("map --resume " + rbpf::test::shellQuote(session) +
                            " --set srr=0.5 --out " + rbpf::test::shellQuote(dir.file("other")));
    EXPECT_EQ(set.exit_code, 1);
    EXPECT_NE(set.err.find("option --set: a resumed run keeps the configuration it was saved with"),
              std::string::npos)
        << set.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("other")));
}

// A gzip log cut short (a copy that did not finish): the scans before the cut are mapped and
// written, the cut is named, exit 5; --strict makes it the error it was (exit 2, nothing written).
TEST(MapCutLogCli, ALogCutShortMapsWhatWasReadable) {
    rbpf::test::TempDir dir;
    const std::string cut = dir.file("intel-cut.clf.gz");
    {
        std::ifstream in(rbpf::test::radish("intel.clf.gz"), std::ios::binary);
        std::string bytes(120000, '\0');
        in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::ofstream(cut, std::ios::binary).write(bytes.data(), in.gcount());
    }
    const std::string exe = std::string("'") + RBPF_BIN_DIR + "/rbpf' map '" + cut + "'";
    const std::string out = dir.file("out"), strict_out = dir.file("strict");
    const auto run = [](const std::string& cmd) {
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    const std::string err = dir.file("err");
    EXPECT_EQ(run(exe + " --filter basic --particles 2 --quiet --out '" + out + "' 2>'" + err +
                  "' >/dev/null"),
              5);
    const std::string text = rbpf::test::readFile(err);
    EXPECT_NE(text.find("intel-cut.clf.gz: truncated gzip data"), std::string::npos) << text;
    const auto report = nlohmann::json::parse(rbpf::test::readFile(out + "/report.json"));
    const std::size_t steps = report["totals"]["steps"].get<std::size_t>();
    std::printf(
        "intel cut at 120000 of %zu bytes: %zu of 910 scans mapped\n",
        static_cast<std::size_t>(std::filesystem::file_size(rbpf::test::radish("intel.clf.gz"))),
        steps);
    EXPECT_GT(steps, 100u);
    EXPECT_LT(steps, 910u);
    EXPECT_EQ(rbpf::test::countDataLines(out + "/trajectory.txt"), steps);
    EXPECT_EQ(report["stop_reason"].get<std::string>().rfind("input ended early: ", 0), 0u);
    EXPECT_EQ(run(exe + " --filter basic --particles 2 --quiet --strict --out '" + strict_out +
                  "' 2>/dev/null >/dev/null"),
              2);
    EXPECT_FALSE(std::filesystem::exists(strict_out + "/map.png"));
}

// `rbpf live` end to end, the real executable against the simulated robot: a closed tour of
// the lab yields a map whose walls lie on the simulated world's walls, a trajectory close to
// the ground truth, and a live.rawlog that `rbpf map` replays to the same trajectory (same
// seed). Also: a cable pull mid-session then Ctrl-C loses nothing received; bad config keys and a
// device that cannot be opened fail with the key or the device named.
#include "RunCommand.h"

#include <rbpf/core/Pose2.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/sim/World.h>
#include <rbpf/sim/WorldGenerator.h>

#include <gtest/gtest.h>

#include "ReadFile.h"
#include "TempDir.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using rbpf::test::rbpfExe;
using rbpf::test::readFile;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;

namespace {

using rbpf::test::TempDir;

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The integer after `"key": ` in a JSON text; -1 when absent.
long long jsonInt(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return -1;
    return std::atoll(json.c_str() + at + key.size() + 4);
}

struct TimedRow {
    double t, x, y, theta;
};

std::vector<TimedRow> readTrajectory(const std::string& path) {
    std::vector<TimedRow> rows;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        TimedRow r{};
        std::istringstream(line) >> r.t >> r.x >> r.y >> r.theta;
        rows.push_back(r);
    }
    return rows;
}

// Occupied cells of map.pgm/map.yaml as odometry-frame points (m).
std::vector<std::pair<double, double>> occupiedPoints(const std::string& dir) {
    const std::string yaml = readFile(dir + "/map.yaml");
    double res = 0, ox = 0, oy = 0;
    std::sscanf(yaml.c_str() + yaml.find("resolution:"), "resolution: %lf", &res);
    std::sscanf(yaml.c_str() + yaml.find("origin:"), "origin: [%lf, %lf", &ox, &oy);
    std::istringstream pgm(readFile(dir + "/map.pgm"));
    std::string magic;
    int w = 0, h = 0, maxv = 0;
    pgm >> magic;
    while (pgm >> std::ws && pgm.peek() == '#') pgm.ignore(1 << 20, '\n');
    pgm >> w >> h >> maxv;
    pgm.get();
    std::vector<std::pair<double, double>> pts;
    if (magic != "P5" || w <= 0 || h <= 0 || res <= 0) return pts;
    std::vector<char> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    pgm.read(px.data(), static_cast<std::streamsize>(px.size()));
    for (int row = 0; row < h; ++row)
        for (int cx = 0; cx < w; ++cx)
            if (static_cast<unsigned char>(px[static_cast<std::size_t>(row * w + cx)]) < 50) {
                const int cy = h - 1 - row;
                pts.emplace_back(ox + (cx + 0.5) * res, oy + (cy + 0.5) * res);
            }
    return pts;
}

// The tour used by the sessions: a loop around the lab's central bench, at speed.
constexpr const char* kConfig =
    "duration_s: 45\n"
    "simulation:\n"
    "  world: lab\n"
    "  speed: 0.5\n"
    "  turn_rate: 1.2\n"
    "filter:\n"
    "  name: basic\n"
    "  params:\n"  // the simulated odometry is good: less motion noise, more updates
    "    linear_update: 0.3\n"
    "    angular_update: 0.25\n"
    "    srr: 0.01\n"
    "    stt: 0.02\n";

}  // namespace

TEST(LiveCli, SimulatedTourMapsTheWorldAndReplaysToTheSameTrajectory) {
    TempDir dir;
    writeFile(dir.file("live.yaml"), kConfig);
    const std::string out = dir.file("session");
    const auto r =
        runCommand("timeout 60 " + rbpfExe() + " live " + shellQuote(dir.file("live.yaml")) +
                   " --simulated --out " + shellQuote(out) + " --particles 30 --seed 3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* f :
         {"map.png", "map.pgm", "map.yaml", "map.gridmap", "map.simplemap", "trajectory.txt",
          "trajectory.tum", "trajectory-online.txt", "odometry.txt", "report.json", "live.rawlog",
          "live.json", "ground-truth.txt"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    const std::string live = readFile(out + "/live.json");
    EXPECT_NE(live.find("\"tour_complete\": true"), std::string::npos) << live;
    const long long recorded = jsonInt(live, "steps_recorded");
    EXPECT_GT(recorded, 100);
    EXPECT_EQ(jsonInt(live, "scans_received"), recorded) << live;
    EXPECT_EQ(jsonInt(live, "steps_processed"), recorded) << live;

    // The trajectory against the ground truth (same frame, same timestamps), after the best
    // rigid alignment: a map may sit rotated by a fraction of a degree about the start (the
    // start pose is all that fixes its frame), and that is no error.
    const auto est = readTrajectory(out + "/trajectory.txt");
    const auto truth = readTrajectory(out + "/ground-truth.txt");
    ASSERT_EQ(est.size(), truth.size());
    ASSERT_EQ(static_cast<long long>(est.size()), recorded);
    std::vector<rbpf::Pose2> est_poses, truth_poses;
    for (std::size_t i = 0; i < est.size(); ++i) {
        est_poses.push_back({est[i].x, est[i].y, est[i].theta});
        truth_poses.push_back({truth[i].x, truth[i].y, truth[i].theta});
    }
    const rbpf::Pose2 align = rbpf::eval::alignSE2(est_poses, truth_poses);
    double worst = 0.0;
    for (std::size_t i = 0; i < est.size(); ++i) {
        const auto p = align.oplus({est[i].x, est[i].y, 0.0});
        worst = std::max(worst, std::hypot(p.x - truth[i].x, p.y - truth[i].y));
    }
    std::printf("trajectory: %zu poses, worst position error %.3f m after alignment (%.3f rad)\n",
                est.size(), worst, align.theta);
    // Observed 0.030-0.105 m over 8 sessions beside 2-4 busy loops on 2 cores (load changes
    // when each scan arrives against the odometry, and so the data the filter sees).
    EXPECT_LT(worst, 0.15);

    // The map against the world, in the same alignment: the odometry frame is the world seen
    // from the start pose.
    const auto world = rbpf::sim::generateWorld(rbpf::sim::worldPreset("lab"), 1);
    const auto clearance = rbpf::sim::clearanceMap(world);
    double sx = 0, sy = 0, sth = 0;
    const auto sp = live.find("\"start_pose\": [");
    ASSERT_NE(sp, std::string::npos);
    std::sscanf(live.c_str() + sp, "\"start_pose\": [%lf, %lf, %lf", &sx, &sy, &sth);
    const rbpf::Pose2 start{sx, sy, sth};
    const auto pts = occupiedPoints(out);
    ASSERT_GT(pts.size(), 300u) << "occupied cells in map.pgm";
    std::size_t on_wall = 0;
    for (const auto& [x, y] : pts) {
        const auto p = start.oplus(align.oplus({x, y, 0.0}));
        const int cx = world.cellX(p.x), cy = world.cellY(p.y);
        if (!world.inside(cx, cy) || clearance[world.index(cx, cy)] <= 0.10) ++on_wall;
    }
    const double fraction = static_cast<double>(on_wall) / static_cast<double>(pts.size());
    std::printf("map: %zu occupied cells, %.1f %% within 0.10 m of a world wall\n", pts.size(),
                100.0 * fraction);
    // Observed 99.0-100 % over 4 sessions beside another test on 2 cores (live timing varies
    // the data); a broken scan geometry or time base falls far below.
    EXPECT_GT(fraction, 0.9);

    // The live odometry (driver + interpolation to scan times) against the ground truth.
    const auto odo = readTrajectory(out + "/odometry.txt");
    ASSERT_EQ(odo.size(), truth.size());
    double odo_worst = 0.0;
    for (std::size_t i = 0; i < odo.size(); ++i)
        odo_worst = std::max(odo_worst, std::hypot(odo[i].x - truth[i].x, odo[i].y - truth[i].y));
    std::printf("odometry: worst position error %.4f m\n", odo_worst);
    EXPECT_LT(odo_worst, 0.02);

    // The recording replays through `rbpf map` to the same trajectory.
    const std::string replay = dir.file("replay");
    const auto m = runCommand("timeout 60 " + rbpfExe() + " map " +
                              shellQuote(out + "/live.rawlog") + " --out " + shellQuote(replay) +
                              " --filter basic --set linear_update=0.3 --set angular_update=0.25"
                              " --set srr=0.01 --set stt=0.02 --particles 30 --seed 3 --quiet");
    ASSERT_EQ(m.exit_code, 0) << m.output;
    const auto again = readTrajectory(replay + "/trajectory.txt");
    ASSERT_EQ(again.size(), est.size());
    double diff = 0.0;
    for (std::size_t i = 0; i < est.size(); ++i)
        diff = std::max({diff, std::fabs(again[i].x - est[i].x), std::fabs(again[i].y - est[i].y),
                         std::fabs(rbpf::wrapAngle(again[i].theta - est[i].theta))});
    std::printf("replay: largest difference to the live trajectory %.3g\n", diff);
    EXPECT_LT(diff, 1e-6);
}

TEST(LiveCli, CablesPulledThenCtrlCSavesEveryReceivedStep) {
    TempDir dir;
    const std::string out = dir.file("session");
    // The session pulls both cables 1.5 s in (the pty comes back 1 s later); Ctrl-C (SIGINT)
    // 4 s after the recording started.
    const std::string exe = std::string(RBPF_BIN_DIR) + "/rbpf";
    const std::string log = dir.file("live.log");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        std::freopen(log.c_str(), "w", stderr);
        std::freopen("/dev/null", "w", stdout);
        ::execl(exe.c_str(), exe.c_str(), "live", "--simulated", "--out", out.c_str(), "--drop-at",
                "1.5", "--particles", "4", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const auto waitFor = [](const std::function<bool()>& cond, double timeout_s) {
        const auto end =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
        while (!cond() && std::chrono::steady_clock::now() < end)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return cond();
    };
    const bool recording =
        waitFor([&] { return std::filesystem::exists(out + "/live.rawlog"); }, 20.0);
    if (recording) std::this_thread::sleep_for(std::chrono::seconds(4));
    ::kill(pid, SIGINT);
    int status = -1;
    bool reaped = false;
    const bool exited =
        waitFor([&] { return reaped || (reaped = ::waitpid(pid, &status, WNOHANG) == pid); }, 20.0);
    if (!exited) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
    }
    ASSERT_TRUE(recording) << readFile(log);
    ASSERT_TRUE(exited) << "rbpf live did not stop within 20 s of SIGINT";
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(log);
    for (const char* f : {"map.png", "map.pgm", "trajectory.txt", "report.json", "live.rawlog"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    const std::string live = readFile(out + "/live.json");
    EXPECT_NE(live.find("\"stop_reason\": \"interrupted\""), std::string::npos) << live;
    const long long received = jsonInt(live, "scans_received");
    EXPECT_GT(received, 10);
    EXPECT_EQ(jsonInt(live, "steps_recorded"), received) << live;
    EXPECT_EQ(jsonInt(live, "steps_processed"), received) << live;
    const auto lidar = live.find("\"lidar\"");
    const auto kobuki = live.find("\"kobuki\"");
    ASSERT_NE(lidar, std::string::npos);
    ASSERT_NE(kobuki, std::string::npos);
    EXPECT_GE(jsonInt(live.substr(lidar), "reconnects"), 1) << live;
    EXPECT_GE(jsonInt(live.substr(kobuki), "reconnects"), 1) << live;
    // The rawlog holds every received step.
    const auto info =
        runCommand(rbpfExe() + " map " + shellQuote(out + "/live.rawlog") + " --out " +
                   shellQuote(dir.file("replay")) + " --particles 2 --quiet");
    ASSERT_EQ(info.exit_code, 0) << info.output;
    EXPECT_EQ(static_cast<long long>(readTrajectory(dir.file("replay") + "/trajectory.txt").size()),
              received);
    std::printf("disconnect: %lld scans received, %lld recorded\n", received,
                jsonInt(live, "steps_recorded"));
}

TEST(LiveCli, BadConfigKeyIsNamed) {
    TempDir dir;
    writeFile(dir.file("bad.yaml"), "simulated: true\nlidar:\n  driver: hokuyo\n  prot: 1\n");
    const auto r = runCommand(rbpfExe() + " live " + shellQuote(dir.file("bad.yaml")) + " --out " +
                              shellQuote(dir.file("o")));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("lidar.prot"), std::string::npos) << r.output;
    writeFile(dir.file("bad2.yaml"), "simulated: true\nfilter:\n  particels: 3\n");
    const auto r2 = runCommand(rbpfExe() + " live " + shellQuote(dir.file("bad2.yaml")) +
                               " --out " + shellQuote(dir.file("o")));
    EXPECT_EQ(r2.exit_code, 1) << r2.output;
    EXPECT_NE(r2.output.find("filter.particels"), std::string::npos) << r2.output;
    writeFile(dir.file("bad3.yaml"), "simulated: maybe\n");
    const auto r3 = runCommand(rbpfExe() + " live " + shellQuote(dir.file("bad3.yaml")) +
                               " --out " + shellQuote(dir.file("o")));
    EXPECT_EQ(r3.exit_code, 1) << r3.output;
    EXPECT_NE(r3.output.find("bad3.yaml: simulated: 'maybe' is not a boolean"), std::string::npos)
        << r3.output;
}

TEST(LiveCli, MissingDeviceIsReportedClearly) {
    TempDir dir;
    writeFile(dir.file("hw.yaml"),
              "connect_timeout_s: 0.5\nkobuki:\n  port: /nonexistent/kobuki\n"
              "lidar:\n  driver: hokuyo\n  port: /nonexistent/ttyACM0\n");
    const auto r = runCommand(rbpfExe() + " live " + shellQuote(dir.file("hw.yaml")) + " --out " +
                              shellQuote(dir.file("o")));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("kobuki: cannot open /nonexistent/kobuki"), std::string::npos)
        << r.output;
}

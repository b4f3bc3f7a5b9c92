// End-to-end: the real `rbpf` executable simulating, mapping and evaluating.
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/io/Source.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"

namespace {

using rbpf::test::rbpfExe;
using rbpf::test::readFile;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

rbpf::test::CommandResult sim(const std::string& args) {
    return runCommand(rbpfExe() + " sim " + args);
}

const char* kOutputs[] = {"sim.rawlog", "sim.clf",       "groundtruth.txt", "odometry.txt",
                          "map.png",    "map.pgm",       "map.yaml",        "sim.relations",
                          "sim.loops",  "waypoints.txt", "sim.yaml"};

TEST(SimCli, SameSeedGivesIdenticalBytes) {
    TempDir dir;
    const std::string opts =
        " --world lab --seed 7 --dropout 0.05 --spurious 0.02 --gyro --format sf --out ";
    const auto a = sim(opts + shellQuote(dir.file("a")));
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const auto b = sim(opts + shellQuote(dir.file("b")));
    ASSERT_EQ(b.exit_code, 0) << b.output;
    for (const char* name : kOutputs) {
        const std::string fa = readFile(dir.file("a/") + name);
        EXPECT_FALSE(fa.empty()) << name;
        EXPECT_TRUE(fa == readFile(dir.file("b/") + name)) << name << " differs between runs";
    }
    const auto c =
        sim(" --world lab --seed 8 --dropout 0.05 --spurious 0.02 --gyro --format sf --out " +
            shellQuote(dir.file("c")));
    ASSERT_EQ(c.exit_code, 0) << c.output;
    EXPECT_NE(readFile(dir.file("a/sim.clf")), readFile(dir.file("c/sim.clf")));
}

/// A map_server PGM and its YAML's resolution and origin.
struct Pgm {
    int width = 0, height = 0;
    std::string pixels;
    double resolution = 0, origin_x = 0, origin_y = 0;
    bool occupiedAt(double x, double y) const {
        const int cx = static_cast<int>(std::floor((x - origin_x) / resolution));
        const int cy = static_cast<int>(std::floor((y - origin_y) / resolution));
        if (cx < 0 || cy < 0 || cx >= width || cy >= height) return false;
        return pixels[static_cast<std::size_t>((height - 1 - cy) * width + cx)] == 0;
    }
};

Pgm readMap(const std::string& dir) {
    Pgm m;
    std::istringstream yaml(readFile(dir + "/map.yaml"));
    for (std::string line; std::getline(yaml, line);) {
        if (line.rfind("resolution:", 0) == 0) m.resolution = std::atof(line.c_str() + 11);
        if (line.rfind("origin:", 0) == 0)
            std::sscanf(line.c_str(), "origin: [%lf, %lf", &m.origin_x, &m.origin_y);
    }
    const std::string pgm = readFile(dir + "/map.pgm");
    std::istringstream head(pgm);
    std::string magic;
    int maxval = 0;
    head >> magic >> m.width >> m.height >> maxval;
    const auto offset = static_cast<std::size_t>(head.tellg()) + 1;
    m.pixels = pgm.substr(offset);
    EXPECT_EQ(magic, "P5");
    EXPECT_EQ(m.pixels.size(), static_cast<std::size_t>(m.width * m.height));
    return m;
}

/// Fraction of the occupied cells of `a` that have an occupied cell of `b` within one cell.
double withinOneCell(const Pgm& a, const Pgm& b, std::size_t& count) {
    std::size_t near = 0;
    count = 0;
    for (int row = 0; row < a.height; ++row)
        for (int cx = 0; cx < a.width; ++cx) {
            if (a.pixels[static_cast<std::size_t>(row * a.width + cx)] != 0) continue;
            const int cy = a.height - 1 - row;
            const double x = a.origin_x + (cx + 0.5) * a.resolution;
            const double y = a.origin_y + (cy + 0.5) * a.resolution;
            // Wall faces only: a wall cell with a free 4-neighbour (what a lidar can see).
            bool edge = false;
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nx = cx + dx, nrow = row - dy;
                if (nx >= 0 && nx < a.width && nrow >= 0 && nrow < a.height &&
                    static_cast<unsigned char>(
                        a.pixels[static_cast<std::size_t>(nrow * a.width + nx)]) == 254)
                    edge = true;
            }
            if (!edge) continue;
            ++count;
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx)
                    found = b.occupiedAt(x + dx * a.resolution, y + dy * a.resolution);
            near += found ? 1 : 0;
        }
    return count ? static_cast<double>(near) / static_cast<double>(count) : 0.0;
}

TEST(SimCli, NoiselessCorridorMapsOntoTheGroundTruthWithinOneCell) {
    TempDir dir;
    // There and back, so both end walls are seen.
    const auto s = sim("--world corridor --exact --waypoints '1,1;11,1;1,1' --out " +
                       shellQuote(dir.file("sim")));
    ASSERT_EQ(s.exit_code, 0) << s.output;

    // The ground truth is the commanded path: (1,1) to (11,1) along +x at 0.05 m per scan
    // (0.5 m/s, 10 Hz), a half turn on the spot (pi at 0.8 rad/s), and back along -x.
    const auto truth = rbpf::eval::readTrajectory(dir.file("sim/groundtruth.txt"));
    ASSERT_EQ(truth.size(), static_cast<std::size_t>(std::floor((40.0 + M_PI / 0.8) * 10)) + 1);
    for (std::size_t k = 0; k < truth.size(); ++k) {
        EXPECT_NEAR(truth[k].pose.y, 1.0, 1e-6) << k;
        EXPECT_NEAR(truth[k].t - truth[0].t, 0.1 * static_cast<double>(k), 1e-5) << k;
        if (k <= 200) {
            EXPECT_NEAR(truth[k].pose.x, 1.0 + 0.05 * static_cast<double>(k), 1e-6) << k;
            EXPECT_NEAR(truth[k].pose.theta, 0.0, 1e-6) << k;
        } else {
            EXPECT_GE(truth[k].pose.x, 1.0 - 1e-6) << k;
            EXPECT_LE(truth[k].pose.x, 11.0 + 1e-6) << k;
        }
    }
    EXPECT_NEAR(truth.back().pose.x, 1.0, 0.05);
    EXPECT_NEAR(std::abs(truth.back().pose.theta), M_PI, 1e-6);
    // Both logs read back with the same steps; zero-noise odometry is the ground truth.
    for (const char* log : {"sim/sim.rawlog", "sim/sim.clf"}) {
        auto source = rbpf::io::openSource(dir.file(log));
        std::size_t n = 0;
        while (auto step = source->next()) {
            ASSERT_LT(n, truth.size()) << log;
            EXPECT_NEAR(step->timestamp, truth[n].t, 1e-5) << log;
            EXPECT_NEAR(step->odometry.x, truth[n].pose.x, 1e-5) << log;
            EXPECT_NEAR(step->odometry.y, truth[n].pose.y, 1e-5) << log;
            ASSERT_EQ(step->scan.size(), 181u) << log;
            if (n <= 200) {  // straight ahead: the corridor's end wall face at x = 11.85
                EXPECT_NEAR(step->scan.ranges[90], 11.85 - truth[n].pose.x, 1e-3)
                    << log << " " << n;
            }
            ++n;
        }
        EXPECT_EQ(n, truth.size()) << log;
    }

    const auto m = runCommand(rbpfExe() + " map " + shellQuote(dir.file("sim/sim.rawlog")) +
                              " --filter basic --particles 1 --seed 3 --quiet"
                              " --set srr=0 --set srt=0 --set str=0 --set stt=0"
                              " --set sigma0=0.000001 --set sigma0_theta=0.000001 --out " +
                              shellQuote(dir.file("map")));
    ASSERT_EQ(m.exit_code, 0) << m.output;
    const Pgm truth_map = readMap(dir.file("sim"));
    const Pgm estimate = readMap(dir.file("map"));
    std::size_t n_est = 0, n_truth = 0;
    const double est_in_truth = withinOneCell(estimate, truth_map, n_est);
    const double truth_in_est = withinOneCell(truth_map, estimate, n_truth);
    std::printf(
        "estimate occupied cells near a true wall: %.4f of %zu; true wall faces near an "
        "estimated wall: %.4f of %zu\n",
        est_in_truth, n_est, truth_in_est, n_truth);
    EXPECT_GT(n_est, 200u);
    EXPECT_GE(est_in_truth, 0.99) << "estimated walls where there are none";
    EXPECT_GE(truth_in_est, 0.95) << "true walls missing from the estimate";
}

TEST(SimCli, GroundTruthScoresZeroOnItsOwnRelations) {
    TempDir dir;
    const auto s = sim("--world lab --seed 3 --laps 2 --out " + shellQuote(dir.file("sim")));
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const std::string gt = shellQuote(dir.file("sim/groundtruth.txt"));
    const auto e = runCommand(rbpfExe() + " eval --estimate " + gt + " --reference " + gt +
                              " --relations " + shellQuote(dir.file("sim/sim.relations")) +
                              " --relations " + shellQuote(dir.file("sim/sim.loops")) + " --json");
    ASSERT_EQ(e.exit_code, 0) << e.output;
    // Every "mean" and "std" of the report (ATE and both relation sets) is ~0 (%.6f rounding).
    std::size_t pos = 0, values = 0;
    while ((pos = e.output.find("\"mean\": ", pos)) != std::string::npos) {
        pos += 8;
        EXPECT_LT(std::abs(std::atof(e.output.c_str() + pos)), 1e-4) << e.output;
        ++values;
    }
    EXPECT_EQ(values, 5u) << e.output;  // ate.mean + 2 x (translation, rotation)
    EXPECT_EQ(e.output.find("\"count\": 0"), std::string::npos) << "relations must not be empty";
    EXPECT_EQ(e.output.find("\"unmatched\": 1"), std::string::npos);
    // And the loops really are loops: >= 30 scans apart, < 1.5 m.
    const auto loops = rbpf::eval::readRelations(dir.file("sim/sim.loops"));
    ASSERT_FALSE(loops.empty());
    for (const auto& r : loops) {
        EXPECT_GE(r.t2 - r.t1, 2.9999);
        EXPECT_LT(std::hypot(r.delta.x, r.delta.y), 1.5);
    }
}

TEST(SimCli, YamlConfigEqualsTheSameOptions) {
    TempDir dir;
    const std::string cfg =
        dir.write("c.yaml",
                  "world: corridor\nexact: true\nseed: 5\n"
                  "waypoints: [[1, 1], [6, 1.2]]\nbeams: 91\nrange_noise: 0.02\n");
    const auto y = sim(shellQuote(cfg) + " --out " + shellQuote(dir.file("y")));
    ASSERT_EQ(y.exit_code, 0) << y.output;
    const auto c =
        sim("--world corridor --exact --seed 5 --waypoints '1,1;6,1.2' --beams 91 "
            "--range-noise 0.02 --out " +
            shellQuote(dir.file("c")));
    ASSERT_EQ(c.exit_code, 0) << c.output;
    EXPECT_TRUE(readFile(dir.file("y/sim.clf")) == readFile(dir.file("c/sim.clf")));
    EXPECT_TRUE(readFile(dir.file("y/sim.yaml")) == readFile(dir.file("c/sim.yaml")));
    // A world read back from the simulator's own map.yaml is the same world.
    const auto r =
        sim("--world " + shellQuote(dir.file("c/map.yaml")) +
            " --exact --waypoints '1,1;6,1.2' --beams 91 --out " + shellQuote(dir.file("r")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(readFile(dir.file("r/map.pgm")) == readFile(dir.file("c/map.pgm")));
}

TEST(SimCli, BadValuesAreConfigErrorsNamingTheOption) {
    TempDir dir;
    const std::string out = " --out " + shellQuote(dir.file("x"));
    const std::vector<std::pair<std::string, std::string>> cases{
        {"--beams 1", "--beams"},
        {"--fov abc", "--fov"},
        {"--range-noise -1", "--range-noise"},
        {"--dropout 1.5", "--dropout"},
        {"--speed 0", "--speed"},
        {"--world castle", "--world"},
        {"--format xyz", "--format"},
        {"--waypoints '1,1;50,50'", "--waypoints"},
        {"--no-such-option 3", "--no-such-option"},
    };
    for (const auto& [args, option] : cases) {
        const auto r = sim(args + out);
        EXPECT_EQ(r.exit_code, 1) << args << ": " << r.output;
        EXPECT_NE(r.output.find(option), std::string::npos) << args << ": " << r.output;
    }
    const std::string cfg = dir.write("bad.yaml", "world: lab\nbeems: 10\n");
    const auto y = sim(shellQuote(cfg) + out);
    EXPECT_EQ(y.exit_code, 1) << y.output;
    EXPECT_NE(y.output.find("beems"), std::string::npos) << y.output;
    const auto missing = sim("--world lab");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.output.find("--out"), std::string::npos) << missing.output;
}

}  // namespace

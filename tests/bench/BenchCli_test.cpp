#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"

#include <mrpt/img/CImage.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using rbpf::test::readFile;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

// The number in column `name` of a results.csv row, given the header; -1 for an empty cell.
double csvNumber(const std::string& header, const std::string& row, const std::string& name) {
    std::vector<std::string> cells, names;
    std::istringstream h(header), c(row);
    for (std::string x; std::getline(h, x, ',');) names.push_back(x);
    for (std::string x; std::getline(c, x, ',');) cells.push_back(x);
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i)
        if (names[i] == name) return cells[i].empty() ? -1.0 : std::stod(cells[i]);
    ADD_FAILURE() << name << " not in " << row;
    return -1.0;
}

// A small corridor, basic and annealed-ga at N = 3 and 6, seeds 1 and 2, plus a filter that
// does not exist: 12 runs, 4 of which must fail without stopping the bench.
rbpf::test::CommandResult runTinyBench(const fs::path& dir) {
    std::ofstream spec(dir / "tiny.yaml");
    spec << "name: tiny\n"
            "description: two filters x two particle counts x two seeds on a corridor\n"
            "datasets:\n"
            "  - name: corridor\n"
            "    sim: {world: corridor, seed: 3, waypoints: \"1,1;6,1\"}\n"
            "filters:\n"
            "  - basic\n"
            "  - label: annealed-ga P\n"
            "    filter: annealed-ga\n"
            "    params: {mode: P, threads: 1}\n"
            "  - label: broken\n"
            "    filter: no-such-filter\n"
            "particles: [3, 6]\n"
            "seeds: [1, 2]\n"
            "target: {metric: map_recall, at_least: 0.0}\n";
    spec.close();
    const std::string cmd = rbpf::test::rbpfExe() + " bench " +
                            shellQuote((dir / "tiny.yaml").string()) + " --out " +
                            shellQuote((dir / "out").string()) + " -j 2 --commit abc123";
    return runCommand(cmd);
}

void checkCompletesDespiteAFailingFilter(const rbpf::test::CommandResult& result) {
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("12 runs, 4 failed"), std::string::npos) << result.output;
}

void checkResultsCsvHasOneRowPerRun(const fs::path& dir) {
    const auto rows = lines(readFile(dir / "out" / "results.csv"));
    ASSERT_EQ(rows.size(), 13u) << "header + 12 runs";
    EXPECT_EQ(rows[0].rfind("dataset,label,filter,particles,seed,status", 0), 0u) << rows[0];
    std::size_t ok = 0, failed = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].find(",ok,") != std::string::npos) ++ok;
        if (rows[i].find(",failed,") != std::string::npos) {
            ++failed;
            EXPECT_NE(rows[i].find("\"broken\""), std::string::npos) << rows[i];
            EXPECT_NE(rows[i].find("no-such-filter"), std::string::npos)
                << "stderr tail recorded: " << rows[i];
        }
    }
    EXPECT_EQ(ok, 8u);
    EXPECT_EQ(failed, 4u);
}

void checkRunsHaveTheirOwnFoldersWithMetrics(const fs::path& dir) {
    for (const char* label : {"basic", "annealed-ga P"})
        for (const char* n : {"N3", "N6"})
            for (const char* s : {"s1", "s2"}) {
                const fs::path run = dir / "out" / "runs" / "corridor" / label / n / s;
                EXPECT_TRUE(fs::exists(run / "report.json")) << run;
                EXPECT_TRUE(fs::exists(run / "command.txt")) << run;
            }
    EXPECT_TRUE(fs::exists(dir / "out" / "datasets" / "corridor" / "groundtruth.txt"));
    // Every successful row has an ATE, a map recall and a wall time.
    const auto rows = lines(readFile(dir / "out" / "results.csv"));
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].find(",ok,") == std::string::npos) continue;
        EXPECT_EQ(rows[i].find(",ok,0,,"), std::string::npos) << "no ATE: " << rows[i];
    }
}

void checkReportHasIntervalsAndProvenance(const fs::path& dir) {
    const std::string md = readFile(dir / "out" / "report.md");
    EXPECT_NE(md.find("# Bench `tiny`"), std::string::npos);
    EXPECT_NE(md.find("abc123"), std::string::npos) << "the commit given";
    EXPECT_NE(md.find("rbpf bench"), std::string::npos) << "the exact command";
    EXPECT_NE(md.find("CPUs"), std::string::npos);
    EXPECT_NE(md.find("## corridor"), std::string::npos);
    // 2 good filters x 2 N rows in each of the two tables carry "mean ± half width" cells.
    EXPECT_GE(count(md, "| basic | 3 | 2/2 |"), 2u) << md;
    EXPECT_GE(count(md, "| annealed-ga P | 6 | 2/2 |"), 2u) << md;
    EXPECT_GE(count(md, " ± "), 8u) << md;
    EXPECT_NE(md.find("| broken | 3 | 0/2 |"), std::string::npos) << md;
    EXPECT_NE(md.find("## Failed runs"), std::string::npos);
    EXPECT_NE(md.find("Fewest particles reaching map_recall"), std::string::npos);
    EXPECT_NE(md.find("| basic | 3 |"), std::string::npos);
}

void checkPlotsDecodeAsPng(const fs::path& dir) {
    for (const char* name :
         {"ate", "time", "cpu", "memory", "neff", "alpha", "error", "resampling"}) {
        const fs::path p = dir / "out" / "plots" / (std::string("corridor-") + name + ".png");
        ASSERT_TRUE(fs::exists(p)) << p;
        EXPECT_EQ(readFile(p).substr(1, 3), "PNG") << p;
        mrpt::img::CImage img;
        ASSERT_TRUE(img.loadFromFile(p.string())) << p;
        EXPECT_EQ(img.getWidth(), 800u);
        EXPECT_EQ(img.getHeight(), 500u);
    }
}

// One bench run (about 15 s) checked from every side.
TEST(BenchCli, TinySpecProducesEveryFileAndRecordsFailures) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    const auto result = runTinyBench(dir);
    {
        SCOPED_TRACE("CompletesDespiteAFailingFilter");
        checkCompletesDespiteAFailingFilter(result);
    }
    {
        SCOPED_TRACE("ResultsCsvHasOneRowPerRun");
        checkResultsCsvHasOneRowPerRun(dir);
    }
    {
        SCOPED_TRACE("RunsHaveTheirOwnFoldersWithMetrics");
        checkRunsHaveTheirOwnFoldersWithMetrics(dir);
    }
    {
        SCOPED_TRACE("ReportHasIntervalsAndProvenance");
        checkReportHasIntervalsAndProvenance(dir);
    }
    {
        SCOPED_TRACE("PlotsDecodeAsPng");
        checkPlotsDecodeAsPng(dir);
    }
    {
        // --rescore runs nothing and rebuilds the same rows from the run folders.
        SCOPED_TRACE("Rescore");
        const std::string before = readFile(dir / "out" / "results.csv");
        fs::remove(dir / "out" / "results.csv");
        const auto r = runCommand(rbpf::test::rbpfExe() + " bench " +
                                  shellQuote((dir / "tiny.yaml").string()) + " --out " +
                                  shellQuote((dir / "out").string()) + " --rescore --quiet");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const std::string after = readFile(dir / "out" / "results.csv");
        EXPECT_EQ(lines(after).size(), 13u);
        EXPECT_EQ(count(after, ",ok,"), 8u);
        // The failed runs have no report.json: rescored as not finished, not as ok.
        EXPECT_EQ(count(after, "not finished"), 4u) << after;
        EXPECT_EQ(count(before, ",ok,"), count(after, ",ok,"));
    }
}

// MRPT's rbpf-slam as a peer beside a filter, with the shipped configuration (bench/peers):
// freiburg-101 at 2 particles. Its row is measured by the bench (CPU and peak memory of the
// process), its trajectory (the filter's mean after each scan) scored against the reference as
// the filter's is; a peer that is not installed fails its own rows only.
TEST(BenchCli, APeerRunsOnTheSameLogMeasuredAndScoredBesideTheFilters) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    std::ofstream spec(dir / "peer.yaml");
    spec << "datasets_dir: " << RBPF_DATASETS_DIR
         << "\n"
            "datasets:\n"
            "  - radish: freiburg-101\n"
            "filters:\n"
            "  - basic\n"
            "  - label: rbpf-slam\n"
            "    peer: rbpf-slam\n"
            "    config: "
         << RBPF_BENCH_SPEC_DIR
         << "/peers/rbpf-slam.ini\n"
            "  - label: missing\n"
            "    peer: no-such-peer-program\n"
            "    config: "
         << RBPF_BENCH_SPEC_DIR
         << "/peers/rbpf-slam.ini\n"
            "particles: [2]\n"
            "seeds: [3]\n"
            "map_args: [--set, output.octomap=false]\n";
    spec.close();
    const auto r =
        runCommand(rbpf::test::rbpfExe() + " bench " + shellQuote((dir / "peer.yaml").string()) +
                   " --out " + shellQuote((dir / "out").string()) + " --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;  // a failed run is a row, not the bench's failure
    const std::string csv = readFile(dir / "out" / "results.csv");
    const auto rows = lines(csv);
    ASSERT_EQ(rows.size(), 4u) << r.output << csv;
    const auto column = [&](const std::string& row, const std::string& name) {
        return csvNumber(rows[0], row, name);
    };
    const std::string& filter = rows[1];
    const std::string& peer = rows[2];
    ASSERT_EQ(peer.rfind("\"freiburg-101\",\"rbpf-slam\",\"rbpf-slam\",2,3,ok,0", 0), 0u) << csv;
    const fs::path run = dir / "out" / "runs" / "freiburg-101" / "rbpf-slam" / "N2" / "s3";
    const std::string ini = readFile(run / "peer.ini");
    EXPECT_NE(ini.find("sampleSize=2\n"), std::string::npos);
    EXPECT_NE(ini.find("RANDOM_SEED=3\n"), std::string::npos);
    EXPECT_NE(ini.find("logOutput_dir=" + (run / "output").string() + "\n"), std::string::npos);
    EXPECT_EQ(ini.find('@'), std::string::npos) << "every placeholder filled";
    // A pose per scan of the log but the first: rbpf-slam reads action and observation pairs,
    // and the first scan comes before any action.
    const std::size_t peer_poses = lines(readFile(run / "trajectory.txt")).size();
    const std::size_t filter_poses = lines(readFile(dir / "out" / "runs" / "freiburg-101" /
                                                    "basic" / "N2" / "s3" / "trajectory.txt"))
                                         .size();
    EXPECT_EQ(peer_poses + 1, filter_poses);
    // MRPT's libraries alone take more than 20 MB; the CPU time is the process's own.
    EXPECT_GT(column(peer, "peak_rss_mb"), 20.0) << peer;
    EXPECT_GT(column(peer, "cpu_s"), 0.05) << peer;
    EXPECT_LT(column(peer, "cpu_s"), 2.0 * column(peer, "wall_s") + 0.1) << peer;
    EXPECT_GT(column(peer, "ms_per_scan"), 0.0) << peer;
    EXPECT_LT(column(peer, "ms_per_scan") * 1e-3, column(peer, "wall_s")) << peer;
    // A pose per scan near the reference: far from 0 (odometry noise) and from the map's size.
    const double ate = column(peer, "ate_rmse_m");
    EXPECT_GT(ate, 0.0) << peer;
    EXPECT_LT(ate, 3.0) << peer;
    EXPECT_NE(filter.find(",ok,"), std::string::npos) << filter;
    EXPECT_NE(rows[3].find("no-such-peer-program: cannot start process"), std::string::npos)
        << rows[3];
    const std::string report = readFile(dir / "out" / "report.md");
    EXPECT_NE(report.find("| rbpf-slam | 2 |"), std::string::npos) << report;
}

// freiburg-101 twice, as recorded and with its reference as the odometry, through `basic` with
// one particle and no motion noise, which follows whatever odometry it is given.
// A run's peak memory is its own whether `rbpf bench` starts it or a shell does: getrusage's
// peak would carry the bench's own size (about 20 MB more) into every run it starts.
TEST(BenchCli, ARunsPeakMemoryIsTheSameStartedByTheBenchOrAlone) {
    const TempDir dir;
    std::ofstream spec(dir.dir() / "one.yaml");
    spec << "datasets_dir: " << RBPF_DATASETS_DIR
         << "\nname: one\ndescription: one run\ndatasets:\n  - radish: aces\n"
            "filters:\n  - annealed-ga\nparticles: [1]\nseeds: [1]\n";
    spec.close();
    const auto bench = runCommand(rbpf::test::rbpfExe() + " bench " +
                                  shellQuote((dir.dir() / "one.yaml").string()) + " --out " +
                                  shellQuote((dir.dir() / "out").string()) + " -j 1 --quiet");
    ASSERT_EQ(bench.exit_code, 0) << bench.output;
    const auto alone =
        runCommand(rbpf::test::rbpfExe() + " map " +
                   shellQuote(std::string(RBPF_DATASETS_DIR) + "/radish/aces.clf.gz") +
                   " --filter annealed-ga --particles 1 --seed 1 --quiet --out " +
                   shellQuote((dir.dir() / "alone").string()));
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    const auto peak = [](const fs::path& report) {
        const std::string text = readFile(report);
        const auto at = text.find("\"peak_rss_bytes\":");
        EXPECT_NE(at, std::string::npos) << report;
        return at == std::string::npos ? 0.0 : std::stod(text.substr(at + 17));
    };
    const double by_bench = peak(dir.dir() / "out/runs/aces/annealed-ga/N1/s1/report.json");
    const double by_itself = peak(dir.dir() / "alone/report.json");
    EXPECT_GT(by_itself, 5e6);
    EXPECT_NEAR(by_bench, by_itself, 0.1 * by_itself);
}

TEST(BenchCli, ReferenceOdometryDatasetsRunOnTheReferencePoses) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    std::ofstream spec(dir / "exact.yaml");
    spec << "datasets_dir: " << RBPF_DATASETS_DIR
         << "\n"
            "datasets:\n"
            "  - radish: freiburg-101\n"
            "  - name: exact\n"
            "    radish: freiburg-101\n"
            "    odometry: reference\n"
            "filters:\n"
            "  - label: dead-reckoning\n"
            "    filter: basic\n"
            "    params: {srr: 0, srt: 0, str: 0, stt: 0, sigma0: 1e-6, sigma0_theta: 1e-6}\n"
            "particles: [1]\n"
            "map_args: [--set, output.octomap=false]\n";
    spec.close();
    const auto r =
        runCommand(rbpf::test::rbpfExe() + " bench " + shellQuote((dir / "exact.yaml").string()) +
                   " --out " + shellQuote((dir / "out").string()) + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string command = readFile(dir / "out" / "datasets" / "exact" / "command.txt");
    EXPECT_NE(command.find(" convert "), std::string::npos) << command;
    EXPECT_NE(command.find("--odometry-from"), std::string::npos) << command;
    EXPECT_NE(command.find("freiburg-101.ref.txt"), std::string::npos) << command;
    const auto rows = lines(readFile(dir / "out" / "results.csv"));
    ASSERT_EQ(rows.size(), 3u);
    const auto header = rows[0];
    const auto column = [&](const std::string& row, const std::string& name) {
        return csvNumber(header, row, name);
    };
    for (const auto& row : {rows[1], rows[2]}) {
        ASSERT_NE(row.find(",ok,"), std::string::npos) << row;
        if (row.rfind("\"exact\",", 0) == 0)
            EXPECT_LT(column(row, "ate_rmse_m"), 1e-3) << row;
        else
            EXPECT_GT(column(row, "ate_rmse_m"), 0.1) << row;
        // The cost columns come from each run's report.json: time per scan within the run's.
        const double ms = column(row, "ms_per_scan"), wall = column(row, "wall_s");
        EXPECT_GT(ms, 0.0) << row;
        EXPECT_LT(ms * 1e-3, wall) << row;
    }
}

TEST(BenchCli, ReferenceOdometryNeedsAReferenceAndARecordedLog) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    std::ofstream(dir / "my.clf") << "FLASER 3 1 2 3 0 0 0 1 0 0 5 h 5\n";
    const std::pair<const char*, const char*> cases[] = {
        {"  - name: x\n    log: my.clf\n    odometry: reference\n",
         "dataset 'x': odometry: reference needs a reference trajectory"},
        {"  - name: x\n    sim: {world: lab}\n    odometry: reference\n", "datasets[0].odometry"},
        {"  - name: x\n    log: my.clf\n    odometry: wheels\n", "datasets[0].odometry"},
    };
    for (const auto& [dataset, message] : cases) {
        std::ofstream bad(dir / "bad.yaml");
        bad << "datasets:\n" << dataset << "filters: [basic]\nparticles: [3]\n";
        bad.close();
        const auto r =
            runCommand(rbpf::test::rbpfExe() + " bench " + shellQuote((dir / "bad.yaml").string()) +
                       " --out " + shellQuote((dir / "bad-out").string()));
        EXPECT_EQ(r.exit_code, 1) << dataset << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << dataset << r.output;
    }
}

TEST(BenchCli, BadSpecIsAConfigErrorNamingTheKey) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    std::ofstream bad(dir / "bad.yaml");
    bad << "datasets:\n  - name: x\n    sim: {world: lab}\nfilters: [basic]\nparticles: [3]\n"
           "colour: blue\n";
    bad.close();
    const auto r =
        runCommand(rbpf::test::rbpfExe() + " bench " + shellQuote((dir / "bad.yaml").string()) +
                   " --out " + shellQuote((dir / "bad-out").string()));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("colour"), std::string::npos) << r.output;
}

TEST(BenchCli, TargetThresholdMustBeOneFiniteNumber) {
    const TempDir scratch;
    const fs::path& dir = scratch.dir();
    for (const char* value : {"0.1x", "1e999", "abc"}) {
        std::ofstream bad(dir / "bad.yaml");
        bad << "datasets:\n  - name: x\n    sim: {world: lab}\nfilters: [basic]\nparticles: [3]\n"
               "target: {metric: ate_rmse_m, at_most: "
            << value << "}\n";
        bad.close();
        const auto r =
            runCommand(rbpf::test::rbpfExe() + " bench " + shellQuote((dir / "bad.yaml").string()) +
                       " --out " + shellQuote((dir / "bad-out").string()));
        EXPECT_EQ(r.exit_code, 1) << value << ": " << r.output;
        EXPECT_NE(r.output.find("target.at_most"), std::string::npos) << value << ": " << r.output;
        EXPECT_FALSE(fs::exists(dir / "bad-out" / "results.csv")) << value;
    }
}

}  // namespace

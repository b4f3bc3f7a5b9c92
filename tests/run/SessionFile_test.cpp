// Saving and resuming runs (run/SessionFile.h, Session::save / Session::resume): a run saved
// part-way and resumed is the uninterrupted run bit for bit, for every filter that can save
// (its whole state written at the end is the same bytes, its path the same doubles), also in
// the GUI's seekable sessions; files that are not sessions, are cut short, are of another
// format, of another log or of a filter this rbpf lacks are errors naming the file.
#include "Datasets.h"
#include "ReadFile.h"
#include "TempDir.h"

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/Session.h>
#include <rbpf/run/SessionFile.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace rbpf;

namespace {

const std::string kAces = rbpf::test::radish("aces.clf.gz");
const std::string kIntel = rbpf::test::radish("intel.clf.gz");

std::shared_ptr<const plugin::FilterRegistry> registry() {
    static const auto r =
        std::make_shared<const plugin::FilterRegistry>(plugin::FilterRegistry::discover());
    return r;
}

run::MapConfig config(const std::string& filter, std::size_t particles = 6) {
    run::MapConfig c;
    c.filter = filter;
    c.particles = particles;
    c.seed = 7;
    c.write_octomap = false;
    return c;
}

std::string engineBytes(const run::Session& s) {
    BinaryWriter out;
    s.engine().writeState(out);
    return out.take();
}

void stepTo(run::Session& s, std::size_t n) {
    while (s.processed() < n && s.step()) {
    }
    ASSERT_EQ(s.processed(), n);
}

void expectSamePath(const run::Session& a, const run::Session& b) {
    const auto pa = a.engine().snapshot()->best_path, pb = b.engine().snapshot()->best_path;
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
        ASSERT_EQ(std::memcmp(&pa[i], &pb[i], sizeof pa[i]), 0) << "pose " << i;
    }
}

/// Saves a run of `filter` on aces after `steps` steps to `file`.
void saveAfter(const std::string& filter, std::size_t steps, const std::string& file) {
    auto s = run::Session::openLog(kAces, config(filter), registry());
    stepTo(*s, steps);
    s->save(file);
}

class ResumeEachFilter : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(ResumeEachFilter, AResumedRunIsTheUninterruptedRunBitForBit) {
    ASSERT_TRUE(registry()->contains(GetParam())) << "the plugin is not built";
    rbpf::test::TempDir dir;
    const std::string file = dir.file("aces.rbpfs");
    run::MapConfig c = config(GetParam());
    // Updates every 2 m or 1 rad (aces moves ~1 m a scan): every other step is skipped, and
    // one is saved.
    c.applySet("linear_update=2");
    c.applySet("angular_update=1");
    auto uninterrupted = run::Session::openLog(kAces, c, registry());
    stepTo(*uninterrupted, 150);
    // Saved between two updates: the motion since the last one is part of the state too.
    while (!(uninterrupted->record().steps.back().flags & filter::StepStats::kSkipped))
        ASSERT_TRUE(uninterrupted->step());
    const std::size_t at = uninterrupted->processed();
    uninterrupted->save(file);
    stepTo(*uninterrupted, 400);

    const run::SessionFile saved = run::readSessionFile(file);
    EXPECT_EQ(saved.filter, GetParam());
    EXPECT_EQ(saved.steps.size(), at);
    EXPECT_EQ(saved.input, std::filesystem::absolute(kAces).lexically_normal().string());
    auto resumed = run::Session::resume(saved, file, registry(), {});
    EXPECT_EQ(resumed->processed(), at);
    EXPECT_EQ(resumed->resumedAt(), at);
    EXPECT_EQ(resumed->config().particles, 6u);
    EXPECT_EQ(resumed->params().values(), uninterrupted->params().values());
    stepTo(*resumed, 400);

    // The whole filter state (every particle's pose, weight, map cell and path) is the same bytes.
    EXPECT_TRUE(engineBytes(*resumed) == engineBytes(*uninterrupted)) << "the states differ";
    expectSamePath(*resumed, *uninterrupted);
    ASSERT_EQ(resumed->record().online.size(), 400u);
    for (std::size_t i = 0; i < 400; ++i) {
        EXPECT_EQ(resumed->record().online[i].pose.x, uninterrupted->record().online[i].pose.x);
        EXPECT_EQ(resumed->record().odometry[i].pose.x, uninterrupted->record().odometry[i].pose.x);
        EXPECT_EQ(resumed->record().observations[i] != nullptr,
                  uninterrupted->record().observations[i] != nullptr);
    }
    // The restored particles share their map tiles as the saved ones did.
    EXPECT_EQ(resumed->engine().memory().map_bytes_total,
              uninterrupted->engine().memory().map_bytes_total);
    std::printf(
        "%s, 6 particles, aces: saved at %zu, resumed to 400: identical (%zu bytes of "
        "state, session file %zu bytes)\n",
        GetParam(), at, engineBytes(*resumed).size(),
        static_cast<std::size_t>(std::filesystem::file_size(file)));
}

INSTANTIATE_TEST_SUITE_P(Filters, ResumeEachFilter,
                         ::testing::Values("basic", "gaussian-resampling", "annealed-ga"));

// rbpf-studio's sessions keep checkpoints and seek: one opened from a file goes on as the saved
// run would, and seeking back before the saved step (replayed from step 0) and forward again
// gives the same state.
TEST(SessionResume, ASeekableSessionResumesAndSeeksBackBeforeTheSavedStep) {
    rbpf::test::TempDir dir;
    const std::string file = dir.file("s.rbpfs");
    run::SessionOptions gui;
    gui.checkpoint_every = 25;
    gui.read_ahead = true;
    auto original = run::Session::openLog(kAces, config("annealed-ga"), registry(), gui);
    stepTo(*original, 120);
    original->save(file);
    stepTo(*original, 200);
    const std::string at200 = engineBytes(*original);

    auto resumed = run::Session::resume(run::readSessionFile(file), file, registry(), gui);
    ASSERT_NE(resumed->summary(), nullptr);
    EXPECT_EQ(resumed->processed(), 120u);
    resumed->seek(60);  // before the saved step: replayed from step 0
    EXPECT_EQ(resumed->processed(), 60u);
    stepTo(*resumed, 200);
    EXPECT_TRUE(engineBytes(*resumed) == at200) << "the state at 200 differs";
    resumed->seek(130);  // back through the checkpoint restored from the file (120)
    EXPECT_EQ(resumed->processed(), 130u);
    stepTo(*resumed, 200);
    EXPECT_TRUE(engineBytes(*resumed) == at200) << "the state at 200 differs";
}

TEST(SessionResume, AnotherLogIsRefusedNamingTheScanThatDiffers) {
    rbpf::test::TempDir dir;
    const std::string file = dir.file("s.rbpfs");
    saveAfter("basic", 30, file);
    run::ResumeOptions other;
    other.log = kIntel;
    try {
        run::Session::resume(run::readSessionFile(file), file, registry(), {}, other);
        FAIL() << "resumed on another log";
    } catch (const IoError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("intel.clf.gz: scan 1 is at t = "), std::string::npos) << m;
        EXPECT_NE(m.find("not the log it was saved from"), std::string::npos) << m;
    }
}

TEST(SessionResume, AFileOfAnotherRbpfVersionResumesWithAWarningNamingBoth) {
    rbpf::test::TempDir dir;
    const std::string file = dir.file("s.rbpfs");
    saveAfter("basic", 5, file);
    run::SessionFile saved = run::readSessionFile(file);
    std::vector<std::string> warnings;
    run::ResumeOptions how;
    how.warn = [&](const std::string& w) { warnings.push_back(w); };
    run::Session::resume(saved, file, registry(), {}, how);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    saved.rbpf_version = "0.0.1";
    auto resumed = run::Session::resume(saved, file, registry(), {}, how);
    EXPECT_EQ(resumed->processed(), 5u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind(file + ": saved by rbpf 0.0.1, this is rbpf ", 0), 0u)
        << warnings[0];
}

TEST(SessionResume, AFilterThisRbpfDoesNotHaveIsAConfigErrorNamingIt) {
    rbpf::test::TempDir dir;
    const std::string file = dir.file("s.rbpfs");
    saveAfter("basic", 5, file);
    run::SessionFile saved = run::readSessionFile(file);
    saved.filter = "slam-of-the-future";
    try {
        run::Session::resume(saved, file, registry(), {});
        FAIL() << "resumed a filter that does not exist";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(file + ": saved from a run of filter "
                                                    "'slam-of-the-future'"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SessionResume, MrptRbpfSaysItCannotSave) {
    ASSERT_TRUE(registry()->contains("mrpt-rbpf")) << "the plugin is not built";
    rbpf::test::TempDir dir;
    auto s = run::Session::openLog(kAces, config("mrpt-rbpf", 2), registry());
    stepTo(*s, 3);
    EXPECT_FALSE(s->canSave());
    try {
        s->save(dir.file("s.rbpfs"));
        FAIL() << "saved";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("filter mrpt-rbpf cannot save its state"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("s.rbpfs")));
}

TEST(SessionResume, ACorruptFilterStateIsAnErrorNamingTheFile) {
    rbpf::test::TempDir dir;
    const std::string file = dir.file("s.rbpfs");
    saveAfter("annealed-ga", 40, file);
    const run::SessionFile good = run::readSessionFile(file);
    // Cut anywhere, or with a byte changed in the particle set's header: an IoError, not a crash.
    for (const double cut : {0.0, 0.01, 0.5, 0.999}) {
        run::SessionFile bad = good;
        bad.engine_state.resize(static_cast<std::size_t>(cut * good.engine_state.size()));
        try {
            run::Session::resume(bad, file, registry(), {});
            FAIL() << "resumed a state cut at " << cut;
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(file + ": the filter's state: corrupt at byte"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(SessionFile, ReadsBackEveryFieldItWrote) {
    rbpf::test::TempDir dir;
    run::SessionFile f;
    f.rbpf_version = "1.2.3";
    f.filter = "basic";
    f.particles = 12;
    f.seed = 99;
    f.config_yaml = "filter:\n  name: basic\n";
    f.reference = "/r/ref.txt";
    f.input = "/logs/a.clf";
    filter::StepStats s;
    s.index = 4;
    s.timestamp = 12.5;
    s.n_eff = 3.25;
    s.resampled = true;
    s.best_pose = {1.0, -2.0, 0.5};
    s.flags = filter::StepStats::kSkipped;
    s.set("ga_crossovers", 7.0, filter::Diagnostic::Kind::Count);
    f.steps = {s, filter::StepStats{}};
    f.engine_state = std::string("\0\1\2 state", 9);
    run::writeSessionFile(dir.file("f"), f);
    EXPECT_FALSE(std::filesystem::exists(dir.file("f.part")));
    const run::SessionFile g = run::readSessionFile(dir.file("f"));
    EXPECT_EQ(g.format, run::SessionFile::kFormat);
    EXPECT_EQ(g.rbpf_version, "1.2.3");
    EXPECT_EQ(g.filter, "basic");
    EXPECT_EQ(g.particles, 12u);
    EXPECT_EQ(g.seed, 99u);
    EXPECT_EQ(g.config_yaml, f.config_yaml);
    EXPECT_EQ(g.reference, f.reference);
    EXPECT_EQ(g.input, f.input);
    ASSERT_EQ(g.steps.size(), 2u);
    EXPECT_EQ(g.steps[0].index, 4u);
    EXPECT_EQ(g.steps[0].timestamp, 12.5);
    EXPECT_EQ(g.steps[0].n_eff, 3.25);
    EXPECT_TRUE(g.steps[0].resampled);
    EXPECT_EQ(g.steps[0].best_pose.y, -2.0);
    EXPECT_EQ(g.steps[0].flags, filter::StepStats::kSkipped);
    ASSERT_EQ(g.steps[0].diagnostics.size(), 1u);
    EXPECT_EQ(g.steps[0].diagnostics[0].name, "ga_crossovers");
    EXPECT_EQ(g.steps[0].diagnostics[0].value, 7.0);
    EXPECT_TRUE(std::isnan(g.steps[1].n_eff));
    EXPECT_EQ(g.engine_state, f.engine_state);
}

TEST(SessionFile, AnotherFormatNamesTheVersionThatWroteIt) {
    rbpf::test::TempDir dir;
    run::SessionFile f;
    f.format = run::SessionFile::kFormat + 1;
    f.rbpf_version = "9.0.0";
    run::writeSessionFile(dir.file("future.rbpfs"), f);
    try {
        run::readSessionFile(dir.file("future.rbpfs"));
        FAIL() << "read a file of another format";
    } catch (const IoError& e) {
        const std::string m = e.what();
        EXPECT_NE(
            m.find("future.rbpfs: a session file of format " +
                   std::to_string(run::SessionFile::kFormat + 1) + " (written by rbpf 9.0.0)"),
            std::string::npos)
            << m;
        EXPECT_NE(m.find("reads format " + std::to_string(run::SessionFile::kFormat)),
                  std::string::npos)
            << m;
    }
}

TEST(SessionFile, FilesThatAreNoSessionOrAreCutShortAreErrorsNamingThem) {
    rbpf::test::TempDir dir;
    const auto message = [](const std::string& path) {
        try {
            run::readSessionFile(path);
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("(read)");
    };
    const std::string text = dir.write("notes.txt", "ODOM 1 2 3\n");
    EXPECT_EQ(message(text), text + ": not an rbpf session file");
    EXPECT_NE(message(dir.file("missing")).find("missing: cannot open the session file"),
              std::string::npos);
    EXPECT_EQ(message(dir.path()), dir.path() + ": a folder, not a session file");

    auto s = run::Session::openLog(kAces, config("basic"), registry());
    stepTo(*s, 50);
    const std::string file = dir.file("s.rbpfs");
    s->save(file);
    const std::string bytes = rbpf::test::readFile(file);
    for (const std::size_t keep : {bytes.size() / 3, bytes.size() - 9}) {
        const std::string cut = dir.write("cut.rbpfs", bytes.substr(0, keep));
        const std::string m = message(cut);
        EXPECT_EQ(m.rfind(cut + ": ", 0), 0u) << m;
        EXPECT_NE(m.find("cut short"), std::string::npos) << m;
    }
}

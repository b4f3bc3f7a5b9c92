// run::Session in-process, on the first Steps of aces: what every front end relies on. Seeking
// back replays to the same poses; play(until) pauses there; real-time pacing waits the log's
// time over the speed; a stop ends a log run; a comparison shares one reading; finish() writes
// the folder and hands the end to an extension; the summary of a log read ahead is what
// summarizeLog says.
#include "Datasets.h"
#include "ReadFile.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogSummary.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/Session.h>
#include <rbpf/run/StepCache.h>

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>
#include <map>

using namespace rbpf;

namespace {

const std::string kAces = rbpf::test::radish("aces.clf.gz");

std::shared_ptr<const plugin::FilterRegistry> registry() {
    static const auto r =
        std::make_shared<const plugin::FilterRegistry>(plugin::FilterRegistry::discover());
    return r;
}

run::MapConfig config(const std::string& filter = "annealed-ga", std::size_t particles = 6) {
    run::MapConfig c;
    c.filter = filter;
    c.particles = particles;
    c.seed = 3;
    c.write_octomap = false;
    return c;
}

run::SessionOptions seekable(std::size_t every = 10) {
    run::SessionOptions o;
    o.checkpoint_every = every;
    return o;
}

// A finite list of Steps, as a device source would give them.
class ListSource : public io::Source {
   public:
    explicit ListSource(std::deque<io::Step> steps) : steps_(std::move(steps)) {}
    std::optional<io::Step> next() override {
        if (steps_.empty()) return std::nullopt;
        io::Step s = std::move(steps_.front());
        steps_.pop_front();
        return s;
    }
    double progress() const override { return -1.0; }
    std::string name() const override { return "list"; }

   private:
    std::deque<io::Step> steps_;
};

std::deque<io::Step> firstSteps(std::size_t n) {
    auto source = io::openSource(kAces);
    std::deque<io::Step> steps;
    while (steps.size() < n)
        if (auto s = source->next()) steps.push_back(std::move(*s));
    return steps;
}

// Records what the Session tells it; its source ends `after` Steps once stopped.
class RecordingExtension : public run::SessionExtension {
   public:
    void stopSource() override { ++stops; }
    std::string stopReason() const override { return "list done"; }
    void onStep(const run::RunRecord& record, const filter::StepStats&) override {
        seen.push_back(record.steps.size());
    }
    void sourceEnded() override { ended = true; }
    void finish(const std::string& dir, const run::Session& session) override {
        report_existed = std::filesystem::exists(dir + "/report.json");
        finished_with = session.processed();
    }
    int stops = 0;
    std::vector<std::size_t> seen;
    bool ended = false, report_existed = false;
    std::size_t finished_with = 0;
};

}  // namespace

TEST(Session, SeekingBackReplaysToTheSamePoses) {
    auto s = run::Session::openLog(kAces, config(), registry(), seekable(10));
    for (int i = 0; i < 35; ++i) ASSERT_TRUE(s->step());
    EXPECT_EQ(s->checkpoints(), 4u);  // steps 0, 10, 20, 30
    const run::RunRecord first = s->record();
    const double t34 = s->lastStep()->timestamp;

    s->seek(17);  // back: restores step 10, replays 7
    EXPECT_EQ(s->processed(), 17u);
    ASSERT_TRUE(s->lastStep());
    EXPECT_EQ(s->lastStep()->timestamp, first.online[16].t);
    while (s->processed() < 35) ASSERT_TRUE(s->step());
    EXPECT_EQ(s->lastStep()->timestamp, t34);
    for (std::size_t i = 0; i < 35; ++i) {
        EXPECT_EQ(s->record().online[i].pose.x, first.online[i].pose.x) << i;
        EXPECT_EQ(s->record().online[i].pose.theta, first.online[i].pose.theta) << i;
    }
    s->seek(0);
    EXPECT_EQ(s->processed(), 0u);
    EXPECT_FALSE(s->lastStep());
}

TEST(Session, PlayUntilPausesThereAndPacingWaitsLogTimeOverSpeed) {
    auto s = run::Session::openLog(kAces, config("basic", 2), registry(), seekable());
    s->setSpeed(4.0);
    s->play(6);
    ASSERT_TRUE(s->playing());
    // The first Step is due at once: pacing is anchored at it.
    ASSERT_EQ(s->advance(0.0), std::optional<double>(0.0));
    double t_prev = s->lastStep()->timestamp;
    for (int i = 2; i <= 5; ++i) {
        const std::optional<double> wait = s->advance(0.0);
        ASSERT_TRUE(wait) << i;
        // At wall time 0 (the anchor), Step i is due (t_i - t_1) / 4 s from now.
        EXPECT_NEAR(*wait, (s->lastStep()->timestamp - s->record().online[0].t) / 4.0, 1e-9);
        EXPECT_GT(s->lastStep()->timestamp, t_prev);
        t_prev = s->lastStep()->timestamp;
    }
    EXPECT_FALSE(s->advance(0.0));  // the sixth Step: the target, so it pauses
    EXPECT_EQ(s->processed(), 6u);
    EXPECT_FALSE(s->playing());
    EXPECT_FALSE(s->advance(0.0));  // paused: nothing more is processed
    EXPECT_EQ(s->processed(), 6u);

    s->seek(9);  // forward: plays until there
    EXPECT_TRUE(s->playing());
    s->setSpeed(0.0);
    while (s->advance(1.0)) {
    }
    EXPECT_EQ(s->processed(), 9u);
}

TEST(Session, AStopEndsALogRunWithItsReason) {
    auto s = run::Session::openLog(kAces, config("basic", 2), registry());
    ASSERT_TRUE(s->step());
    EXPECT_EQ(s->stopReason(), "source ended");
    s->requestStop("interrupted");
    s->requestStop("later");  // the first reason is kept
    EXPECT_FALSE(s->step());
    EXPECT_TRUE(s->atEnd());
    EXPECT_EQ(s->stopReason(), "interrupted");
    EXPECT_EQ(s->checkpoints(), 0u);  // a batch run keeps none
    EXPECT_THROW(s->seek(0), RuntimeError);
}

TEST(Session, AComparisonSharesOneReadingAndRestartKeepsTheSteps) {
    auto left = run::Session::openLog(kAces, config(), registry(), seekable());
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(left->step());
    auto right = run::Session::overSteps(left->steps(), config("basic", 3), registry(), seekable());
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(right->step());
    EXPECT_EQ(left->steps()->cached(), 12u);  // read once for both
    EXPECT_EQ(right->record().online[11].t, left->record().online[11].t);
    EXPECT_EQ(right->config().filter, "basic");

    run::MapConfig other = config("gaussian-resampling", 4);
    other.source.max_usable_range = 3.0;  // ignored: the Steps were read with the first options
    right->restart(other);
    EXPECT_EQ(right->processed(), 0u);
    EXPECT_EQ(right->config().filter, "gaussian-resampling");
    EXPECT_EQ(right->config().source.max_usable_range, 0.0);
    ASSERT_TRUE(right->step());
    EXPECT_EQ(right->record().online[0].t, left->record().online[0].t);
    EXPECT_EQ(left->steps()->cached(), 12u);

    run::MapConfig bad = config();
    bad.params.push_back({"no_such_param", "1", "filter.params.no_such_param"});
    EXPECT_THROW(right->restart(bad), ConfigError);
    EXPECT_EQ(right->config().filter, "gaussian-resampling");  // unchanged
}

TEST(Session, FinishWritesTheFolderAndHandsTheEndToTheExtension) {
    test::TempDir out;
    auto ext = std::make_unique<RecordingExtension>();
    RecordingExtension* e = ext.get();
    run::Session s(std::make_unique<ListSource>(firstSteps(8)), "list.rawlog", config("basic", 2),
                   registry(), seekable(4), std::move(ext));
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(s.step());
    s.seek(2);  // replays are not new Steps for the extension
    while (s.processed() < 5) ASSERT_TRUE(s.step());
    EXPECT_EQ(e->seen, (std::vector<std::size_t>{1, 2, 3, 4, 5}));

    s.finish(out.path());  // stops the source, maps what it still gives, writes
    EXPECT_EQ(e->stops, 1);
    EXPECT_TRUE(e->ended);
    EXPECT_TRUE(e->report_existed);
    EXPECT_EQ(e->finished_with, 8u);
    EXPECT_EQ(s.stopReason(), "list done");
    for (const char* f : {"map.png", "map.pgm", "map.yaml", "trajectory.txt", "trajectory.tum",
                          "trajectory-online.txt", "odometry.txt", "report.json"})
        EXPECT_TRUE(std::filesystem::exists(out.file(f))) << f;
    EXPECT_FALSE(std::filesystem::exists(out.file("map.bt")));  // write_octomap off
    const std::string report = test::readFile(out.file("report.json"));
    EXPECT_NE(report.find("\"list.rawlog\""), std::string::npos);
    EXPECT_NE(report.find("\"basic\""), std::string::npos);
}

// finishAndRelease (rbpf map's end) drops the filter before writing: the files must be those
// finish() writes from the same run, every one, byte for byte.
TEST(Session, FinishAndReleaseWritesWhatFinishWrites) {
    std::vector<std::map<std::string, std::string>> outputs;
    for (const bool release : {false, true}) {
        test::TempDir out;
        auto s = run::Session::openLog(kAces, config("annealed-ga", 4), registry());
        for (int i = 0; i < 120; ++i) ASSERT_TRUE(s->step());
        release ? s->finishAndRelease(out.path()) : s->finish(out.path());
        EXPECT_EQ(s->processed(), 120u);
        std::map<std::string, std::string> files;
        for (const auto& f : std::filesystem::directory_iterator(out.path()))
            if (f.path().filename() != "report.json")  // holds times and memory figures
                files[f.path().filename().string()] = test::readFile(f.path());
        outputs.push_back(std::move(files));
    }
    ASSERT_GE(outputs[0].size(), 5u);
    for (const auto& [name, bytes] : outputs[0]) {
        ASSERT_EQ(outputs[1].count(name), 1u) << name;
        EXPECT_TRUE(outputs[1].at(name) == bytes) << name << " differs";
    }
    EXPECT_EQ(outputs[0].size(), outputs[1].size());
}

TEST(Session, FinishWithoutAStepNamesTheInput) {
    test::TempDir out;
    run::Session s(std::make_unique<ListSource>(std::deque<io::Step>{}), "empty.rawlog",
                   config("basic", 2), registry(), {});
    try {
        s.finish(out.path());
        FAIL() << "finish() wrote a run of no Step";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "empty.rawlog: no laser scans to map");
    }
}

TEST(Session, ALogReadAheadIsSummarisedFromTheSameReading) {
    run::SessionOptions o = seekable();
    o.read_ahead = true;
    auto s = run::Session::openLog(kAces, config("basic", 2), registry(), o);
    ASSERT_TRUE(s->summary());
    const io::LogSummary expected = io::summarizeLog(kAces);
    EXPECT_EQ(s->summary()->scans, expected.scans);
    EXPECT_EQ(s->summary()->beams, expected.beams);
    EXPECT_EQ(s->summary()->invalid_beams, expected.invalid_beams);
    EXPECT_EQ(s->summary()->odometry_records, expected.odometry_records);
    EXPECT_EQ(s->summary()->format, expected.format);
    EXPECT_EQ(io::formatText(*s->summary()), io::formatText(expected));
    EXPECT_EQ(s->steps()->cached(), expected.scans);
    EXPECT_GT(expected.scans, 400u);
}

TEST(Session, BadConfigurationsAreRefusedByName) {
    EXPECT_THROW(run::Session::openLog(kAces, config("no-such-filter"), registry()), ConfigError);
    EXPECT_THROW(run::Session::openLog("/nonexistent/log.clf", config(), registry()), IoError);
    run::SessionOptions ahead;
    ahead.read_ahead = true;  // needs checkpoints
    EXPECT_THROW(run::Session::openLog(kAces, config(), registry(), ahead), ConfigError);
}

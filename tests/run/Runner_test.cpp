// The Runner on a real log: one record entry per processed Step, the last Step kept, and
// rewindRecord() (used when a Session restores a checkpoint) keeping exactly the first entries.
#include <rbpf/io/Source.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/Runner.h>
#include "Datasets.h"

#include <gtest/gtest.h>

using namespace rbpf;

TEST(Runner, RecordsEveryStepAndRewindsTheRecord) {
    const auto registry = plugin::FilterRegistry::discover();
    filter::EngineConfig config;
    config.particles = 4;
    run::Runner runner(io::openSource(rbpf::test::radish("aces.clf.gz")),
                       registry.create("basic", config));
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(runner.step());
    const run::RunRecord before = runner.record();
    ASSERT_EQ(before.steps.size(), 6u);
    ASSERT_EQ(before.online.size(), 6u);
    ASSERT_EQ(before.odometry.size(), 6u);
    EXPECT_LT(before.online[0].t, before.online[5].t);
    ASSERT_TRUE(runner.lastStep());
    EXPECT_EQ(runner.lastStep()->timestamp, before.online[5].t);

    auto third = std::make_shared<const io::Step>();
    runner.rewindRecord(3, third);
    EXPECT_EQ(runner.lastStep(), third);
    const run::RunRecord& after = runner.record();
    ASSERT_EQ(after.steps.size(), 3u);
    ASSERT_EQ(after.online.size(), 3u);
    ASSERT_EQ(after.odometry.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(after.online[i].t, before.online[i].t);
        EXPECT_EQ(after.odometry[i].pose.x, before.odometry[i].pose.x);
    }
    runner.rewindRecord(10, third);  // past the end: nothing changes
    EXPECT_EQ(runner.record().steps.size(), 3u);
    ASSERT_TRUE(runner.step());  // and the run goes on from the source's next Step
    EXPECT_EQ(runner.record().steps.size(), 4u);
    EXPECT_EQ(runner.record().online.back().t, runner.record().odometry.back().t);
    EXPECT_EQ(runner.lastStep()->timestamp, runner.record().online.back().t);
}

// Real-time pacing of logs whose clocks behave and of logs whose clocks step back or jump.
#include <rbpf/run/PlaybackClock.h>

#include <gtest/gtest.h>

using rbpf::run::PlaybackClock;

namespace {

TEST(PlaybackClock, StepsAreDueAtTheLogsPaceOverTheSpeed) {
    PlaybackClock c;
    c.start(100.0, 5.0, 2.0);
    EXPECT_DOUBLE_EQ(c.wait(100.0, 5.0), 0.0);
    EXPECT_NEAR(c.wait(101.0, 5.1), 0.4, 1e-9) << "1 s of log at x2 is due 0.5 s after start";
    EXPECT_DOUBLE_EQ(c.wait(102.0, 7.0), 0.0) << "late: due at once";
}

TEST(PlaybackClock, AClockSteppingBackRestartsPacingThere) {
    // intel: 940.654 then 940.540, then the log goes on from there.
    PlaybackClock c;
    c.start(938.0, 0.0, 1.0);
    EXPECT_NEAR(c.wait(940.654, 0.0), 2.654, 1e-9);
    EXPECT_DOUBLE_EQ(c.wait(940.540, 2.654), 0.0);
    EXPECT_NEAR(c.wait(941.540, 2.654), 1.0, 1e-9) << "paced from the step back";
}

TEST(PlaybackClock, AClockJumpingAheadRestartsPacingThere) {
    // infinite-corridor: -0.446, -0.913, then 4294970000 for the rest of the log.
    PlaybackClock c;
    c.start(-0.446, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(c.wait(-0.913, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(c.wait(4294970000.0, 0.5), 0.0) << "a jump is not a pause";
    EXPECT_NEAR(c.wait(4294970000.5, 0.5), 0.5, 1e-6) << "paced from the jump";
    EXPECT_DOUBLE_EQ(c.wait(4294970000.5, 1.2), 0.0);
}

TEST(PlaybackClock, ALongWaitIsCappedAndPacingGoesOnFromThatStep) {
    // x0.1: a 5 s pause in the log would be 50 s of wall time.
    PlaybackClock c;
    c.start(0.0, 0.0, 0.1);
    EXPECT_DOUBLE_EQ(c.wait(5.0, 0.0), PlaybackClock::kMaxWaitS);
    EXPECT_NEAR(c.wait(5.1, PlaybackClock::kMaxWaitS), 1.0, 1e-9)
        << "0.1 s of log at x0.1 after the capped pause";
}

}  // namespace

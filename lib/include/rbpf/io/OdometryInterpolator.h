#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/InputGuard.h>
#include <rbpf/io/Step.h>

#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

namespace rbpf::io {

/// Pairs scans with odometry interpolated to each scan's time (linear in x,y, shortest arc in
/// theta). Scans before the first odometry get the first record, scans after the last get the
/// last. Feed records and scans in file order; Steps come out in scan order with consecutive
/// indices. A scan waits until odometry at or after its time arrives, finish() is called, or
/// more than `max_pending` scans wait (then it takes the last record; has_odometry=false if none).
/// Made with an InputGuard, it checks every record and scan first (`line`: where it was read).
class OdometryInterpolator {
   public:
    explicit OdometryInterpolator(std::size_t max_pending = 5000) : max_pending_(max_pending) {}
    explicit OdometryInterpolator(InputGuard guard, std::size_t max_pending = 5000)
        : guard_(std::move(guard)), max_pending_(max_pending) {}

    /// An odometry record. One older than the newest starts a new time line: the scans still
    /// waiting take their odometry from the old one first.
    void addOdometry(const TimedPose& record, std::size_t line = 0);
    /// A step whose timestamp and scan are set; its odometry is filled on release, unless it
    /// came with its own (has_odometry set), which it keeps.
    void addScan(Step step, std::size_t line = 0);
    /// End of input: every waiting scan becomes ready.
    void finish() { finished_ = true; }

    bool hasReady() const;
    /// The next ready Step, or nullopt.
    std::optional<Step> pop();
    /// The next Step, calling `read` (false at the end of the input) for records until one is
    /// ready; nullopt once the input ended and every Step was returned. A source's next().
    template <class Read>
    std::optional<Step> next(const Read& read) {
        while (!hasReady()) {
            if (!read()) {
                finish();
                break;
            }
        }
        return pop();
    }

    std::size_t odometryCount() const { return odometry_count_; }

   private:
    Pose2 poseAt(double t) const;
    std::optional<InputGuard> guard_;
    std::deque<TimedPose> odometry_;
    std::deque<Step> pending_;
    std::size_t max_pending_;
    std::size_t next_index_ = 0;
    std::size_t odometry_count_ = 0;
    bool finished_ = false;
};

}  // namespace rbpf::io

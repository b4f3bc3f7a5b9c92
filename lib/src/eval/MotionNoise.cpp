#include <rbpf/eval/MotionNoise.h>
#include <rbpf/eval/TimeIndex.h>
#include <rbpf/filter/UpdateTrigger.h>

#include <cmath>
#include <limits>

namespace rbpf::eval {

MotionNoiseFit fitMotionNoise(const std::vector<TimedPose>& odometry,
                              const std::vector<TimedPose>& reference,
                              const filter::MotionParams& motion, double linear_update,
                              double angular_update, double tolerance) {
    MotionNoiseFit fit;
    const ReferencePairing pairing(reference, tolerance);
    const std::vector<Match> matches = pairing.match(odometry);
    fit.unmatched = odometry.size() - matches.size();
    const filter::MotionModel model(motion);
    double sx = 0.0, sy = 0.0, st = 0.0;
    std::size_t from = 0;  // the match of the last update
    filter::UpdateTrigger trigger(linear_update, angular_update);
    for (std::size_t k = 1; k < matches.size(); ++k) {
        trigger.add(
            odometry[matches[k].estimate].pose.ominus(odometry[matches[k - 1].estimate].pose));
        if (!trigger.due()) continue;
        const Pose2 u =
            odometry[matches[k].estimate].pose.ominus(odometry[matches[from].estimate].pose);
        const Pose2 d =
            reference[matches[k].reference].pose.ominus(reference[matches[from].reference].pose);
        const filter::MotionModel::Sigmas s = model.sigmas(u);
        const double ex = (d.x - u.x) / s.x, ey = (d.y - u.y) / s.y;
        const double et = wrapAngle(d.theta - u.theta) / s.theta;
        sx += ex * ex;
        sy += ey * ey;
        st += et * et;
        ++fit.increments;
        from = k;
        trigger.reset();
    }
    if (fit.increments == 0) {
        fit.x = fit.y = fit.theta = fit.all = std::numeric_limits<double>::quiet_NaN();
        return fit;
    }
    const double n = static_cast<double>(fit.increments);
    fit.x = std::sqrt(sx / n);
    fit.y = std::sqrt(sy / n);
    fit.theta = std::sqrt(st / n);
    fit.all = std::sqrt((sx + sy + st) / (3.0 * n));
    return fit;
}

}  // namespace rbpf::eval

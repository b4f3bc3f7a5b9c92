#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Random.h>

namespace rbpf::filter {

/// GMapping-style odometry noise (ALGORITHM.md E1); standard deviations grow linearly with the
/// motion. sigma0 / sigma0_theta are floors so the density is proper for tiny motions.
struct MotionParams {
    double srr = 0.1;             ///< m of x/y noise per m of translation
    double srt = 0.2;             ///< rad of heading noise per m of translation
    double str = 0.1;             ///< m of x/y noise per rad of rotation
    double stt = 0.2;             ///< rad of heading noise per rad of rotation
    double sigma0 = 0.01;         ///< m
    double sigma0_theta = 0.005;  ///< rad
};

/// E1: sampler and normalised log-density of x_t given x_{t-1} and odometry increment u
/// (u = o_t (-) o_{t-1}, robot frame). Both use the same (floored) sigmas, so samples follow
/// the density exactly. Stateless and thread-safe.
class MotionModel {
   public:
    MotionModel() = default;
    explicit MotionModel(const MotionParams& p) : p_(p) {}

    struct Sigmas {
        double x, y, theta;
    };
    Sigmas sigmas(const Pose2& u) const;
    /// x_{t-1} (+) (u + eps), eps ~ N(0, diag(sigmas^2)).
    Pose2 sample(const Pose2& prev, const Pose2& u, Random& rng) const;
    /// log p(x | prev, u), normalised over (x, y, theta) in world coordinates.
    double logDensity(const Pose2& x, const Pose2& prev, const Pose2& u) const {
        return density(prev, u)(x);
    }

    /// log p(x | prev, u) as a function of x, for many x at one prev and u (a proposal's
    /// lattice and draws): the sigmas, the normaliser and prev's cosine and sine are found
    /// once. Its values are logDensity's.
    class Density {
       public:
        double operator()(const Pose2& x) const;

       private:
        friend class MotionModel;
        Pose2 prev_, u_;
        Sigmas s_{};
        double cos_ = 1.0, sin_ = 0.0, log_norm_ = 0.0;
    };
    Density density(const Pose2& prev, const Pose2& u) const;
    const MotionParams& params() const { return p_; }

   private:
    MotionParams p_;
};

}  // namespace rbpf::filter

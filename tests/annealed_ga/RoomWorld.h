#pragma once

// A hand-built world for the annealed-ga tests: a 4 m x 3 m rectangular room with a 0.5 m box,
// its occupancy grid and exact scans of it, plus a StepContext wired to them.

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/MotionModel.h>
#include <rbpf/filter/Particle.h>
#include <rbpf/filter/Proposal.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rbpf::annealed_ga::test {

struct Segment {
    double x0, y0, x1, y1;
};

inline const std::vector<Segment>& roomSegments() {
    static const std::vector<Segment> s = {
        {0, 0, 4, 0},         {4, 0, 4, 3},         {4, 3, 0, 3},         {0, 3, 0, 0},  // walls
        {2.5, 1.0, 3.0, 1.0}, {3.0, 1.0, 3.0, 1.5}, {3.0, 1.5, 2.5, 1.5}, {2.5, 1.5, 2.5, 1.0}};
    return s;
}

/// The same room with a second box where the first one lands under a half turn about the room's
/// centre (2, 1.5): pose (x, y, theta) and (4 - x, 3 - y, theta + pi) see the same scan.
inline const std::vector<Segment>& symmetricRoomSegments() {
    static const std::vector<Segment> s = [] {
        std::vector<Segment> v = roomSegments();
        for (std::size_t i = 4; i < 8; ++i) {
            const Segment& b = v[i];
            v.push_back({4.0 - b.x0, 3.0 - b.y0, 4.0 - b.x1, 3.0 - b.y1});
        }
        return v;
    }();
    return s;
}

/// The room drawn into a grid: every cell a segment passes through is occupied.
inline map::TiledGrid roomGrid(double res = 0.05,
                               const std::vector<Segment>& segments = roomSegments()) {
    map::TiledGrid g(res);
    for (const Segment& s : segments) {
        const double len = std::hypot(s.x1 - s.x0, s.y1 - s.y0);
        const int steps = static_cast<int>(len / (res * 0.25)) + 1;
        for (int k = 0; k <= steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            g.addLogOdds(g.cellX(s.x0 + t * (s.x1 - s.x0)), g.cellY(s.y0 + t * (s.y1 - s.y0)), 2.0,
                         3.5);
        }
    }
    return g;
}

/// Range of the ray from (px, py) in direction a to the nearest segment; inf if none.
inline double castRay(double px, double py, double a,
                      const std::vector<Segment>& segments = roomSegments()) {
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments) {
        const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
        const double den = dx * ey - dy * ex;
        if (std::fabs(den) < 1e-12) continue;
        const double t = ((s.x0 - px) * ey - (s.y0 - py) * ex) / den;
        const double u = ((s.x0 - px) * dy - (s.y0 - py) * dx) / den;
        if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
}

/// Endpoints (robot frame) of a 180-beam, 180-degree scan taken at `pose`, every `every`-th beam.
inline filter::ScanPoints roomScan(const Pose2& pose, int every = 3,
                                   const std::vector<Segment>& segments = roomSegments()) {
    filter::ScanPoints pts;
    for (int k = 0; k < 180; k += every) {
        const double a = -M_PI / 2 + (k + 0.5) * M_PI / 180.0;
        const double r = castRay(pose.x, pose.y, pose.theta + a, segments);
        if (!std::isfinite(r)) continue;
        pts.x.push_back(r * std::cos(a));
        pts.y.push_back(r * std::sin(a));
    }
    return pts;
}

/// Models and a context for one update with odometry increment `u`.
struct RoomContext {
    filter::MotionModel motion;
    filter::LikelihoodField field;
    filter::ScanPoints points;
    filter::StepContext ctx;

    RoomContext(const Pose2& true_pose, const Pose2& u, const filter::LikelihoodParams& lp = {},
                const filter::MotionParams& mp = {},
                const std::vector<Segment>& segments = roomSegments())
        : motion(mp), field(lp, 0.05), points(roomScan(true_pose, 3, segments)) {
        ctx.k = 1;
        ctx.u = u;
        ctx.points = &points;
        ctx.motion = &motion;
        ctx.observation = &field;
        ctx.seed = 7;
    }
    RoomContext(const RoomContext&) = delete;
    RoomContext& operator=(const RoomContext&) = delete;
};

/// A particle on the room map whose previous pose is `prev`, ready for propose().
inline filter::Particle roomParticle(const Pose2& prev, const map::TiledGrid& grid) {
    filter::Particle p(0.05);
    p.map = grid;
    p.pose = p.prev_pose = prev;
    return p;
}

}  // namespace rbpf::annealed_ga::test

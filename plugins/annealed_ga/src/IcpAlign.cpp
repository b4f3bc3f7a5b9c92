#include "IcpAlign.h"

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

#include <cmath>
#include <vector>

using rbpf::Pose2;

extern "C" __attribute__((visibility("default"))) bool rbpf_annealed_ga_icp_align(
    const rbpf::map::TiledGrid& grid, const rbpf::filter::ScanPoints& points, const Pose2& start,
    Pose2& pose, int& iterations) {
    // The map's occupied cells near where the scan points fall from `start`: a box of ICP's
    // correspondence distance plus 0.25 m around each, each cell taken once.
    mrpt::slam::CICP icp;
    const double margin = icp.options.thresholdDist + 0.25;
    const double c = std::cos(start.theta), sn = std::sin(start.theta);
    std::vector<int> px(points.size()), py(points.size());
    const int box = static_cast<int>(std::ceil(margin / grid.resolution()));
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    for (std::size_t k = 0; k < points.size(); ++k) {
        px[k] = grid.cellX(start.x + c * points.x[k] - sn * points.y[k]);
        py[k] = grid.cellY(start.y + sn * points.x[k] + c * points.y[k]);
        if (k == 0 || px[k] - box < x0) x0 = px[k] - box;
        if (k == 0 || px[k] + box > x1) x1 = px[k] + box;
        if (k == 0 || py[k] - box < y0) y0 = py[k] - box;
        if (k == 0 || py[k] + box > y1) y1 = py[k] + box;
    }
    const int w = x1 - x0 + 1;
    std::vector<char> seen(static_cast<std::size_t>(w) * static_cast<std::size_t>(y1 - y0 + 1), 0);
    mrpt::maps::CSimplePointsMap reference, scan;
    const double res = grid.resolution();
    for (std::size_t k = 0; k < points.size(); ++k)
        for (int cy = py[k] - box; cy <= py[k] + box; ++cy)
            for (int cx = px[k] - box; cx <= px[k] + box; ++cx) {
                char& s = seen[static_cast<std::size_t>((cy - y0) * w + (cx - x0))];
                if (s) continue;
                s = 1;
                if (grid.occupied(cx, cy))
                    reference.insertPoint(static_cast<float>((cx + 0.5) * res),
                                          static_cast<float>((cy + 0.5) * res));
            }
    if (reference.size() < 3) return false;
    for (std::size_t k = 0; k < points.size(); ++k)
        scan.insertPoint(static_cast<float>(points.x[k]), static_cast<float>(points.y[k]));
    mrpt::slam::CICP::TReturnInfo info;
    const auto pdf =
        icp.Align(&reference, &scan, mrpt::poses::CPose2D(start.x, start.y, start.theta), info);
    mrpt::poses::CPose2D m;
    pdf->getMean(m);
    pose = {m.x(), m.y(), rbpf::wrapAngle(m.phi())};
    iterations = static_cast<int>(info.nIterations);
    return true;
}

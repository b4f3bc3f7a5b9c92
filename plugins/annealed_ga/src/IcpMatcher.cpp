#include "IcpAlign.h"

#include <rbpf/annealed_ga/IcpMatcher.h>
#include <rbpf/core/SiblingLibrary.h>
#include <rbpf/filter/Weights.h>

namespace rbpf::annealed_ga {

namespace {

// Loaded on the first ICP match, once per process.
IcpAlignFn icpAlign() {
    static const IcpAlignFn fn = [] {
        return reinterpret_cast<IcpAlignFn>(
            siblingLibrarySymbol(RBPF_ICP_LIBRARY, kIcpAlignSymbol, "matcher=icp (MRPT's ICP)"));
    }();
    return fn;
}

}  // namespace

void IcpMatcher::load() { icpAlign(); }

MatchResult IcpMatcher::match(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                              const filter::ScanPoints& points, const Pose2& start) const {
    MatchResult r;
    r.pose = start;
    if (points.size() == 0) return r;
    if (!icpAlign()(grid, points, start, r.pose, r.evaluations)) return r;
    r.log_l = field.logLikelihood(grid, points, r.pose);
    r.quality = ScanMatcher::quality(field, grid, points, r.pose);
    return r;
}

}  // namespace rbpf::annealed_ga

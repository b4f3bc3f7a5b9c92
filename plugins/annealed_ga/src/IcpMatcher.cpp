#include "IcpAlign.h"

#include <rbpf/annealed_ga/IcpMatcher.h>
#include <rbpf/core/Errors.h>

#include <dlfcn.h>

#include <string>

namespace rbpf::annealed_ga {

namespace {

// Loaded on the first ICP match, once per process; found through the loading object's run path
// (the plugin's and the test programs' lead to the project's libraries).
IcpAlignFn icpAlign() {
    static const IcpAlignFn fn = [] {
        void* lib = dlopen(RBPF_ICP_LIBRARY, RTLD_NOW | RTLD_LOCAL);
        if (!lib)
            throw RuntimeError(std::string("matcher=icp: cannot load ") + RBPF_ICP_LIBRARY +
                               ", which holds MRPT's ICP: " + dlerror());
        void* sym = dlsym(lib, kIcpAlignSymbol);
        if (!sym)
            throw RuntimeError(std::string("matcher=icp: ") + RBPF_ICP_LIBRARY + " has no " +
                               kIcpAlignSymbol);
        return reinterpret_cast<IcpAlignFn>(sym);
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

#include "IcpAlign.h"

#include <rbpf/annealed_ga/IcpMatcher.h>
#include <rbpf/core/Errors.h>
#include <rbpf/filter/Weights.h>

#include <dlfcn.h>

#include <string>

namespace rbpf::annealed_ga {

namespace {

// The ICP library is built and installed beside rbpf-core: its path is rbpf-core's folder and
// its file name. (Not found by name through the caller's run path: a sanitizer's dlopen
// interceptor is the caller then.)
std::string icpLibraryPath() {
    Dl_info core{};
    if (dladdr(reinterpret_cast<void*>(&filter::normaliseLogWeights), &core) && core.dli_fname) {
        const std::string path = core.dli_fname;
        const std::size_t slash = path.rfind('/');
        if (slash != std::string::npos) return path.substr(0, slash + 1) + RBPF_ICP_LIBRARY;
    }
    return RBPF_ICP_LIBRARY;
}

// Loaded on the first ICP match, once per process.
IcpAlignFn icpAlign() {
    static const IcpAlignFn fn = [] {
        const std::string path = icpLibraryPath();
        void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!lib)
            throw RuntimeError("matcher=icp: cannot load " + path +
                               ", which holds MRPT's ICP: " + dlerror());
        void* sym = dlsym(lib, kIcpAlignSymbol);
        if (!sym) throw RuntimeError("matcher=icp: " + path + " has no " + kIcpAlignSymbol);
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

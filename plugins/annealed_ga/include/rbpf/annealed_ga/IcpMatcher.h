#pragma once

#include <rbpf/annealed_ga/ScanMatcher.h>

namespace rbpf::annealed_ga {

/// The other E5 matcher the issue names: MRPT's ICP (mrpt::slam::CICP, icpClassic) of the scan
/// points against the particle's grid: the occupied cell centres near where the points fall
/// from `start` (within ICP's correspondence distance plus 0.25 m) as a point map. The result is
/// scored like ScanMatcher's (log_l and quality at the ICP pose), so q_min and the alpha schedule
/// read it the same way. MRPT's part is a library loaded on first use (src/IcpAlign.h).
/// Stateless, thread-safe.
class IcpMatcher {
   public:
    /// Loads the ICP library now (once per process); RuntimeError naming it when it cannot be.
    static void load();

    MatchResult match(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                      const filter::ScanPoints& points, const Pose2& start) const;
};

}  // namespace rbpf::annealed_ga

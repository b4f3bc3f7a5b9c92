#pragma once

#include <rbpf/core/Params.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/MotionModel.h>
#include <rbpf/map/TiledGrid.h>

#include <vector>

namespace rbpf::filter {

/// The options every RbpfEngine-based filter shares (defaults: ALGORITHM.md section 12).
struct RbpfParams {
    double resolution = 0.05;  ///< m per cell
    MotionParams motion;
    LikelihoodParams likelihood;
    map::OccupancyUpdate occupancy;
    double beta = 0.5;  ///< resample when N_eff < beta N (E16)
    /// Adaptive tempering of each update's weight increments: the largest exponent in (0, 1]
    /// that keeps their conditional ESS at or above this fraction of N (0: off). ALGORITHM.md.
    double temper_cess = 0.0;
    double linear_update = 1.0;      ///< m of odometry travel that triggers an update
    double angular_update = 0.5;     ///< rad of odometry rotation that triggers an update
    double max_usable_range = 30.0;  ///< m; longer beams carry free space only (<= 0: sensor max)
    int threads = 0;                 ///< threads for per-particle work; 0: one per core
    double max_map_extent = 2000.0;  ///< m; a map wider or taller than this stops the run
};

/// ParamSpecs of RbpfParams, for plugins to extend with their own.
std::vector<ParamSpec> rbpfCommonParams();

/// RbpfParams from a ParamSet declared with (at least) rbpfCommonParams(). Throws ConfigError
/// naming the parameter when a value is inconsistent (e.g. z_hit + z_random == 0).
RbpfParams fromParamSet(const ParamSet& params);

}  // namespace rbpf::filter

#pragma once

// The `gaussian-resampling` filter: RbpfEngine with the motion-model proposal and the
// GaussianResampler (ALGORITHM.md E31-E32, the paper's "literature [11]").

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>

#include <memory>
#include <vector>

namespace rbpf::gaussian_resampling {

/// rbpfCommonParams() plus `bandwidth_scale` (multiplies h of E32, default 1) and
/// `disperse` ("all": every copy moves, as in the regularized PF; "duplicates": the first copy
/// of each parent keeps its pose).
std::vector<ParamSpec> gaussianResamplingParams();

/// A new engine; `config.params` declared with gaussianResamplingParams() (an empty ParamSet
/// means all defaults). Throws ConfigError naming the parameter when a value is inconsistent.
std::unique_ptr<filter::Engine> makeGaussianResamplingEngine(const filter::EngineConfig& config);

}  // namespace rbpf::gaussian_resampling

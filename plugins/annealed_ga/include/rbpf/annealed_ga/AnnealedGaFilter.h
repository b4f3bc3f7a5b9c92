#pragma once

#include <rbpf/annealed_ga/AnnealedGaParams.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/filter/RbpfEngine.h>

#include <memory>
#include <vector>

namespace rbpf::annealed_ga {

/// The plugin's filter: RbpfEngine with AnnealedProposal and GaResampler.
/// `config.params` declared with annealedGaParamSpecs() (an empty ParamSet means all defaults).
/// Throws ConfigError naming the parameter when values are inconsistent.
std::unique_ptr<filter::RbpfEngine> makeAnnealedGaEngine(const filter::EngineConfig& config);

/// The same from already-parsed parameters (for tests and benchmarks).
std::unique_ptr<filter::RbpfEngine> makeAnnealedGaEngine(const AnnealedGaParams& params,
                                                         std::size_t particles, std::uint64_t seed);

}  // namespace rbpf::annealed_ga

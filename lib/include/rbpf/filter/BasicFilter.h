#pragma once

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>

#include <vector>

namespace rbpf::filter {

/// The built-in "basic" filter: RbpfEngine with the motion-model proposal and systematic
/// resampling on N_eff < beta N (the paper's basic RBPF).

/// Its parameters: rbpfCommonParams() (basic adds none of its own).
std::vector<rbpf::ParamSpec> basicFilterParams();

/// Creates it; `config.params` declared with basicFilterParams() (an empty ParamSet means all
/// defaults). Throws ConfigError
/// naming the parameter when a value is inconsistent.
rbpf::filter::EnginePtr makeBasicEngine(const rbpf::filter::EngineConfig& config);

}  // namespace rbpf::filter

#pragma once

// The filters compiled into rbpf_core, registered by FilterRegistry::discover before plugins.

#include <rbpf/plugin/FilterRegistry.h>

namespace rbpf::plugin {

void addBuiltInFilters(FilterRegistry& registry);

}  // namespace rbpf::plugin

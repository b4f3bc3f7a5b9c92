#include "BuiltInFilters.h"

#include <rbpf/filter/BasicFilter.h>

namespace rbpf::plugin {

void addBuiltInFilters(FilterRegistry& registry) {
    FilterInfo basic;
    basic.name = "basic";
    basic.description =
        "Basic RBPF: motion-model proposal, systematic resampling when N_eff < beta N";
    basic.origin = "built-in";
    basic.params = filter::basicFilterParams();
    registry.add(std::move(basic), &filter::makeBasicEngine);
}

}  // namespace rbpf::plugin

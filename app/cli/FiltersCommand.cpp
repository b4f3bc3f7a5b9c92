#include "Commands.h"

#include <rbpf/core/Errors.h>

namespace rbpf::cli {

int runFilters(const std::vector<std::string>&) {
    throw RuntimeError("'rbpf filters' is being written");
}

}  // namespace rbpf::cli

#include "Commands.h"

#include <rbpf/core/Errors.h>

namespace rbpf::cli {

int runMap(const std::vector<std::string>&) {
    throw RuntimeError("'rbpf map' is being written");
}

}  // namespace rbpf::cli

#include "Commands.h"

#include <rbpf/core/Errors.h>

namespace rbpf::cli {

int runInfo(const std::vector<std::string>&) {
    throw RuntimeError("'rbpf info' is being written");
}

}  // namespace rbpf::cli

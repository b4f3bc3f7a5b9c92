#include "Commands.h"

#include <rbpf/core/Errors.h>

namespace rbpf::cli {

int runConvert(const std::vector<std::string>&) {
    throw RuntimeError("'rbpf convert' is being written");
}

}  // namespace rbpf::cli

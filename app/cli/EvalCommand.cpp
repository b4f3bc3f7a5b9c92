#include "Commands.h"

#include <rbpf/core/Errors.h>

namespace rbpf::cli {

int runEval(const std::vector<std::string>&) {
    throw RuntimeError("'rbpf eval' is being written");
}

}  // namespace rbpf::cli

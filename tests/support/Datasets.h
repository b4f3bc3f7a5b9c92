#pragma once

// Where the tests find the real logs: RBPF_DATASETS_DIR, ../shared/datasets beside the clone or,
// in a clone alone, the project's datasets/ (intel, aces and freiburg-101 only).

#include "LargeLogs.h"

#include <string>

namespace rbpf::test {

inline std::string datasets() { return RBPF_DATASETS_DIR; }
/// A radish log or its ground truth: radish("aces.clf.gz"), radish("intel.ref.txt").
inline std::string radish(const std::string& name) { return datasets() + "/radish/" + name; }

}  // namespace rbpf::test

#pragma once

// Where the tests find the real logs: ../shared/datasets beside the clone (RBPF_DATASETS_DIR).

#include <string>

namespace rbpf::test {

inline std::string datasets() { return RBPF_DATASETS_DIR; }
/// A radish log or its ground truth: radish("aces.clf.gz"), radish("intel.ref.txt").
inline std::string radish(const std::string& name) { return datasets() + "/radish/" + name; }

}  // namespace rbpf::test

#pragma once

// A whole file as bytes, for tests that compare or search what a command wrote. A missing or
// unreadable file reads as "" (the test's own assertions then say what was expected).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rbpf::test {

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace rbpf::test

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

/// The lines of `path` that are neither empty nor comments (#): rows of a trajectory file.
inline std::size_t countDataLines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') ++n;
    return n;
}

}  // namespace rbpf::test

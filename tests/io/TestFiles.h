#pragma once

// Helpers for io tests: a private temporary folder, text and gzip files written on the fly.

#include "Datasets.h"

#include "ReadFile.h"  // tests/support
#include "TempDir.h"

#include <rbpf/io/Source.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rbpf::io::test {

using rbpf::test::readFile;
using rbpf::test::TempDir;

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

inline void writeGzip(const std::string& path, const std::string& data) {
    gzFile f = gzopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(gzwrite(f, data.data(), static_cast<unsigned>(data.size())),
              static_cast<int>(data.size()));
    gzclose(f);
}

using rbpf::test::datasets;

/// Every Step of the log at `path`, read through openSource(path, options).
inline std::vector<Step> readSteps(const std::string& path, const SourceOptions& options = {}) {
    auto source = openSource(path, options);
    std::vector<Step> steps;
    while (auto s = source->next()) steps.push_back(std::move(*s));
    return steps;
}

}  // namespace rbpf::io::test

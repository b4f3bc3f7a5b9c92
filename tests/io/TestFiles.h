#pragma once

// Helpers for io tests: a private temporary folder, text and gzip files written on the fly.

#include "ReadFile.h"  // tests/support
#include "TempDir.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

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

inline std::string datasets() { return RBPF_DATASETS_DIR; }

}  // namespace rbpf::io::test

// Replays the kept fuzz corpora (tests/fuzz/corpus/<target>/, minimised by each campaign) and
// the inputs of the defects campaigns found (tests/fuzz/regressions/<target>/) through their
// targets in the ordinary build, so every one stays a regression test. A defect aborts the test
// binary (the targets' require) or fails it through an unexpected exception.
#include "targets/Targets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Corpus {
    const char* name;  ///< the folder under tests/fuzz/corpus and the fuzz-<name> executable
    rbpf::fuzz::Target target;
};

const Corpus kCorpora[] = {
    {"carmen-reader", rbpf::fuzz::carmenReader},   {"rawlog-reader", rbpf::fuzz::rawlogReader},
    {"kobuki-packets", rbpf::fuzz::kobukiPackets}, {"scip-commands", rbpf::fuzz::scipCommands},
    {"sick-cola", rbpf::fuzz::sickCola},           {"sick-lms2xx", rbpf::fuzz::sickLms2xx},
    {"yaml-config", rbpf::fuzz::yamlConfig},       {"set-assignments", rbpf::fuzz::setAssignments},
    {"session-file", rbpf::fuzz::sessionFile},
};

void PrintTo(const Corpus& corpus, std::ostream* os) { *os << corpus.name; }

class FuzzCorpus : public testing::TestWithParam<Corpus> {};

std::vector<fs::path> filesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

void runAll(const std::vector<fs::path>& files, rbpf::fuzz::Target target) {
    for (const auto& file : files) {
        std::ifstream in(file, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        SCOPED_TRACE(file.string());
        EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    }
}

TEST_P(FuzzCorpus, EveryKeptInputRunsClean) {
    const auto files = filesIn(fs::path(RBPF_FUZZ_CORPUS_DIR) / "corpus" / GetParam().name);
    // A campaign keeps its seeds and what it found; a near-empty folder means it was lost.
    ASSERT_GE(files.size(), 5u) << GetParam().name;
    runAll(files, GetParam().target);
}

// The inputs that once crashed, leaked or hung, under names that say what they did.
TEST_P(FuzzCorpus, EveryPastDefectStaysFixed) {
    runAll(filesIn(fs::path(RBPF_FUZZ_CORPUS_DIR) / "regressions" / GetParam().name),
           GetParam().target);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, testing::ValuesIn(kCorpora),
                         [](const testing::TestParamInfo<Corpus>& param_info) {
                             std::string name = param_info.param.name;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

}  // namespace

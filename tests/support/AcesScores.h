#pragma once

// A trajectory of aces scored as `rbpf eval --json` scores it: ATE RMSE against aces.ref.txt and
// the mean translation errors of aces.relations (local) and aces.loops (loops); NaN for a
// figure the command did not give (the test's own assertion then fails).

#include "Datasets.h"
#include "RunCommand.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace rbpf::test {

struct AcesScores {
    double ate = NAN, local = NAN, loops = NAN;
};

inline AcesScores scoreOnAces(const std::filesystem::path& estimate) {
    const CliRun r = runRbpf("eval --json --estimate " + shellQuote(estimate.string()) +
                             " --reference " + shellQuote(radish("aces.ref.txt")) +
                             " --relations " + shellQuote(radish("aces.relations")) +
                             " --relations " + shellQuote(radish("aces.loops")));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    AcesScores s;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    if (j.is_discarded()) {
        ADD_FAILURE() << "rbpf eval --json printed no JSON: " << r.out;
        return s;
    }
    const auto number = [](const nlohmann::json& v) {
        return v.is_number() ? v.get<double>() : NAN;
    };
    if (j.contains("ate")) s.ate = number(j["ate"].value("rmse", nlohmann::json()));
    if (j.contains("relations") && j["relations"].size() == 2) {
        s.local = number(j["relations"][0]["translation"].value("mean", nlohmann::json()));
        s.loops = number(j["relations"][1]["translation"].value("mean", nlohmann::json()));
    }
    return s;
}

}  // namespace rbpf::test

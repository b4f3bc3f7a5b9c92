#pragma once

#include <string>
#include <vector>

namespace rbpf::cli {

// Each subcommand: its arguments after the subcommand name; returns the exit code.
// Errors are thrown (ConfigError -> 1, IoError -> 2, RuntimeError -> 3) and reported by main.
int runMap(const std::vector<std::string>& args);
int runEval(const std::vector<std::string>& args);
int runConvert(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runFilters(const std::vector<std::string>& args);
int runSim(const std::vector<std::string>& args);
int runLive(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);

}  // namespace rbpf::cli

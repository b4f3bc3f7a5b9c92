#pragma once

#include <map>
#include <string>
#include <vector>

namespace rbpf::cli {

using CommandFn = int (*)(const std::vector<std::string>& args);

/// The main of a tool executable: argv[1] names one of `commands`; runs it on the remaining
/// arguments and maps what it throws to the exit codes (ConfigError 1, IoError 2, anything else
/// 3), with the message prefixed "rbpf <command>:".
int toolMain(int argc, char** argv, const std::map<std::string, CommandFn>& commands);

}  // namespace rbpf::cli

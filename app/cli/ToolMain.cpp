#include "ToolMain.h"

#include <rbpf/core/Errors.h>

#include <cstdio>
#include <exception>

namespace rbpf::cli {

int toolMain(int argc, char** argv, const std::map<std::string, CommandFn>& commands) {
    const std::string command = argc > 1 ? argv[1] : "";
    const auto it = commands.find(command);
    if (it == commands.end()) {
        std::fprintf(stderr, "rbpf: unknown command '%s' (run `rbpf --help`)\n", command.c_str());
        return 1;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        return it->second(args);
    } catch (const ConfigError& e) {
        std::fprintf(stderr, "rbpf %s: %s\n", command.c_str(), e.what());
        return 1;
    } catch (const IoError& e) {
        std::fprintf(stderr, "rbpf %s: %s\n", command.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rbpf %s: error: %s\n", command.c_str(), e.what());
        return 3;
    }
}

}  // namespace rbpf::cli

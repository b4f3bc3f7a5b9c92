// `rbpf`: the command line's front door. It prints the usage and hands every command to the
// tool that runs it, so that `rbpf --help` loads nothing and `rbpf map` loads neither the live
// stack nor MRPT's observation and map libraries: rbpf-tools (map, eval, info, filters), rbpf-lab
// (convert, sim, bench) and rbpf-live (live), all in <prefix>/libexec beside <prefix>/bin (the
// build tree has the same layout).
#include <rbpf/plugin/Version.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

constexpr const char* kUsage =
    "usage: rbpf <command> [options]\n"
    "\n"
    "commands:\n"
    "  map INPUT --out DIR [--filter F] [--particles N] [--seed S] [--config C.yaml]\n"
    "                      [--set key=value]... [--plugin-path DIR]... [--quiet] [--print-config]\n"
    "                                    batch mapping; writes map.png, map.pgm/.yaml, "
    "trajectories,\n"
    "                                    report.json into DIR\n"
    "  eval --estimate T.txt --reference R.txt [--relations REL]... [--tolerance S] [--json]\n"
    "                                    ATE after SE(2) alignment; Kummerle relative error\n"
    "  convert IN OUT [--format obs|sf]  CARMEN -> rawlog; observations-only <-> sensory-frames\n"
    "  info INPUT                        counts, duration, sensors, rates, beam layout\n"
    "  filters [--plugin-path DIR]...    list filters and their parameters\n"
    "  sim [CONFIG.yaml] --out DIR [--world lab|building|IMAGE] [--seed S] ...\n"
    "                                    simulated world and robot with exact ground truth\n"
    "  live [CONFIG.yaml] --out DIR [--simulated] [--duration S] [--filter F] [--particles N]\n"
    "                                    live mapping (Kobuki + lidar, or the simulated robot);\n"
    "                                    rbpf map's outputs plus live.rawlog; Ctrl-C saves\n"
    "  bench SPEC.yaml --out DIR [-j N] [--quiet] [--datasets DIR] [--commit SHA]\n"
    "                                    every dataset x filter x N x seed as rbpf map runs;\n"
    "                                    results.csv, report.md (95 % intervals), plots\n"
    "\n"
    "  --version                         the version of rbpf and rbpf-studio\n"
    "\n"
    "exit codes: 0 success, 1 bad usage or config, 2 unreadable or invalid input, 3 runtime "
    "failure,\n"
    "4 rbpf map or bench interrupted (outputs written), 5 rbpf map on a log cut short (what was\n"
    "read is mapped)\n";

/// <this executable's folder>/../libexec/<tool>; empty when /proc/self/exe cannot be read.
std::string toolPath(const char* tool) {
    char buf[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return {};
    std::string exe(buf, static_cast<std::size_t>(n));
    const auto slash = exe.rfind('/');
    return exe.substr(0, slash == std::string::npos ? 0 : slash) + "/../libexec/" + tool;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
        !std::strcmp(argv[1], "help")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 1 : 0;
    }
    const std::string command = argv[1];
    if (command == "--version" || command == "version") {
        std::printf("rbpf %s (RBPF Studio)\n", RBPF_STUDIO_VERSION);
        return 0;
    }
    const char* tool = nullptr;
    for (const char* c : {"map", "eval", "info", "filters"})
        if (command == c) tool = "rbpf-tools";
    for (const char* c : {"convert", "sim", "bench"})
        if (command == c) tool = "rbpf-lab";
    if (command == "live") tool = "rbpf-live";
    if (!tool) {
        std::fprintf(stderr, "rbpf: unknown command '%s'\n\n%s", command.c_str(), kUsage);
        return 1;
    }
    const std::string path = toolPath(tool);
    std::vector<char*> args(argv, argv + argc);
    args.push_back(nullptr);
    args[0] = const_cast<char*>(path.c_str());
    ::execv(path.c_str(), args.data());
    std::fprintf(stderr, "rbpf %s: error: cannot run %s: %s\n", command.c_str(),
                 path.empty() ? tool : path.c_str(), std::strerror(errno));
    return 3;
}

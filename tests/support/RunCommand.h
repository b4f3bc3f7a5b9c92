#pragma once

// Running commands from tests: any shell command (output merged), or this build's `rbpf`.

#include "ReadFile.h"
#include "TempDir.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rbpf::test {

struct CommandResult {
    int exit_code = -1;
    std::string output;  ///< stdout and stderr together
};

/// Runs a shell command, capturing its output and exit code.
inline CommandResult runCommand(const std::string& command) {
    CommandResult r;
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// The `rbpf` executable of this build, quoted for the shell.
inline std::string rbpfExe() { return std::string("'") + RBPF_BIN_DIR + "/rbpf'"; }

/// `s` single-quoted for the shell.
inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct CliRun {
    int exit_code = -1;
    std::string out;  ///< stdout
    std::string err;  ///< stderr
};

/// Runs this build's `rbpf` with `args` (shell words), stdout and stderr kept apart; `env` is a
/// prefix such as "RBPF_PLUGIN_PATH=/x".
inline CliRun runRbpf(const std::string& args, const std::string& env = "") {
    const TempDir dir;
    const std::string cmd = (env.empty() ? "" : "env " + env + " ") + rbpfExe() + " " + args +
                            " >" + shellQuote(dir.file("out")) + " 2>" +
                            shellQuote(dir.file("err"));
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(dir.file("out"));
    r.err = readFile(dir.file("err"));
    return r;
}

}  // namespace rbpf::test

"""What bench/compare-builds.py and bench/gmapping-side-by-side.py share: their command line
(`[--repeat N] A B OUT_DIR -- CASE...`) and the ATE of a trajectory against its log's reference."""
import json
import os
import subprocess
import sys


def count_option(argv, flag, default):
    """(value, the rest of argv) for a leading `FLAG N`, N a whole number of at least 1; (default,
    argv) without it. Exits naming the flag when N is not such a number."""
    if len(argv) < 2 or argv[0] != flag:
        return default, argv
    if not argv[1].isdigit() or int(argv[1]) < 1:
        sys.exit(f"{flag} takes a whole number of at least 1, not '{argv[1]}'")
    return int(argv[1]), argv[2:]


def parse_args(argv, default_repeat, usage):
    """(repeat, a, b, out_dir, cases) from `[--repeat N] A B OUT_DIR -- CASE...`; exits with
    `usage` when argv is not that."""
    repeat, argv = count_option(argv, "--repeat", default_repeat)
    if len(argv) < 5 or argv[3] != "--":
        sys.exit(usage)
    return repeat, argv[0], argv[1], argv[2], argv[4:]


def ate(rbpf, trajectory, log):
    """The ATE RMSE (m) of `trajectory` against LOG's reference (NAME.ref.txt beside it, NAME the
    log's name without .gz, .clf, .rawlog or .log), by `rbpf eval`; None without a reference."""
    ref = log
    for ext in (".gz", ".clf", ".rawlog", ".log"):
        if ref.endswith(ext):
            ref = ref[: -len(ext)]
    ref += ".ref.txt"
    if not os.path.exists(ref):
        return None
    ev = subprocess.run([rbpf, "eval", "--estimate", trajectory, "--reference", ref, "--json"],
                        check=True, capture_output=True, text=True)
    return json.loads(ev.stdout)["ate"]["rmse"]

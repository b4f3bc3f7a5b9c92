#!/usr/bin/env python3
"""OpenSLAM GMapping and rbpf map on the same logs, in one run, one process at a time:
gmapping-side-by-side.py [--rbpf-runs K] [--repeat N] GMAPPING_PEER RBPF OUT_DIR -- CASE...

GMAPPING_PEER is bench/peers/gmapping's driver (built from GMapping's sources, see its
CMakeLists.txt); RBPF is bin/rbpf. Each CASE is `name:log:particles[:rbpf args]`, for example
`intel-8:../shared/datasets/radish/intel.clf.gz:8:--set threads=1`. Each case runs GMapping, then
rbpf map (its defaults, seed 1, every output file), in turn, --repeat times (default 3), so a
machine's drift falls on both. Every process is measured by /usr/bin/time, as the performance
issue's table was: wall seconds, CPU seconds (user + system) and the peak resident set (KiB).
The ATE of each trajectory is `rbpf eval`'s against the log's reference (NAME.ref.txt beside it).
Prints a Markdown table of the medians with rbpf's share of GMapping's CPU, per pair of runs made
one after the other (its median and range: the machine drifts less within a pair than across the
run), and of its memory; writes OUT_DIR/side-by-side.json. `--table OUT_DIR` prints the table of
an earlier run again. docs/PERFORMANCE.md quotes its tables.

--rbpf-runs K (default 1) makes each pair GMapping's one run and K runs of rbpf map around it,
the first half before and the rest after: a run of rbpf is a tenth as long as GMapping's, so one
run samples a few seconds of a machine whose speed drifts over seconds, while K runs span the
time GMapping's run does. The pair's share is then the mean of rbpf's K runs over GMapping's
run; the table also gives the range of each single run's share. Every run of a pair must give
the same trajectory as the pair's first (rbpf is deterministic at a fixed seed): the script
stops otherwise."""
import filecmp
import json
import os
import shutil
import statistics
import subprocess
import sys

import runpairs


def timed(cmd):
    """Runs cmd under /usr/bin/time; returns (wall s, CPU s, peak KiB)."""
    proc = subprocess.run(["/usr/bin/time", "-f", "TIME %e %U %S %M"] + cmd,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed (exit {proc.returncode}):\n{proc.stderr}")
    last = [line for line in proc.stderr.splitlines() if line.startswith("TIME ")][-1].split()
    return float(last[1]), float(last[2]) + float(last[3]), int(last[4])


def table(results):
    def med(rows, key):
        return statistics.median(r[key] for r in rows)

    def fmt(v, digits):
        return "-" if v is None else f"{v:.{digits}f}"

    def span(values):
        return f" ({min(values):.3f}-{max(values):.3f})" if len(values) > 1 else ""

    lines = ["| case | CPU s GMapping / rbpf | rbpf / GMapping CPU, per pair | one run of rbpf "
             "/ its pair's GMapping | wall s GMapping / rbpf | peak KiB GMapping / rbpf "
             "| rbpf / GMapping peak | ATE m GMapping / rbpf |",
             "|---|---|---|---|---|---|---|---|"]
    for name, rows in results.items():
        g, r = rows["gmapping"], rows["rbpf"]
        # A row without "pair" is from a run of one rbpf run per pair, in the pairs' order.
        by_pair = [[b for j, b in enumerate(r) if b.get("pair", j) == k] for k in range(len(g))]
        pairs = [statistics.mean(b["cpu"] for b in runs) / a["cpu"]
                 for a, runs in zip(g, by_pair)]
        singles = [b["cpu"] / a["cpu"] for a, runs in zip(g, by_pair) for b in runs]
        lines.append(f"| {name} | {med(g, 'cpu'):.2f} / {med(r, 'cpu'):.2f} "
                     f"| {statistics.median(pairs):.3f}{span(pairs)} "
                     f"| {len(singles)} runs{span(singles)} "
                     f"| {med(g, 'wall'):.2f} / {med(r, 'wall'):.2f} "
                     f"| {med(g, 'peak_kib'):.0f} / {med(r, 'peak_kib'):.0f} "
                     f"| {med(r, 'peak_kib') / med(g, 'peak_kib'):.2f} "
                     f"| {fmt(g[0]['ate'], 3)} / {fmt(r[0]['ate'], 3)} |")
    return "\n".join(lines)


def main(argv):
    if len(argv) == 2 and argv[0] == "--table":
        with open(os.path.join(argv[1], "side-by-side.json")) as f:
            print(table(json.load(f)))
        return
    rbpf_runs, argv = runpairs.count_option(argv, "--rbpf-runs", 1)
    repeat, peer, rbpf, out_dir, cases = runpairs.parse_args(argv, 3, __doc__)
    os.makedirs(out_dir, exist_ok=True)
    results = {}
    for case in cases:
        parts = case.split(":", 3)
        if len(parts) < 3:
            sys.exit(f"case '{case}' is not name:log:particles[:args]")
        name, log, particles = parts[0], parts[1], parts[2]
        args = parts[3].split() if len(parts) == 4 else []
        rows = {"gmapping": [], "rbpf": []}
        for k in range(repeat):
            first = os.path.join(out_dir, f"{name}-rbpf-{k}")

            def run_rbpf(j):
                out = first if j == 0 else f"{first}-{j}"
                wall, cpu, peak = timed([rbpf, "map", log, "--out", out, "--quiet",
                                         "--particles", particles] + args)
                traj = os.path.join(out, "trajectory.txt")
                if j == 0:
                    rbpf_ate = runpairs.ate(rbpf, traj, log)
                else:
                    if not filecmp.cmp(traj, os.path.join(first, "trajectory.txt"), shallow=False):
                        sys.exit(f"{traj} differs from {first}/trajectory.txt: the same command "
                                 "gave another trajectory")
                    rbpf_ate = rows["rbpf"][-1]["ate"]
                    shutil.rmtree(out)
                rows["rbpf"].append({"wall": wall, "cpu": cpu, "peak_kib": peak, "ate": rbpf_ate,
                                     "pair": k})

            before = (rbpf_runs + 1) // 2 if rbpf_runs > 1 else 0
            for j in range(before):
                run_rbpf(j)
            traj = os.path.join(out_dir, f"{name}-gmapping-{k}.txt")
            wall, cpu, peak = timed([peer, log, particles, "1", traj])
            rows["gmapping"].append({"wall": wall, "cpu": cpu, "peak_kib": peak,
                                     "ate": runpairs.ate(rbpf, traj, log)})
            for j in range(before, rbpf_runs):
                run_rbpf(j)
            print(f"{name} {k + 1}/{repeat}: GMapping {rows['gmapping'][-1]}, rbpf "
                  f"{[b['cpu'] for b in rows['rbpf'] if b['pair'] == k]}", file=sys.stderr)
        results[name] = rows
        # Written after every case, so an interrupted run keeps what it measured.
        with open(os.path.join(out_dir, "side-by-side.json"), "w") as f:
            json.dump(results, f, indent=1)
    print(table(results))


if __name__ == "__main__":
    main(sys.argv[1:])

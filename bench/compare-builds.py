#!/usr/bin/env python3
"""Speed and memory of two builds side by side, in one run:
compare-builds.py BEFORE/bin/rbpf AFTER/bin/rbpf OUT_DIR -- CASE...

Each CASE is `name:log:args` (args split on spaces, passed to `rbpf map LOG --out ...`), for
example `intel-30-t1:../shared/datasets/radish/intel.clf.gz:--particles 30 --set threads=1`.
The two builds run each case in turn (before, after, before, after, ... --repeat times), so a
machine's drift falls on both; every figure is report.json's (wall and CPU seconds, peak resident
memory) and the ATE against LOG's reference (NAME.ref.txt beside it) when there is one. Prints a
Markdown table with the medians and the after/before ratios; writes OUT_DIR/compare.json.
docs/PERFORMANCE.md quotes its tables."""
import json
import os
import statistics
import subprocess
import sys

import runpairs


def run(rbpf, log, args, out):
    subprocess.run([rbpf, "map", log, "--out", out, "--quiet", "--set", "output.octomap=false"]
                   + args, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "report.json")) as f:
        totals = json.load(f)["totals"]
    ate = runpairs.ate(rbpf, os.path.join(out, "trajectory.txt"), log)
    with open(os.path.join(out, "trajectory.txt")) as f:
        trajectory = f.read()
    return {"wall": totals["wall_seconds"], "cpu": totals["cpu_seconds"],
            "peak_mb": totals["peak_rss_bytes"] / 1e6, "ate": ate, "trajectory": trajectory}


def main(argv):
    repeat, before, after, out_dir, cases = runpairs.parse_args(argv, 2, __doc__)
    builds = {"before": before, "after": after}
    results = {}
    for case in cases:
        name, log, args = case.split(":", 2)
        results[name] = {b: [] for b in builds}
        for k in range(repeat):
            for b, rbpf in builds.items():
                out = os.path.join(out_dir, name, f"{b}-{k}")
                results[name][b].append(run(rbpf, log, args.split(), out))
    print("| case | wall s before | after | CPU s before | after | after/before CPU | "
          "peak MB before | after | ATE m before | after | same trajectory |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    summary = {}
    for name, r in results.items():
        med = {b: {k: statistics.median(x[k] for x in r[b]) for k in ("wall", "cpu", "peak_mb")}
               for b in builds}
        ate = {b: r[b][0]["ate"] for b in builds}
        same = r["before"][0]["trajectory"] == r["after"][0]["trajectory"]
        summary[name] = {"median": med, "ate": ate, "same_trajectory": same}
        fmt = lambda v: "-" if v is None else f"{v:.3f}"
        print(f"| {name} | {med['before']['wall']:.2f} | {med['after']['wall']:.2f} | "
              f"{med['before']['cpu']:.2f} | {med['after']['cpu']:.2f} | "
              f"{med['after']['cpu'] / med['before']['cpu']:.2f} | "
              f"{med['before']['peak_mb']:.0f} | {med['after']['peak_mb']:.0f} | "
              f"{fmt(ate['before'])} | {fmt(ate['after'])} | {'yes' if same else 'no'} |")
    with open(os.path.join(out_dir, "compare.json"), "w") as f:
        json.dump(summary, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/env python3
"""Resident memory of one command over its run: memory-curve.py OUT.csv -- COMMAND ARGS...

Starts COMMAND, samples its VmRSS from /proc every --interval seconds (default 0.5) until it
exits, writes `seconds,rss_mb` rows to OUT.csv and prints the first, middle, last and peak
samples. Exits with the command's exit code. docs/RELIABILITY.md shows the long runs measured
with it."""
import subprocess
import sys
import time


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def main(argv):
    interval = 0.5
    if len(argv) > 2 and argv[0] == "--interval":
        interval = float(argv[1])
        argv = argv[2:]
    if len(argv) < 3 or argv[1] != "--":
        sys.exit("usage: memory-curve.py [--interval S] OUT.csv -- COMMAND ARGS...")
    out, command = argv[0], argv[2:]
    start = time.monotonic()
    process = subprocess.Popen(command)
    samples = []
    while process.poll() is None:
        value = rss_mb(process.pid)
        if value is not None:
            samples.append((time.monotonic() - start, value))
        time.sleep(interval)
    with open(out, "w") as csv:
        csv.write("seconds,rss_mb\n")
        for t, v in samples:
            csv.write(f"{t:.1f},{v:.1f}\n")
    if samples:
        first, middle, last = samples[0], samples[len(samples) // 2], samples[-1]
        peak = max(v for _, v in samples)
        print(f"{out}: {len(samples)} samples; RSS first {first[1]:.0f} MB ({first[0]:.0f} s), "
              f"middle {middle[1]:.0f} MB ({middle[0]:.0f} s), last {last[1]:.0f} MB "
              f"({last[0]:.0f} s), peak {peak:.0f} MB")
    return process.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

# Time and memory against the particle count: annealed-ga at its defaults on intel, 1 to 300
# particles, seed 1, one run at a time (docs/PERFORMANCE.md's scaling section).
# Run: rbpf bench bench/scaling.yaml --out /tmp/scaling -j 1 --quiet
name: scaling
description: >-
  annealed-ga on intel at 1, 8, 30, 100 and 300 particles, seed 1, one run at a time: wall and
  CPU seconds, peak memory and ms/scan against N.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: annealed-ga
    filter: annealed-ga
particles: [1, 8, 30, 100, 300]
seeds: [1]

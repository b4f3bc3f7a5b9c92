# Time and memory against log length and mapped area: annealed-ga at its defaults on
# freiburg-079 (4791 scans) and freiburg-campus (the largest area), 8 and 30 particles, seed 1,
# one run at a time (docs/PERFORMANCE.md's scaling section).
# Run: rbpf bench bench/scaling-maps.yaml --out /tmp/scaling-maps -j 1 --quiet
name: scaling-maps
description: >-
  annealed-ga on freiburg-079 and freiburg-campus at 8 and 30 particles, seed 1, one run at a
  time: wall and CPU seconds, peak memory and ms/scan on a long log and a large map.
datasets_dir: ../../shared/datasets
datasets:
  - radish: freiburg-079
  - radish: freiburg-campus
filters:
  - label: annealed-ga
    filter: annealed-ga
particles: [8, 30]
seeds: [1]

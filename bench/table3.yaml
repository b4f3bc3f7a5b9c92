# The paper's Table 3: the fewest particles reaching a fixed map quality (map precision >= 0.95
# within one cell, mean over seeds) and the run time there, on the simulated lab and the larger
# office world. 2 worlds x 3 filters x 5 N x 3 seeds = 90 runs.
# Run: rbpf bench bench/table3.yaml --out /tmp/table3 -j 2
# Time (2 shared cores, -j 2): 90 runs took 60 s (2026-12-18), the office world dominating.
name: table3
description: >-
  Table 3 of the paper: fewest particles to reach map precision >= 0.95 (occupied cells within
  one cell of a true wall after the ATE alignment) and the time at that N.
datasets:
  - name: lab
    sim: {world: lab, seed: 1, laps: 2}
  - name: office
    sim: {world: office, seed: 1}
filters:
  - label: basic
    filter: basic
    params: {threads: 1}
  - label: gaussian-resampling
    filter: gaussian-resampling
    params: {threads: 1}
  - label: annealed-ga
    filter: annealed-ga
    params: {threads: 1}
particles: [4, 8, 15, 30, 50]
seeds: [1, 2, 3]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
target: {metric: map_precision, at_least: 0.95}
notes: >-
  Paper, Table 3: 50 / 30 / 8 particles and 413 / 213 / 110 s (basic / [11] / improved).

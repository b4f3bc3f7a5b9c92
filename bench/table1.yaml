# The paper's Table 1 (RMSE, particles, run time) on simulated worlds with exact ground truth:
# basic vs gaussian-resampling (the paper's [11]) vs annealed-ga, N in {10, 20, 40, 80}, 3 seeds.
# 2 worlds x 3 filters x 4 N x 3 seeds = 72 runs.
# Run: rbpf bench bench/table1.yaml --out /tmp/table1 -j 2
# Time on the team machine (2 shared cores, -j 2): all 72 runs took 29 s (2026-12-18); the
# worlds are small and easy, so this is far below the 20-40 min budget (see the results).
name: table1
description: >-
  Table 1 of the paper on simulated worlds: ATE RMSE against the exact ground truth, map
  quality against the exact map, and run time per filter and particle count.
datasets:
  - name: lab
    sim: {world: lab, seed: 1, laps: 2}
  - name: corridor
    sim: {world: corridor, seed: 2, waypoints: "1,1;10,1;1,1"}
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
particles: [10, 20, 40, 80]
seeds: [1, 2, 3]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
notes: >-
  Paper, Table 1: RMSE 2.492 / 1.864 / 0.967 m with 80 / 58 / 43 particles and
  5.63 / 4.24 / 3.56 s (basic / [11] / improved). Our worlds and logs are not the paper's, so
  only the ordering and the trend with N are comparable.

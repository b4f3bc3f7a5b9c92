# The paper's Table 2: RMSE at N = 50 and N = 100 for basic, [11] (gaussian-resampling) and the
# improved filter (annealed-ga), on the simulated lab world, 5 seeds: 30 runs.
# Run: rbpf bench bench/table2.yaml --out /tmp/table2 -j 2
# Time (2 shared cores, -j 2): 30 runs took 15 s (2026-12-18).
name: table2
description: Table 2 of the paper (N = 50 and 100) on the simulated lab world (2 laps).
datasets:
  - name: lab
    sim: {world: lab, seed: 1, laps: 2}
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
particles: [50, 100]
seeds: [1, 2, 3, 4, 5]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
notes: >-
  Paper, Table 2 (RMSE at N = 50 / 100): basic 0.600 / 0.294, [11] 0.463 / 0.210,
  improved 0.262 / 0.101.

# The foundation/paper issue's real-data table: three radish logs x seven filter configurations x
# N in {8, 15, 30} x 3 seeds = 189 `rbpf map` runs. The annealed-ga rows are pinned to the update
# thresholds and weighting these figures were measured with (docs/TUNING.md).
# Run: rbpf bench bench/radish.yaml --out /tmp/radish -j 2
# Time on the team machine (2 shared cores): seeds 1-2 without MRPT on intel took 29 min at -j 2;
# MRPT's RBPF is the slow part (an intel run took 23-370 s at N = 8 and 140-270 s at N = 30,
# depending on the load). The whole spec took 1655 s at -j 2 on 2026-12-18;
# docs/results/radish/report.md says how the published table was run.
name: radish
description: >-
  Radish logs (intel, aces, freiburg-101): ATE against the GMapping-corrected reference, local
  (1/2/5 scans) and loop relative error, cost; basic vs gaussian-resampling vs annealed-ga
  (modes P and S, mode P with the paper's single draw per particle, and alpha = 0, GMapping's
  improved proposal) vs MRPT's own RBPF.
datasets_dir: ../../shared/datasets
datasets:
  - radish: freiburg-101
  - radish: aces
  - radish: intel
filters:
  - label: basic
    filter: basic
    params: {threads: 1}
  - label: gaussian-resampling
    filter: gaussian-resampling
    params: {threads: 1}
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, threads: 1, linear_update: 1, angular_update: 0.5, temper_cess: 0}
  - label: annealed-ga P draws=1
    filter: annealed-ga
    params: {mode: P, draws: 1, threads: 1, linear_update: 1, angular_update: 0.5,
             temper_cess: 0}
  - label: annealed-ga S
    filter: annealed-ga
    params: {mode: S, threads: 1, linear_update: 1, angular_update: 0.5, temper_cess: 0}
  - label: annealed-ga alpha=0
    filter: annealed-ga
    params: {mode: P, alpha_schedule: constant, alpha: 0, threads: 1, linear_update: 1,
             angular_update: 0.5, temper_cess: 0}
  - label: mrpt-rbpf
    filter: mrpt-rbpf
particles: [8, 15, 30]
seeds: [1, 2, 3]
map_args: [--set, output.octomap=false]

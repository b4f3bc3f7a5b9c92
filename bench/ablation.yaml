# Ablation of the annealed-ga filter on the simulated lab world (2 laps), N in {10, 30}, 3 seeds:
# 5 configurations x 2 N x 3 seeds = 30 runs.
# Run: rbpf bench bench/ablation.yaml --out /tmp/ablation -j 2
# Time (2 shared cores, -j 2): 30 runs took 12 s (2026-12-18).
#
# The plugin has no switch that swaps the GA for plain systematic resampling. What is possible:
# - "proposal alone": ga_epsilon = 1000 skips every GA round (f_max - f_avg is always below it)
#   and resample_after_ga = true makes the plugin resample systematically instead (checked on
#   the lab world at N = 10: ga_rounds 0, resampling_count 10); the report's ga_rounds and
#   resampling_count columns show it for every run.
# - "GA alone": the motion-model proposal (alpha = 1, constant, one draw per particle: with the
#   default 16 draws, keeping the best-weighted of 16 motion draws is a better proposal than the
#   motion model) with the GA resampler.
name: ablation
description: >-
  annealed-ga ablation: annealed proposal alone, GA resampler alone, both (mode P and mode S),
  against the basic filter.
datasets:
  - name: lab
    sim: {world: lab, seed: 1, laps: 2}
filters:
  - label: basic
    filter: basic
    params: {threads: 1}
  - label: proposal alone
    filter: annealed-ga
    params: {mode: P, ga_epsilon: 1000, resample_after_ga: true, threads: 1}
  - label: GA alone (alpha=1)
    filter: annealed-ga
    params: {mode: P, alpha_schedule: constant, alpha: 1, draws: 1, threads: 1}
  - label: both (mode P)
    filter: annealed-ga
    params: {mode: P, threads: 1}
  - label: both (mode S)
    filter: annealed-ga
    params: {mode: S, threads: 1}
particles: [10, 30]
seeds: [1, 2, 3]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]

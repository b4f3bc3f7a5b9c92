# The paper's Tables 1-3 on the simulated worlds of bench/robust.yaml, whose odometry is worse
# than the motion model assumes (bench/table1-3.yaml use worlds whose odometry is better, where
# basic matches annealed-ga). Every filter runs with annealed-ga's update schedule and weighting
# (every scan that moved a cell or turned 0.025 rad, increments tempered to a conditional ESS
# of 0.9 N), so the rows differ only in the proposal and the resampling.
# Table 1: ATE RMSE and time per N; Table 2: ATE at N = 50 and 100; Table 3: the fewest
# particles reaching map precision 0.95, and the time there.
# 3 worlds x 4 filters x 6 N x 3 seeds = 216 runs.
# Run: rbpf bench bench/tables-hard.yaml --out /tmp/tables-hard -j 2 --quiet
# docs/results/tables-hard/ holds the last run's report, results and the command.
name: tables-hard
description: >-
  Tables 1-3 of the paper on simulated worlds with hard odometry (heading drift, scale errors,
  noise several times the simulator's default): basic, gaussian-resampling and annealed-ga (modes
  S and P) with the same update schedule and weighting.
datasets:
  # The three worlds of bench/robust.yaml, defined the same way.
  - name: office-drift
    sim: {world: office, seed: 5, rate: 5, wheel-radius-error-left: 0.02,
          wheel-radius-error-right: -0.01, wheelbase-error: 0.03, srr: 0.05, srt: 0.03, stt: 0.05}
  - name: corridor-scale
    sim: {world: corridor, world-size: 40x5, seed: 4, rate: 5, waypoints: "1.5,2.5;38,2.5;1.5,2.5",
          wheel-radius-error: 0.04, srr: 0.05, stt: 0.05}
  - name: lab-noisy
    sim: {world: lab, seed: 6, rate: 5, laps: 3, wheel-radius-error: 0.03, srr: 0.1, srt: 0.05,
          str: 0.025, stt: 0.1}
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
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, threads: 1}
particles: [4, 8, 15, 30, 50, 100]
seeds: [1, 2, 3]
map_args: [--set, output.octomap=false, --set, linear_update=0.05, --set, angular_update=0.025,
           --set, temper_cess=0.9]
target: {metric: map_precision, at_least: 0.95}
notes: >-
  Paper: Table 1, RMSE 2.492 / 1.864 / 0.967 m with 80 / 58 / 43 particles (basic / [11] /
  improved); Table 2, RMSE at N = 50 / 100: basic 0.600 / 0.294, [11] 0.463 / 0.210, improved
  0.262 / 0.101; Table 3, 50 / 30 / 8 particles to a fixed map quality. The worlds are not the
  paper's, so only the ordering and the trend with N are comparable.

# The validation protocol for annealed-ga's defaults (docs/TUNING.md "How a default is chosen"):
# every radish log and three simulated worlds with hard odometry, at N = 8 and 30, 10 seeds.
# 9 datasets x 2 N x 10 seeds = 180 `rbpf map` runs.
# Run: rbpf bench bench/robust.yaml --out /tmp/robust -j 2 --quiet
# docs/results/robust/ holds the last run's report, results and the command.
name: robust
description: >-
  annealed-ga at its defaults on every radish log and on simulated worlds whose odometry is
  worse than the motion model assumes: ATE and loop error (mean, median, worst), runs over 1 m,
  CPU seconds, at N = 8 and 30 over 10 seeds.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
  - radish: aces
  - radish: freiburg-101
  - radish: freiburg-079
  - radish: freiburg-campus
  - radish: infinite-corridor
  # A loop through offices: wheel radii 2 % and -1 % off (heading drift), wheelbase 3 % off,
  # random odometry noise 2.5 to 5 times the simulator's default.
  - name: office-drift
    sim: {world: office, seed: 5, rate: 5, wheel-radius-error-left: 0.02,
          wheel-radius-error-right: -0.01, wheelbase-error: 0.03, srr: 0.05, srt: 0.03, stt: 0.05}
  # A 40 m corridor without features along it, out and back: odometry 4 % long.
  - name: corridor-scale
    sim: {world: corridor, world-size: 40x5, seed: 4, rate: 5, waypoints: "1.5,2.5;38,2.5;1.5,2.5",
          wheel-radius-error: 0.04, srr: 0.05, stt: 0.05}
  # Two laps of the lab with odometry noise five times the default and a 3 % scale error.
  - name: lab-noisy
    sim: {world: lab, seed: 6, rate: 5, laps: 3, wheel-radius-error: 0.03, srr: 0.1, srt: 0.05,
          str: 0.025, stt: 0.1}
filters:
  - label: annealed-ga
    filter: annealed-ga
    params: {threads: 1}
particles: [8, 30]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
map_args: [--set, output.octomap=false]

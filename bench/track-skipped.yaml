# track_skipped (annealed-ga): skipped scans' poses matched on the particle's map, with the motion
# from the last update as a prior, against the default (odometry from the last update).
# 3 radish logs x 2 settings x 20 seeds = 120 runs at N = 8.
# Run: rbpf bench bench/track-skipped.yaml --out /tmp/track-skipped -j 2 --quiet
# Time (2 shared cores, -j 2, 2026-12-13): 120 runs in about 18 min.
# Results (median over seeds 1-20; local / loop error in m and deg; ATE in m):
#   intel        off: ATE 0.209, local 0.079 / 1.87, loop 0.101 / 1.79
#                on:  ATE 0.208, local 0.069 / 1.26, loop 0.095 / 1.16
#   aces         off: ATE 0.459, local 0.086 / 0.89, loop 0.384 / 1.39
#                on:  ATE 0.460, local 0.083 / 0.70, loop 0.371 / 0.97
#   freiburg-101 off: ATE 0.083, local 0.068 / 1.15, loop 0.081 / 1.52
#                on:  ATE 0.082, local 0.059 / 0.36, loop 0.079 / 0.50
# Per seed the ATE moved by at most 0.005 m: updates are untouched. On the simulated worlds
# (the same two filters at N = 30, seeds 1-3, on lab {seed 1, laps 2} and corridor {seed 2,
# waypoints "1,1;10,1;1,1"}) the mean local error went from 0.007 to 0.017 m (lab) and 0.011 to
# 0.040 m (corridor), ATE 0.047 -> 0.046 and 0.098 -> 0.097 m: the simulated odometry is better
# than the motion model's noise says, so the likelihood field's cell steps outweigh it. Hence off
# by default.
name: track-skipped
description: >-
  annealed-ga (mode P, N = 8) with and without track_skipped on intel, aces and freiburg-101:
  the poses of the scans below linear_update / angular_update, by odometry or matched.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
  - radish: aces
  - radish: freiburg-101
filters:
  - label: off
    filter: annealed-ga
    params: {mode: P, threads: 1}
  - label: track_skipped
    filter: annealed-ga
    params: {mode: P, track_skipped: true, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
map_args: [--set, output.octomap=false]

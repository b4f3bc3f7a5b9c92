# track_skipped (annealed-ga): skipped scans' poses matched on the particle's map, with the motion
# from the last update as a prior, against the default (odometry from the last update).
# 3 radish logs x 2 settings x 20 seeds = 120 runs at N = 8.
# Run: rbpf bench bench/track-skipped.yaml --out /tmp/track-skipped -j 2 --quiet
# Time (2 shared cores, -j 2, 2026-12-17): 120 runs in about 9 min.
# Results (median over seeds 1-20; local / loop error in m and deg; ATE in m), re-run on
# 2026-12-17 with the build of dd6c5a1, after the CARMEN reader took each scan's odometry from
# its FLASER line (75f94c7); aces and freiburg-101 gave the same figures as on 2026-12-13,
# intel's moved:
#   intel        off: ATE 0.217, local 0.077 / 1.67, loop 0.096 / 1.57
#                on:  ATE 0.216, local 0.068 / 1.04, loop 0.091 / 0.87
#   aces         off: ATE 0.459, local 0.086 / 0.89, loop 0.384 / 1.39
#                on:  ATE 0.460, local 0.083 / 0.70, loop 0.371 / 0.97
#   freiburg-101 off: ATE 0.083, local 0.068 / 1.15, loop 0.081 / 1.52
#                on:  ATE 0.082, local 0.059 / 0.36, loop 0.079 / 0.50
# Per seed the ATE moved by at most 0.005 m: updates are untouched. Intel seeds 11 and 15 and 4
# aces seeds (6, 15, 18, 20) end over 1 m either way. On the simulated worlds (2026-12-13;
# the same two filters at N = 30, seeds 1-3, on lab {seed 1, laps 2} and corridor {seed 2,
# waypoints "1,1;10,1;1,1"}) the mean local error went from 0.007 to 0.017 m (lab) and 0.011 to
# 0.040 m (corridor), ATE 0.047 -> 0.046 and 0.098 -> 0.097 m: the simulated odometry is better
# than the motion model's noise says, so the likelihood field's cell steps outweigh it. Hence off
# by default.
# draws: 1 and occ_log_odds_miss: -0.4 keep the single proposal draw per particle and the miss
# log-odds these figures were measured with (the defaults are 16 since 2026-12-17,
# bench/draws.yaml, and -0.2 since 2026-12-18, bench/intel-tune.yaml's eleventh sweep).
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
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, threads: 1}
  - label: track_skipped
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, track_skipped: true, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]

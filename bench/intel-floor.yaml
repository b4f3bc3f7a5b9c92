# Issue 3's floor: what annealed-ga makes of intel's scans when its odometry is exact (the
# reference poses, `odometry: reference`), beside the log as recorded.
# Run: rbpf bench bench/intel-floor.yaml --out /tmp/intel-floor -j 2 --quiet (30 runs, about
# 5 s CPU each: 1.5 min with -j 2).
# Result, 2026-12-16 at e77c768 (mean / median ATE, mean / median loop error in m, runs over 1 m):
#   intel          annealed-ga P 0.227 / 0.206, 0.148 / 0.097 (0); tight motion 12.397 / 12.429
#                  (5: the log's odometry is not that good); alpha=0 2.546 / 0.184 (1).
#   intel-exact    annealed-ga P 0.268 / 0.275, 0.116 / 0.119 (0); tight motion 0.140 / 0.087,
#                  0.109 / 0.049 (0; seeds 0.06, 0.10, 0.39, 0.07, 0.09); alpha=0 0.208 / 0.220,
#                  0.105 / 0.086 (0).
# The intel-exact rows are, to the digit, those of the hand-made CARMEN copy of the sixth sweep
# (bench/intel-tune.yaml, "The floor"). At its defaults the filter, given exact odometry, ends no
# nearer the reference than with intel's own; it follows its scan matcher. Only a motion model
# as tight as the exact odometry deserves brings the median under GMapping-30's 0.131 m.
# draws: 1 and occ_log_odds_miss: -0.4 keep the single proposal draw per particle and the miss
# log-odds these figures were measured with (the defaults are 16 since 2026-12-17,
# bench/draws.yaml, and -0.2 since 2026-12-18, bench/intel-tune.yaml's eleventh sweep).
name: intel-floor
description: >-
  annealed-ga (mode P) on intel at N = 8, as recorded and with the reference as its odometry:
  the default, a tight motion model (0.01 for srr, srt, str and stt) and GMapping's proposal
  (alpha = 0).
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
  - name: intel-exact
    radish: intel
    odometry: reference
filters:
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, threads: 1}
  - label: tight motion
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, srr: 0.01, srt: 0.01, str: 0.01, stt: 0.01,
             threads: 1}
  - label: alpha=0
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, alpha_schedule: constant, alpha: 0,
             threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
target: {metric: ate_rmse_m, at_most: 0.131}

# Issue 3: annealed-ga at N = 8 on intel with its motion model narrowed towards intel's odometry.
# `rbpf eval --motion-noise --estimate odometry.txt --reference intel.ref.txt` scores the log's
# odometry (any run's odometry.txt) increment by increment, one per update, as the RMS of its
# error against the reference over E1's sigmas. At ALGORITHM.md section 12's motion noise (srr
# 0.1, srt 0.2, str 0.1, stt 0.2) intel gives x 0.418, y 0.833, theta 0.337, all 0.572 (794
# increments); with srr, srt, str and stt at 0.5 of it (the floors kept) all 1.009, the fit; at
# 0.4 (0.04, 0.08, 0.04, 0.08) x 0.908, y 1.681, theta 0.788, all 1.193; at 0.3 all 1.465.
# (At the default aces gives 0.546, 0.577, 0.318, all 0.494; freiburg-101 0.319, 0.624, 0.160,
# all 0.415.) Section 12's model is 1.7 times as wide as intel's odometry error overall, and 2.4-3
# times in x and heading. The rows: the default; lf_std_hit 0.05 (ALGORITHM.md's lower end); with
# it the motion noise at 0.4 of section 12's; and with track_skipped as well (skipped scans' path
# poses matched, not dead-reckoned). 4 rows x 100 seeds = 400 runs.
# Run: rbpf bench bench/intel-motion.yaml --out /tmp/intel-motion -j 2 --quiet
# Time (2 shared cores, -j 2): about 4 s CPU per run, 400 runs in about 14 min.
# Result, 2026-12-21, built from 8862a3a (mean / median ATE, mean / median loop error in m, runs
# over 1 m; seeds 1-40 and 41-100 in brackets as mean ATE / mean loop):
#   annealed-ga P            0.178 / 0.153, 0.112 / 0.086 (0)  [0.182 / 0.115, 0.176 / 0.110]
#   lf_std_hit=0.05          0.163 / 0.123, 0.113 / 0.077 (1: seed 22, 2.63 m)
#                                                              [0.190 / 0.145, 0.146 / 0.093]
#   lf0.05 motion0.4         0.137 / 0.117, 0.089 / 0.070 (0)  [0.153 / 0.103, 0.126 / 0.080]
#   lf0.05 motion0.4 track   0.135 / 0.116, 0.082 / 0.064 (0)  [0.152 / 0.096, 0.124 / 0.073]
# GMapping-30's 0.131 m / 0.070 m (issue 3's target): the last row's medians are under it, its
# means are not. Seeds 101-200 of the last row (bench/intel-tune.yaml, fifteenth sweep) gave
# 0.145 / 0.138, 0.088 / 0.072 (0). On aces the same setting is worse than the default (seeds
# 1-30: 0.727 / 0.562 m, 7 runs over 1 m, against 0.512 / 0.347 m, 2): the motion noise is the
# robot's, and this spec's is intel's. bench/intel-target.yaml adds every beam at lambda 1/3 to
# the fitted noise (motion 0.5) and its means are under the target as well.
name: intel-motion
description: >-
  annealed-ga (mode P) on intel at N = 8 over seeds 1-100: the default, lf_std_hit 0.05, with the
  motion noise at 0.4 of ALGORITHM.md's, and with track_skipped.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, threads: 1}
  - label: lf_std_hit=0.05
    filter: annealed-ga
    params: {mode: P, lf_std_hit: 0.05, threads: 1}
  - label: lf0.05 motion0.4
    filter: annealed-ga
    params: {mode: P, lf_std_hit: 0.05, srr: 0.04, srt: 0.08, str: 0.04, stt: 0.08, threads: 1}
  - label: lf0.05 motion0.4 track
    filter: annealed-ga
    params: {mode: P, lf_std_hit: 0.05, srr: 0.04, srt: 0.08, str: 0.04, stt: 0.08,
             track_skipped: true, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
        26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
        49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71,
        72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94,
        95, 96, 97, 98, 99, 100]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
target: {metric: ate_rmse_m, at_most: 0.131}

# E5's scan matcher (annealed-ga `matcher`): hill climbing on the likelihood field (the default)
# against MRPT's ICP (mrpt::slam::CICP, icpClassic, its default options: thresholdDist 0.75 m,
# 40 iterations) of the scan points on the particle's occupied cells. The issue asks for
# whichever scores better. 3 radish logs x 2 matchers x 10 seeds = 60 runs at N = 8.
# Run: rbpf bench bench/matcher.yaml --out /tmp/matcher -j 2 --quiet
# Time (2 shared cores, -j 2, 2026-12-14): 60 runs in about 4 min.
# Results (mean / median ATE, mean / median loop error in m, runs with ATE > 1 m; median local
# error m / deg; CPU s per run):
#   intel        hill 0.218 / 0.236, 0.117 / 0.115 (0); seeds 1-20 0.499 / 0.209, 0.521 /
#                0.101 (1), local 0.079 / 1.87, 6.0 s
#                icp  5.541 / 4.757, 6.011 / 4.780 (7); seeds 1-20 5.780 / 4.561, 6.156 /
#                4.511 (15), local 0.137 / 3.04, 7.2 s
#   aces         hill 0.632 / 0.409, 0.711 / 0.480 (1), local 0.087 / 0.87, 3.7 s
#                icp  2.765 / 2.492, 3.468 / 3.545 (7), local 0.107 / 1.13, 3.7 s
#   freiburg-101 hill 0.087 / 0.085, 0.089 / 0.087 (0), local 0.069 / 1.16, 4.6 s
#                icp  0.222 / 0.228, 0.305 / 0.333 (0), local 0.082 / 1.18, 4.6 s
# With tighter ICP thresholds (thresholdDist 0.3 m, thresholdAng 0.05 rad, smallest 0.05 m;
# a throwaway build) intel seeds 1-10 were worse still: 6.888 / 7.426 (8). Hill climbing scores
# better on every log, so it is the default.
# intel again after the CARMEN odometry fix (each scan's FLASER odometry; 2026-12-14, seeds
# 1-10): hill 0.251 / 0.224, 0.173 / 0.102 (0), 5.0 s; icp 7.154 / 7.345, 7.434 / 8.321 (8),
# 5.8 s. aces and freiburg-101 are unchanged by that fix.
# draws: 1 and occ_log_odds_miss: -0.4 keep the single proposal draw per particle and the miss
# log-odds these figures were measured with (the defaults are 16 since 2026-12-17,
# bench/draws.yaml, and -0.2 since 2026-12-18, bench/intel-tune.yaml's eleventh sweep).
name: matcher
description: >-
  annealed-ga (mode P, N = 8) with E5's hill climbing (default) against MRPT's ICP on the
  particle's grid, on intel, aces and freiburg-101.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
  - radish: aces
  - radish: freiburg-101
filters:
  - label: hill
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, threads: 1}
  - label: icp
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, matcher: icp, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]

# annealed-ga `draws`: M draws from the proposal per particle, one kept with probability
# proportional to its E10 weight, the particle's weight grown by their mean (local importance
# resampling). M = 1 is ALGORITHM.md's single draw; the default is 16. intel, N = 8, seeds 1-60,
# M in {1, 16, 64}: 180 runs. The rows pin occ_log_odds_miss: -0.4, the miss log-odds these
# figures were measured with (the default is -0.2 since 2026-12-18, bench/intel-tune.yaml).
# Run: rbpf bench bench/draws.yaml --out /tmp/draws -j 2 --quiet
# Time (2 shared cores, -j 2, 2026-12-17): about 5-7 s CPU per run, so about 9 min.
# Why: every intel seed of 1-40 that diverged with one draw (11, 15, 21, 29, 34, 40) first went
# wrong at one step where all the climbs ended on a wrong optimum (bench/intel-tune.yaml, eighth
# sweep) and one far motion draw took all the weight (N_eff 1.0007). With M draws a particle's
# weight is the mean of M draws' weights rather than one draw's, and the pose it keeps is drawn
# from the M in proportion to their weights, so among them the motion-model draws cover more of
# the heading range E1 allows.
# Results (mean / median ATE, mean / median loop error in m, runs with ATE > 1 m, CPU s per run):
#   intel seeds 1-40   M = 1  1.377 / 0.212, 1.470 / 0.100 (6), 5.9 s (2026-12-17, at e41159c,
#                             the same arithmetic as draws = 1 now)
#                      M = 16 0.198 / 0.168, 0.121 / 0.093 (0), 5.2 s
#                      M = 64 0.195 / 0.177, 0.107 / 0.090 (0), 6.5 s
#   intel seeds 41-60  M = 1  0.192 / 0.169, 0.111 / 0.097 (0), 4.7 s
#                      M = 16 0.184 / 0.142, 0.107 / 0.082 (0), 5.6 s
#                      M = 64 0.378 / 0.181, 0.267 / 0.097 (1: seed 55, 3.85 m), 5.4 s
#   intel seeds 1-60   M = 16 0.194 / 0.166, 0.117 / 0.089 (0; the worst seed 0.705 m)
# The same three on aces (seeds 1-30, this spec with `radish: aces`):
#                      M = 1  0.806 / 0.477, 0.941 / 0.314 (7), 3.7 s
#                      M = 16 0.724 / 0.349, 0.812 / 0.166 (7), 3.9 s
#                      M = 64 0.912 / 0.323, 0.910 / 0.155 (4; seed 5 10.6 m), 4.7 s
# and on freiburg-101 (seeds 1-10): M = 1 0.087 / 0.085, M = 16 0.083 / 0.084, M = 64 0.085 /
# 0.083 (0 each).
# The M = 64 rows of intel and freiburg-101 and the M = 8, 32, 128 rows below came from the
# first build of this change (M from an environment variable, the same arithmetic: aces seeds
# 1-10 at M = 64 gave the same ATE to the digit from both builds).
# Other M on intel seeds 1-40: M = 8 0.963 / 0.202, 0.953 / 0.101 (4); M = 32 0.219 / 0.176,
# 0.144 / 0.092 (1); M = 128 0.234 / 0.187, 0.143 / 0.090 (0), 6.3 s. M = 256 on intel seeds
# 41-60 0.320 / 0.172, 0.249 / 0.089 (1), 9.1 s, and on aces seeds 1-10 0.602 / 0.451 (2).
# M = 16 has no intel seed of 60 over 1 m, and a lower mean and median ATE than M = 1 on all
# three logs at about the same CPU time, so it is the default. On aces seeds 1-10 alone it
# was worse on the mean: 0.815 / 0.350 (3) against M = 1's 0.632 / 0.409 (1). The issue's target (GMapping-30 on intel: ATE 0.131 m, loop 0.070 m)
# is not reached: M = 16 gives 0.194 m and 0.117 m over 60 seeds.
name: draws
description: >-
  annealed-ga (mode P, N = 8) on intel with 1, 16 and 64 draws from the proposal per particle.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: draws=1
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, threads: 1}
  - label: draws=16
    filter: annealed-ga
    params: {mode: P, draws: 16, occ_log_odds_miss: -0.4, threads: 1}
  - label: draws=64
    filter: annealed-ga
    params: {mode: P, draws: 64, occ_log_odds_miss: -0.4, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
        26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
        49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]

# Issue 3: can annealed-ga with N = 8 reach GMapping-30's ATE 0.131 m / loop 0.070 m on intel?
# The likelihood options lf_subcell, lf_hit_means and lf_free_check measured below were removed
# (docs/TUNING.md: no default used them and none was better on every log); their rows are gone.
# The default against the settings ALGORITHM.md leaves open that came closest in the hand sweep
# of 2026-12-13 (/tmp/tune, one job at a time, niced). 10 seeds x 6 configurations = 60 runs.
# Run: rbpf bench bench/intel-tune.yaml --out /tmp/intel-tune -j 2 --quiet
# Time (shared machine): about 5 s CPU per run (lf_subcell about 9 s, lf_hit_means about 13 s),
# 90 runs, so about 6 min with -j 2.
# Results of the sweep (intel, N = 8; mean / median ATE and loop error in m; runs with ATE > 1 m):
#   seeds 1-20: default 0.499 / 0.209 ATE, 0.521 / 0.101 loop (1 of 20);
#   alpha = 0 0.490 / 0.190, 0.511 / 0.102 (1); alpha = 0.2 0.637 / 0.209, 0.598 / 0.108 (2);
#   max_usable_range 15 0.365 / 0.164, 0.321 / 0.088 (1), but on aces (seeds 1-3) 3.01 m against
#   0.27 m. seeds 1-10: lf_std_hit 0.10 0.318 / 0.201 (1); lf_std_hit 0.05 1.750 / 0.171 (3).
# Of 250 intel runs (28 settings, N = 8 and 30) only 2 single seeds reached both 0.131 m and 0.070 m
# (occ_log_odds_miss -0.2 seed 7, lf_std_hit 0.05 seed 6); no setting did on average, so no
# default was changed.
# lf_subcell (distance from the point itself, not its cell centre, to the nearest occupied cell
# centre: L continuous in the pose), 2026-12-13, /tmp/s2/subcell, same protocol, seeds 1-10:
#   default 0.218 / 0.236 ATE, 0.117 / 0.115 loop (0 of 10), 4.9 s CPU per run;
#   lf_subcell 1.683 / 0.222, 2.078 / 0.138 (1: seed 9, 14.4 m), 9.0 s;
#   lf_subcell + lf_std_hit 0.05 2.266 / 0.289, 2.826 / 0.156 (2), 8.3 s;
#   lf_subcell + lf_std_hit 0.10 0.934 / 0.196, 1.018 / 0.106 (1: seed 9, 7.6 m), 9.8 s;
#   lf_subcell + lambda 0.5 0.243 / 0.193, 0.157 / 0.111 (0), 9.0 s, but aces 1.018 / 0.934 ATE;
#   (a bilinear interpolation of the centre distances over the 4 surrounding cells, tried and
#   dropped: 2.903 / 0.514, 3.372 / 0.374 (3), 17.5 s).
#   Seeds 1-3: aces default 0.267 / 0.229 ATE, 0.241 / 0.094 loop, lf_subcell 0.931 / 1.011,
#   1.296 / 1.412 (2 of 3 over 1 m); freiburg-101 default 0.088 / 0.086, 0.093 / 0.095,
#   lf_subcell 0.083 / 0.083, 0.088 / 0.084. Not better on intel or aces, so it stays off.
# Second sweep, 2026-12-13 (/tmp/s3, -j 2, beside other jobs), intel N = 8; mean / median ATE,
# mean / median loop error (m), runs over 1 m, CPU s per run. The default, seeds 1-20:
# 0.499 / 0.209, 0.521 / 0.101 (1), as in the first sweep (same bytes). GMapping's two likelihood
# features first:
#   lf_hit_means (distance to the mean of the endpoints that fell in the cell, GMapping's
#   cell.mean()): seeds 1-10 0.812 / 0.166, 0.824 / 0.092 (1), 12.7 s against the default's 5.3 s;
#   seeds 11-20 1.627 / 0.247, 1.908 / 0.114 (3) against the default's 0.780 / 0.184, 0.925 / 0.091
#   (1); aces seeds 1-3 1.018 / 0.407 (1) against 0.267 / 0.229; freiburg-101 seeds 1-3 0.074 /
#   0.074 against 0.088 / 0.086.
#   lf_free_check (an occupied cell counts only if the cell at the same offset from a point sqrt(2)
#   cells back along the beam is not occupied, GMapping's score()): seeds 1-10 1.409 / 0.241,
#   1.760 / 0.104 (1), 6.7 s; with lf_hit_means 0.655 / 0.216, 0.764 / 0.100 (1), 13.5 s.
#   lf_decimation 1 (every beam, as GMapping): 0.842 / 0.218, 0.699 / 0.125 (2), 14.0 s; with
#   lf_hit_means, seeds 11-20: 0.361 / 0.203, 0.268 / 0.108 (1), 35.1 s; lf_decimation 2 with
#   lf_hit_means, seeds 11-20: 0.286 / 0.188, 0.183 / 0.097 (1), 18.0 s.
#   beta 0.25, seeds 1-4: mean ATE 0.198 against the default's 0.194; beta 0.1 never resamples
#   at N = 8 (N_eff >= 1 > 0.8) and every seed tried (1-4) ended 14-19 m off.
#   Hill climbing from 0.1 m / 0.1 rad steps (match_lstep, match_astep), seeds 1-20: 1.105 /
#   0.179, 1.307 / 0.091 (2), 5.5 s. K grid R_l = R_a = 0.1 (grid_linear_range,
#   grid_angular_range; 405 samples), seeds 1-20: 0.948 / 0.195, 0.996 / 0.100 (2), 23.8 s; both,
#   seeds 11-20: 1.730 / 0.276, 2.179 / 0.119 (2). K grid steps 0.0125 (grid fine), seeds 1-10:
#   1.195 / 0.205, 1.282 / 0.108 (1), 18.3 s.
#   GA, seeds 1-10: greedy_replacement 0.217 / 0.186, 0.149 / 0.096 (0); resample_after_ga
#   0.462 / 0.236, 0.346 / 0.155 (1); crossover_lambda towards_high 0.800 / 0.235, 0.827 / 0.131
#   (1); mutation_kappa 1.0 2.453 / 0.235 (2); mutation_kappa 2.5 1.567 / 0.243 (2).
# Third sweep, 2026-12-13/14 (/tmp/s4, -j 2), intel N = 8, same columns:
#   every scan an update (linear_update 0, angular_update 0), seeds 1-10: 0.502 / 0.263, 0.414 /
#   0.131 (1); 0.5 m / 0.25 rad: 0.426 / 0.244, 0.321 / 0.109 (1); the default on those seeds
#   0.218 / 0.236, 0.117 / 0.115 (0).
#   Grisetti's draw-independent weight (alpha = 0: eta Delta; the mixture: E10 with the Gaussian's
#   density replaced by tau / (eta Delta)), an experiment since removed: alpha = 0 seeds 1-10
#   0.212 / 0.159, 0.113 / 0.087 (0), but seeds 1-20 0.881 / 0.218 (2); the mixture seeds 1-20
#   1.763 / 0.197, 1.934 / 0.103 (4). As with lf_hit_means, 10 seeds looked better than 20 did.
#   ALGORITHM.md section 5's rank classes (H = the ceil(0.2 N) = 2 heaviest, L = the ceil(0.3 N) = 3
#   lightest), an experiment since removed: seeds 1-20 1.310 / 0.189, 1.386 / 0.097 (3); with L =
#   the ceil(0.15 N) = 2 lightest: 0.500 / 0.180, 0.474 / 0.091 (2). Better medians and more
#   diverging seeds, as before. (The default's one diverging seed, 15, collapses through four GA
#   rounds with one high particle: E19 gives the best parent p_c = 0, so every low particle became
#   a copy of it; the rank rule mapped seed 15 to 0.14 m, but seeds 5, 9 and 19 diverged instead.)
#   greedy_replacement, seeds 11-20 added: seeds 1-20 0.502 / 0.206, 0.537 / 0.096 (1: seed 15,
#   5.57 m, as the default), so its 10-seed lead was luck too.
#   Skipped scans matched for their path poses: bench/track-skipped.yaml.
# Fourth sweep, 2026-12-14 (/tmp/s5, -j 2), intel N = 8, seeds 1-20, same columns:
#   lambda 0.5 (the one tempering exponent, so also in the proposal): 2.696 / 0.388, 3.287 / 0.200
#   (5); lambda 0.25: 4.061 / 0.450, 4.516 / 0.398 (7). A broader Gaussian around the match.
#   Weight increments only tempered (log w += g (log tau - log q), and g on the E27 delta; GMapping's
#   1/(ogain N) in effect; a throwaway build, against ALGORITHM.md's one lambda): g 0.5 0.861 /
#   0.205, 0.816 / 0.100 (2), 440 GA rounds, 5.7 distinct ancestors; g 0.2 0.860 / 0.209, 0.945 /
#   0.101 (2), 280 GA rounds, 6.6 ancestors; the default (seeds 1-20) 619 GA rounds, 4.6 ancestors.
#   More diversity, the same median, more diverging seeds.
#   max_usable_range 20: 1.016 / 0.253, 1.106 / 0.119 (2); 25: 1.967 / 0.255, 2.111 / 0.118 (4).
#   N = 30, seeds 1-20 (16 s CPU per run): the default 0.180 / 0.161, 0.110 / 0.087 (0); alpha = 0
#   0.268 / 0.150, 0.205 / 0.084 (2). With 30 particles this filter's median is 0.161 m, above
#   GMapping-30's 0.131 m; the target asks that of 8.
# Fifth sweep, 2026-12-14 (/tmp/s6, -j 2), intel N = 8, seeds 1-20, same columns:
#   motion noise srr/srt/str/stt halved (0.05/0.1/0.05/0.1): 0.959 / 0.217, 0.980 / 0.101 (2);
#   at 0.3 of the defaults: 1.375 / 0.245, 1.529 / 0.152 (4).
#   E5 climbed from x' and from 3 or 7 motion-model draws, the best log L + log p_mot kept (a
#   throwaway build): 4 starts 1.646 / 0.245, 1.725 / 0.096 (6), 14.2 s; 8 starts (seeds 1-19)
#   0.836 / 0.223, 0.697 / 0.093 (5), 25.1 s. From one motion draw instead of x' (GMapping's
#   start): 1.062 / 0.283, 0.890 / 0.144 (5).
#   A heavier uniform floor, lf_z_max 3: 1.048 / 0.207, 1.089 / 0.112 (3); lf_z_max 1: 2.167 /
#   0.178, 2.437 / 0.091 (6).
#   As before, what sharpens the median makes more seeds diverge.
#   Then the CARMEN reader: intel's ODOM timestamps step back 4 times (scans 297, 603, 629,
#   727), and ODOM interpolation gave those scans headings up to 0.55 rad off. Each scan now
#   takes its FLASER line's own odometry. The default after that fix: 1.122 / 0.217, 1.146 /
#   0.096 (2: seeds 11 and 15); every figure above this block used the old odometry.
#   After it, E5 climbing log L + log p_mot instead of log L (a throwaway build, for
#   infinite-corridor, where the default is 21.3 / 8.75 / 7.37 m ATE on seeds 1-3 against 4.27 m
#   for odometry): corridor 7.88 / 7.39 / 21.87 m, intel seeds 1-3 0.264 / 0.238 / 6.26 m.
# Sixth sweep, 2026-12-16 (/tmp/s7, -j 1, beside another bench), intel N = 8, same columns; the
# default on seeds 1-20 is 1.122 / 0.217, 1.146 / 0.096 (2), on seeds 21-40 1.631 / 0.211, 1.795 /
# 0.105 (4). Throwaway builds (an environment variable), all removed again:
#   The Gaussian's covariance scaled by s^2 in E9 (sampling and its density in E10): s = 0.5 seeds
#   1-20 0.709 / 0.181, 0.729 / 0.089 (1), seeds 21-40 1.146 / 0.180, 1.244 / 0.084 (4); s = 0.25
#   2.659 / 0.241 (7); s = 0.1 1.126 / 0.193 (3). On aces, seeds 1-10, s = 0.5 gave 1.168 / 0.533
#   (2) against the default's 0.632 / 0.409 (1); freiburg-101 0.077 / 0.079 against 0.087 / 0.085.
#   s = 0.5 with alpha = 0: 3.026 / 0.205 (6).
#   Weight increments tempered by g (GMapping's 1/(ogain N) is 0.04 at N = 8): g 0.04 0.890 /
#   0.185, 1.029 / 0.094 (1), 138 GA rounds against about 620; g 0.1 0.446 / 0.226, 0.411 / 0.110
#   (1); with s = 0.5, g 0.04 0.792 / 0.188 (1), g 0.2 0.816 / 0.209 (2).
# The floor: intel.clf.gz with each FLASER line's two pose triples replaced by that scan's
# reference pose and the ODOM lines dropped, so the odometry is exact (ATE 0). (Now repeatable:
# bench/intel-floor.yaml, `odometry: reference`, gives the same figures.) Seeds 1-5 (mean /
# median ATE, median loop): the default 0.268 / 0.275, 0.119; with motion noise 0.01 for srr, srt,
# str and stt 0.140 / 0.087, 0.049 (seeds at 0.06-0.39 m). With that tight motion model: lf_std_hit
# 0.05 0.366 / 0.181 (seed 1 1.15 m), 0.10 0.441 / 0.175, 0.15 0.166 / 0.154; lf_decimation 1
# 0.117 / 0.103, 0.052; lf_subcell 0.120 / 0.102, 0.053; lf_hit_means 0.151 / 0.126, 0.052;
# lf_free_check 0.164 / 0.190, 0.081. So even given the reference as its odometry, the filter at
# its defaults ends 0.27 m from it. At the default motion noise it follows its scan matcher
# rather than the exact odometry (tight noise: 0.087 m), every pose drawn around the match
# carries the Gaussian's spread (sigma about 0.019 m and 0.55 deg on intel, most of the heading
# part E7's floor s_a / sqrt(12) = 0.41 deg), and with tight noise the likelihood settings still
# move the median from 0.10 to 0.19 m. The gap to GMapping-30's 0.131 m lies in what the filter
# makes of each scan, not in the odometry it is given.
# A bias found on the way: on maps built from the reference poses, the hill-climb optimum from
# each reference pose lies 8.6 mm ahead of it on intel (7.8 mm on infinite-corridor), heading
# unbiased (-0.013 deg). Beams ending just beyond a wall cell clear its near side, so walls sit
# a fraction of a cell away from where they were seen from. Sparing the 1 or 2 cells around each
# endpoint from the beam's miss updates (a throwaway build) cut it to 4.3 / 3.1 mm, but intel
# seeds 1-20 gave 1.035 / 0.205 and 0.505 / 0.191 (2 over 1 m each), seeds 21-40 with 2 cells
# 2.085 / 0.269 (4), aces seeds 1-10 1.002 / 0.721 (3), freiburg-101 0.072 / 0.072: not better.
# Seventh sweep, 2026-12-17 (/tmp/s8, -j 2, --set only), intel N = 8, same columns; the default
# gives 1.122 / 0.217, 1.146 / 0.096 (2) on seeds 1-20 again, to the digit.
#   GMapping's occupancy (a cell is full when over 10 % of its beams ended there: miss -0.094
#   against hit 0.85): seeds 1-20 0.629 / 0.209, 0.640 / 0.114 (2: seeds 16, 18); with clamp 30,
#   seeds 1-10 0.202 / 0.204; miss -0.2 with clamp 30, seeds 1-10 0.663 / 0.146 (2).
#   Every beam with the likelihood tempered to match (lf_decimation 1), seeds 1-10: lambda 0.333
#   1.146 / 0.275 (2); lambda 0.5 0.393 / 0.283 (1).
#   resolution 0.025: seeds 1-20 0.516 / 0.164, 0.472 / 0.089 (3), seeds 21-40 2.227 / 0.210 (6),
#   so 1.372 / 0.205 (9) over 40 seeds, 12 s CPU per run; with the K grid halved (s_l 0.0125,
#   R_l 0.025) 1.712 / 0.203 (5); with match_lstep 0.025 2.208 / 0.199 (6); resolution 0.03
#   2.719 / 0.259 (6). On aces and freiburg-101 (seeds 1-10) resolution 0.025 gave 0.423 / 0.415
#   and 0.084 / 0.081 against 0.632 / 0.409 and 0.087 / 0.085.
#   lf_max_corr_dist 0.5: 0.820 / 0.220 (2); 0.15: 6.151 / 6.723 (13). occ_log_odds_hit 1.5:
#   1.490 / 0.221 (4). alpha_max 0.3: 0.889 / 0.192 (2); alpha_min 0.1: 1.654 / 0.284 (4).
#   grid_angular_step 0.0125 (ALGORITHM.md's lower end; E7's heading floor 0.21 deg against 0.41),
#   seeds 1-40: 2.062 / 0.225, 2.356 / 0.106 (10), against the default's 1.377 / 0.21 (6).
# Eighth sweep, 2026-12-17 (/tmp/s9, -j 2), intel N = 8, seeds 1-40, same columns; the default in
# the same session 1.377 / 0.212, 1.470 / 0.100 (6: seeds 11, 15, 21, 29, 34, 40), 5.9 s per run.
#   Why seed 11 diverges (12.2 m). Scan 357 is an update after a skipped scan, 1.6 m on from the
#   last update, while the robot turns into a part of the lab its map hardly holds: every
#   climb ends at quality 0.13-0.17. Over those two scans the odometry says the robot turned
#   5.6 deg; the reference says 17.1 deg. E1's heading sigma for that motion is about 19 deg,
#   so 11.5 deg is well inside it. But log L over heading (at the best x, y within 0.4 m) is flat
#   near -300 from -60 to 0 deg around x' and has one peak, -162, at +10 deg, about 6 deg wide.
#   Five of the 8 particles were copies of one parent, so they climbed from the same x' to the
#   same wrong match (-4.7 deg). Of the 4 motion-model draws, none fell in the peak. One draw at
#   -38 deg scored log L -306; its E10 weight (about log L - log alpha) beat the next by 8, N_eff
#   fell to 1.0007, and the GA (classes 1 / 0 / 7) copied that draw into every particle.
#   All six diverging seeds of 1-40 first go wrong (a heading error over 15 deg in one step) the
#   same way: mean match quality 0.05-0.15, N_eff 1.000-1.012, classes 1 / 0 / 7, one ancestor
#   left, and odometry that under-reports the turn since the last update by 10.3-11.5 deg.
#   Seeds 11, 21, 34 and 40 fail at scan 357, seed 15 at 267 (24.4 deg against 35.2) and seed 29
#   at 257 (22.2 against 32.5). Over scans 355-357, 19 of the 40 runs end over 8 deg off: the 14
#   that end under 1 m ATE by 8-17 deg, seeds 11, 21 and 34 by 49-50 deg (15 and 29 had gone
#   before).
#   Climbs from starts around x' as well (a throwaway build, removed again): x_{t-1} (+) (u +-
#   k sigma) along each axis of E1, and the climb that does not fail and ends highest on log L +
#   log p_mot is the match. With k 1 on every axis seed 11 comes out at 0.109 m.
#   - k 1 in x, y and theta (7 climbs): 0.777 / 0.171, 0.799 / 0.090 (4), 17.1 s.
#   - theta +-1 sigma only: 1.268 / 0.181, 1.198 / 0.095 (5), 10.0 s.
#   - theta +-1 and +-2 sigma, x, y 1 sigma: 1.435 / 0.255, 1.475 / 0.110 (11).
#   - theta +-0.5 and +-1 sigma, x, y 1 sigma: 0.720 / 0.203, 0.623 / 0.101 (3).
#   - theta 1 sigma, x, y 0.5 sigma: 0.415 / 0.186, 0.308 / 0.093 (3), 18.4 s. On seeds 41-60
#     it gave 0.516 / 0.176 (2), where the default gave 0.192 / 0.169 (0). On aces (seeds 1-10)
#     1.737 / 0.617 (4) against 0.632 / 0.409 (1), and freiburg-101 0.086 / 0.084 against 0.087
#     / 0.085.
#   - The same, but only when the climb from x' has quality below 0.5: intel 1.148 / 0.198 (4),
#     7.7 s; aces 0.741 / 0.463 (3).
#   The median falls a little on intel, but the wider searches find aliases (aces' corridors)
#   as often as they find a missed turn. Over 60 intel seeds the default diverges 6 times and
#   the best variant 5.
#   alpha_max 0.8 (more motion draws when the match is poor): 2.718 / 0.237 (13); alpha_max 1.0:
#   1.617 / 0.201 (7). match_min_quality 0.2 (such a scan falls back to 8 motion draws): 1.349 /
#   0.211 (5); 0.3: 2.451 / 0.206 (10). lambda 0.7 (ALGORITHM.md's "smaller if N_eff collapses
#   every step"; the default's mean N_eff is 2.94 of 8): 0.479 / 0.205, 0.477 / 0.107 (3), but
#   seeds 41-60 0.884 / 0.206 (2) against the default's 0.192 / 0.169 (0), and aces (seeds 1-10)
#   1.982 / 0.869 (4) against 0.632 / 0.409 (1); lambda 0.5: 1.790 / 0.252 (9).
#   Fewer motion draws, so fewer far ones: alpha_schedule cooling (E13 c) 0.634 / 0.211, 0.638 /
#   0.095 (2), but seeds 41-60 0.370 / 0.211 (1) and aces 1.983 / 0.584 (4); constant alpha 0.02
#   0.497 / 0.199, 0.482 / 0.094 (2); constant alpha 0 0.953 / 0.194 (3). The geometric bridge
#   (E14): 0.960 / 0.185, 1.034 / 0.096 (7). On intel fewer motion draws mean fewer collapses;
#   on aces they mean more.
# Ninth sweep, 2026-12-17 (/tmp/s11, -j 2, --set only), intel N = 8, same columns. The update
# thresholds had last been tried before the CARMEN fix (third sweep). linear_update 0.5 m,
# angular_update 0.25 rad: seeds 1-40 0.456 / 0.222, 0.370 / 0.107 (3), against the default's
# 1.377 / 0.212, 1.470 / 0.100 (6); but seeds 41-60 1.358 / 0.211, 1.415 / 0.112 (4) against
# the default's 0.192 / 0.169, 0.111 / 0.097 (0) in the same run. Over 60 seeds 7 diverge
# against 6. 0.25 m / 0.125 rad, seeds 1-40: 0.808 / 0.275, 0.725 / 0.118 (6). The default stays.
#   GMapping's wider kernels (ALGORITHM.md section 10: exp(-d^2 / 0.05) to match, a Gaussian of
#   sigma 0.158 m; -d^2 / 0.075 to weigh, sigma 0.194 m), seeds 1-40: lf_std_hit 0.15 with
#   lf_max_corr_dist 0.5 3.063 / 0.441, 3.430 / 0.301 (14); 0.2 with 0.6 3.333 / 0.481 (18).
#   Within section 12's range: lf_std_hit 0.10 1.556 / 0.229, 1.705 / 0.118 (7); 0.10 with
#   lf_max_corr_dist 0.4 0.840 / 0.173, 0.870 / 0.102 (5), but seeds 41-60 0.354 / 0.218 (1)
#   against 0.192 / 0.169 (0), aces (seeds 1-10) 2.177 / 0.860 (5) against 0.632 / 0.409 (1),
#   freiburg-101 0.085 / 0.081 against 0.087 / 0.085. Not better: the default stays.
#   Hill-climbing steps (last tried before the CARMEN fix), seeds 1-40: match_astep 0.1 0.819 /
#   0.231, 0.795 / 0.115 (5); match_lstep and match_astep 0.1 1.157 / 0.177, 1.302 / 0.090 (6);
#   match_astep 0.15 with 6 halvings 1.799 / 0.270, 2.029 / 0.141 (9). The default stays.
#   The resampling trigger (seeds 1-4 only, before the fix), seeds 1-40: beta 0.25 1.898 / 0.240,
#   2.089 / 0.114 (9); beta 0.75 0.956 / 0.223, 1.020 / 0.105 (5). The default (0.5) stays.
# A sharper likelihood (sub-cell, hit means, every beam) barely moves the median local error
# (0.076-0.084 m against the default's 0.080 m) and makes more seeds diverge. Of the 50 settings
# tried in the two sweeps none reaches the target on average, so every default stays.
# Tenth sweep, 2026-12-17 (/tmp/s12, -j 2), intel N = 8, seeds 1-40, same columns: draws, M
# proposal draws per particle with one kept (bench/draws.yaml), now 16 by default. With M = 64,
# settings that had sharpened the median at the cost of more diverging seeds:
#   lf_std_hit 0.05: 0.329 / 0.119, 0.244 / 0.071 (2: seeds 1, 8), 5.7 s; lf_hit_means 0.191 /
#   0.168, 0.097 / 0.088 (0), 14.4 s; alpha_max 1.0 0.280 / 0.165 (1); motion noise halved 0.309
#   / 0.192 (1); linear_update 0.5 with angular_update 0.25 0.494 / 0.168 (4); lf_subcell 0.620
#   / 0.187 (3).
# lf_std_hit 0.05 with more draws: M = 128 0.333 / 0.130, 0.237 / 0.074 (2), 8.2 s; M = 256
#   0.147 / 0.131, 0.083 / 0.078 (0), 10.3 s; M = 512 0.303 / 0.156 (2), 13.8 s; M = 1024
#   0.168 / 0.149, 0.092 / 0.082 (0), 22.3 s; M = 64 with alpha_max 1.0 0.423 / 0.132, 0.422 /
#   0.073 (2); lf_std_hit 0.06 with M = 128 0.200 / 0.144, 0.129 / 0.084 (0).
#   lf_std_hit 0.05 with M = 256 came closest (median ATE 0.131 m, mean 0.147 m), but on seeds
#   41-60 it gave 0.561 / 0.157, 0.391 / 0.087 (2) against M = 16's 0.184 / 0.142 (0), and on
#   aces (seeds 1-10) 2.178 / 0.439 (2) against M = 16's 0.815 / 0.350 (3) on those seeds;
#   freiburg-101 0.075 / 0.075 against 0.083 / 0.084. Intel's two blocks of seeds disagree
#   again, so lf_std_hit stays 0.075.
# Eleventh sweep, 2026-12-18 (/tmp/s13, -j 2, --set only), intel N = 8 with the default 16 draws,
# same columns; the default (then occ_log_odds_miss -0.4, which the rows other than the miss
# log-odds rows below used too) gives 0.198 / 0.168, 0.121 / 0.093 (0) on seeds 1-40 as in
# bench/draws.yaml, to the digit. Seeds 1-40:
#   grid_angular_step 0.0125 0.508 / 0.156, 0.510 / 0.086 (2); resolution 0.025 0.250 / 0.170 (1),
#   13.8 s; lf_decimation 2 0.528 / 0.190 (3); beta 0.75 0.285 / 0.175 (1); max_usable_range 15
#   0.844 / 0.251 (4); lf_std_hit 0.06 0.345 / 0.141, 0.297 / 0.081 (2); greedy_replacement 0.233
#   / 0.179 (1); occ_log_odds_clamp 30 0.293 / 0.148 (1).
#   The miss log-odds (walls that more beams cross before they fade; the wall bias found with the
#   floor runs above comes from these updates), with no seed of 1-40 over 1 m:
#     occ_log_odds_miss -0.3   0.177 / 0.160, 0.104 / 0.088
#     occ_log_odds_miss -0.2   0.182 / 0.156, 0.115 / 0.085
#     occ_log_odds_miss -0.15  0.175 / 0.142, 0.116 / 0.085
#     -0.2 with clamp 30       0.173 / 0.155, 0.108 / 0.087
#   and on the other logs (default -0.4 first):
#     intel seeds 41-60  -0.4 0.184 / 0.142 (0); -0.3 0.189 / 0.158 (0); -0.2 0.185 / 0.155 (0);
#                        -0.15 0.300 / 0.126 (1: seed 42)
#     aces seeds 1-30    -0.4 0.724 / 0.349 (7); -0.3 1.294 / 0.624 (9); -0.2 0.512 / 0.347 (2);
#                        -0.15 0.653 / 0.564 (4)
#     freiburg-101 1-10  -0.4 0.083 / 0.084; -0.3 0.076 / 0.077; -0.2 0.074 / 0.074; -0.15 0.070 /
#                        0.071
#   On intel 1-60 -0.3 and -0.2 have the lowest mean ATE (0.181 and 0.183 m against 0.194 m); on
#   aces -0.2 is the best of the four and -0.3 the worst, so the aces figures are mostly seed
#   noise. -0.2 against the default on seeds not used above:
#     intel seeds 61-100 -0.4 0.455 / 0.163, 0.390 / 0.087 (1: seed 89); -0.2 0.172 / 0.149,
#                        0.104 / 0.089 (0)
#     aces seeds 31-60   -0.4 1.203 / 0.504, 1.210 / 0.528 (5); -0.2 0.472 / 0.441,
#                        0.492 / 0.448 (1)
#   so over intel 1-100 0.179 m against 0.298 m, and over aces 1-60 0.492 m (3 over 1 m) against
#   0.964 m (12). It is the better default, and it became the default on 2026-12-18; the
#   parameter is shared by every filter, so the baselines and all of docs/results were rerun.
#   None of these settings reaches the target (0.131 m / 0.070 m) on average.
# Twelfth sweep, 2026-12-18 (/tmp/s14, -j 2), with the new default miss log-odds -0.2, intel N = 8,
# same columns. The radish table's three seeds had mode S at 0.127 m and alpha = 0 far worse than
# before (docs/results/README.md); over more seeds:
#   mode S   intel seeds 1-40   0.167 / 0.151, 0.106 / 0.086 (0); mode P 0.182 / 0.156, 0.115 /
#                               0.085 (0), as in the eleventh sweep, to the digit
#            intel seeds 41-100 0.186 / 0.165, 0.122 / 0.089 (0); mode P 0.176 m (the eleventh
#                               sweep's 41-60 and 61-100)
#            aces seeds 1-60    0.428 / 0.306, 0.454 / 0.172 (4); mode P 0.492 m (3)
#   so mode S and mode P are level over intel 1-100 (0.178 and 0.179 m); P stays the default.
#   alpha = 0 (GMapping's proposal), intel seeds 1-20: miss -0.2 1.792 / 0.227, 2.003 / 0.117 (8);
#   miss -0.4 0.379 / 0.184, 0.290 / 0.090 (1). Without motion-model draws the smaller miss
#   log-odds makes the pure scan-match proposal diverge; run alpha = 0 with
#   `--set occ_log_odds_miss=-0.4`.
#   draws 16 with occ_log_odds_miss: -0.4 gave the eleventh sweep's default row on seeds 1-20 to
#   the digit, so the pinned specs reproduce their recorded figures.
#   The hit log-odds (occ_log_odds_hit, 0.85 by default), mode P:
#     intel seeds 1-40   0.6 0.180 / 0.154, 0.106 / 0.089 (0); 1.2 0.161 / 0.132, 0.106 / 0.085 (0);
#                        1.6 0.193 / 0.152, 0.127 / 0.087 (0); 2.0 0.193 / 0.159, 0.123 / 0.094 (0)
#     intel seeds 41-100 1.2 0.158 / 0.136, 0.103 / 0.088 (0), so 0.159 m over 1-100 against 0.179
#     aces seeds 1-60    1.2 0.615 / 0.463, 0.750 / 0.528 (7) against 0.492 m (3)
#   1.2 is better on intel and worse on aces, and 1.6 is no better than the default on intel:
#   the hit log-odds stays 0.85. None reaches the target on average.
#   Four settings near the default in older sweeps, again at miss -0.2, intel seeds 1-40 (the
#   default 0.182 / 0.156, 0.115 / 0.085 (0)): linear_update 0.5 with angular_update 0.25 0.196 /
#   0.171, 0.110 / 0.081 (0); lf_max_corr_dist 0.4 0.194 / 0.153, 0.116 / 0.089 (0);
#   lf_decimation 2 0.237 / 0.194, 0.161 / 0.090 (1); match_iterations 8 0.185 / 0.147, 0.127 /
#   0.088 (0). None is better on the mean.
# Thirteenth sweep, 2026-12-18 (/tmp/s15, -j 2, --set only), intel N = 8, seeds 1-40, same
# columns; the default 0.182 / 0.156, 0.115 / 0.085 (0) as in the twelfth sweep:
#   grid_angular_step 0.0125 0.256 / 0.144, 0.185 / 0.089 (1: seed 8), 6.6 s; lf_std_hit 0.06
#   0.182 / 0.177, 0.110 / 0.097 (0); lf_std_hit 0.055 0.312 / 0.145, 0.234 / 0.075 (1: seed 9);
#   lf_std_hit 0.05 0.190 / 0.121, 0.145 / 0.077 (1: seed 22, 2.63 m), 4.8 s; draws 64 0.183 /
#   0.184, 0.106 / 0.096 (0), 6.0 s; lf_std_hit 0.05 with draws 64 0.175 / 0.136, 0.126 / 0.079
#   (1: seed 5); with draws 256 0.372 / 0.121, 0.402 / 0.075 (1: seed 12), 8.0 s.
#   lf_std_hit 0.05 without its one diverging seed averages 0.127 m over the other 39, under the
#   target; seed 22 goes the way of the eighth sweep's: match quality 0.53 from scan 827 (0.65 at
#   the default), and at scan 835 N_eff 1.000006, classes 1 / 0 / 7, one ancestor left, the
#   heading error from 0.9 to -21.2 deg in one step (the default's seed 22 has quality 0.90 there).
#   Scale is not the gap: over the default's 40 runs the best similarity (Sim(2)) alignment has
#   scale 1.0028 and ATE 0.170 m against the SE(2) 0.182 m. The error is spread over the whole
#   run (0.10-0.31 m per block of 100 scans), largest over the last 100 scans.
# Fourteenth sweep, 2026-12-21 (/tmp/s16, -j 2, --set only), N = 8, same columns. lf_std_hit 0.05
# on fresh seeds, and with fewer motion draws:
#   intel seeds 41-100 default 0.176 / 0.149, 0.110 / 0.087 (0); lf_std_hit 0.05 0.146 / 0.131,
#                      0.093 / 0.078 (0); with alpha_max 0.3 0.247 / 0.116, 0.231 / 0.076 (2:
#                      seeds 77, 90)
#   intel seeds 1-40   lf_std_hit 0.05 with alpha_max 0.3 0.153 / 0.141, 0.094 / 0.078 (0);
#                      with alpha_schedule cooling 1.220 / 0.149 (5); mode S 0.274 / 0.117, 0.247
#                      / 0.070 (1: seed 31); alpha_max 0.3 alone 0.180 / 0.156, 0.114 / 0.091 (0)
#   aces seeds 1-30    default 0.512 / 0.347, 0.516 / 0.285 (2), as in the eleventh sweep;
#                      lf_std_hit 0.05 0.557 / 0.384, 0.691 / 0.340 (3); with alpha_max 0.3 0.806
#                      / 0.376 (2); alpha_max 0.3 alone 0.605 / 0.341 (3)
#   freiburg-101 1-10  default 0.074 / 0.074; lf_std_hit 0.05 0.067 / 0.067; with alpha_max 0.3
#                      0.070 / 0.071
#   Over intel seeds 1-100 lf_std_hit 0.05 gives 0.164 m (1 run over 1 m) against the default's
#   0.178 m (0), and alpha_max 0.3 with it 0.209 m (2). Its medians (0.121 and 0.131 m) are at the
#   target and its means are not: what sharpens the likelihood still makes some seeds diverge,
#   and on aces it is no better. lf_std_hit is shared by every filter, so a new default would
#   change the baselines too; for a 0.014 m gain on intel alone it stays 0.075.
#   Resampling deferred while the step's mean match quality is below 0.5 (the weights keep
#   accumulating; a throwaway build, removed again), intel seeds 1-100: lf_std_hit 0.05 0.181 /
#   0.126, 0.146 / 0.077 (1: seed 38, 3.65 m; seed 22 now 0.090 m); the default 0.201 / 0.158,
#   0.127 / 0.090 (1: seed 69). The run that ends far off had already jumped 19-82 deg in steps
#   where no particle matched well (quality 0.17-0.39, scans 737 and 835-841 of seed 38), and
#   kept the weight to stay the best: deferring the resampling moves the failure to other seeds.
#   Intel's updates are about 1 m apart, and the odometry's heading change is off by 1.8-5.7 deg
#   a step over scans 730-741 and by up to 10.6 deg (scan 840) over 828-844: every step leans on
#   the scan match.
#   Match quality over the beams whose endpoint, or the cell two cells back along the beam, is
#   known (so a scan into unmapped space keeps a low alpha; all beams when under a quarter are;
#   a throwaway build), intel seeds 1-100: the default 0.202 / 0.148, 0.140 / 0.090 (1: seed 7);
#   lf_std_hit 0.05 0.321 / 0.130, 0.239 / 0.076 (2: seeds 12, 92). Worse on the mean, same
#   medians.
#   More particles, intel seeds 1-20 at the defaults: N = 15 0.331 / 0.169, 0.258 / 0.095 (1:
#   seed 17), 7.2 s; N = 30 0.160 / 0.143, 0.102 / 0.084 (0), 13.2 s; N = 30 with lf_std_hit 0.05
#   0.139 / 0.138, 0.082 / 0.080 (0), 12.4 s. Even 30 particles stay above GMapping-30's 0.131 /
#   0.070 m.
#   The floor again (bench/intel-floor.yaml's intel-exact: the reference as the odometry), at
#   today's defaults, seeds 1-20: the default 0.174 / 0.170, 0.093 / 0.076 (0), level with its
#   0.178 m on the real odometry; motion noise 0.01 (srr, srt, str, stt) 0.118 / 0.102, 0.067 /
#   0.049; with lf_std_hit 0.05 as well 0.100 / 0.088, 0.050 / 0.041. Given exact odometry the
#   default still ends 0.17 m from the reference: the gap is in the pose each scan match gives,
#   not in the particle count or the odometry. Nor is it E7's floor on the Gaussian's spread: the
#   K grid at 0.0125 m / 0.0125 rad steps (a quarter of the floor's variance) is worse on the
#   same runs, 0.205 / 0.197, 0.108 / 0.097 (0) at the default motion noise, 0.167 / 0.119 (1:
#   seed 12) with noise 0.01, 0.129 / 0.136, 0.078 / 0.050 (0) with noise 0.01 and lf_std_hit
#   0.05, at 9.3-9.5 s per run against 2.6-2.7 s.
# Fifteenth sweep, 2026-12-21 (/tmp/s17, -j 2), intel N = 8, same columns.
#   Each particle put at its Gaussian's mean instead of a draw from it (GMapping's practice; the
#   E10 weights unchanged; a throwaway build, removed again), seeds 1-40: the default 0.194 /
#   0.164, 0.126 / 0.083 (0) against 0.182 / 0.156 drawn; lf_std_hit 0.05 0.168 / 0.163, 0.115 /
#   0.084 (0) against 0.190 / 0.121 (1). The draws' spread is not the gap either.
#   The motion model: section 12's noise is 1.7 times as wide as intel's odometry error overall
#   (`rbpf eval --motion-noise`, bench/intel-motion.yaml). Motion noise (srr, srt, str, stt)
#   scaled, seeds 1-40: 0.5 0.307 / 0.185, 0.258 / 0.105 (2); 0.33 0.262 / 0.248, 0.182 / 0.121
#   (0); with lf_std_hit 0.05: 0.5 0.142 / 0.135, 0.086 / 0.076 (0); 0.33 0.292 / 0.131, 0.313 /
#   0.076 (1: seed 28). With lf_std_hit 0.05, seeds 1-100:
#     motion 0.6                  0.151 / 0.126, 0.107 / 0.073 (1: seed 30)
#     motion 0.5                  0.140 / 0.123, 0.092 / 0.070 (0)
#     motion 0.5, draws 64        0.139 / 0.118, 0.092 / 0.074 (0)
#     motion 0.5, lf_std_hit 0.045 instead  0.145 / 0.129, 0.096 / 0.071 (0)
#     motion 0.4                  0.137 / 0.117, 0.089 / 0.070 (0)
#     motion 0.4, occ_log_odds_hit 1.2  0.163 / 0.124, 0.123 / 0.071 (1: seed 95)
#     motion 0.4, alpha_max 0.3   0.230 / 0.120, 0.218 / 0.072 (2: seeds 55, 97)
#     motion 0.4, track_skipped   0.135 / 0.116, 0.082 / 0.064 (0)
#       with lambda 0.8           0.143 / 0.131, 0.083 / 0.068 (0)
#       with lambda 0.6           0.161 / 0.132, 0.102 / 0.075 (0)
#       lf_std_hit 0.04, lambda 0.6  0.352 / 0.138, 0.331 / 0.078 (6)
#       with draws 64             0.124 / 0.103, 0.076 / 0.060 (0)
#     motion 0.3                  0.252 / 0.152, 0.223 / 0.085 (3: seeds 13, 43, 50)
#   Seeds 101-200: motion 0.4 with track_skipped 0.145 / 0.138, 0.088 / 0.072 (0); with draws 64
#   as well 0.163 / 0.106, 0.106 / 0.065 (1: seed 107, 2.40 m). Over seeds 1-200 they give 0.140
#   / 0.124, 0.085 / 0.068 (0) and 0.144 / 0.105, 0.091 / 0.061 (1): the draws-64 lead on seeds
#   1-100 was luck, as the tenth sweep's was. Other logs, lf_std_hit 0.05 with motion 0.4 and
#   track_skipped: aces seeds 1-30 0.727 / 0.562, 1.018 / 0.922 (7) against the default's 0.512 /
#   0.347 (2); freiburg-101 seeds 1-10 0.069 / 0.070, 0.065 / 0.065 against 0.074 / 0.074, 0.075
#   / 0.075. With lf_std_hit 0.05 and motion 0.5: aces 0.577 / 0.491 (2); motion 0.5 alone: aces
#   1.513 / 0.800 (11). The narrower motion model with the sharper likelihood is the best setting
#   on intel in fifteen sweeps (mean ATE 0.135-0.140 m over 100-200 seeds against the default's
#   0.178 m, no run over 1 m), and its medians reach GMapping-30's figures; its means do not, and
#   on aces it is worse. Neither is a default: the motion noise is the robot's (section 12's
#   values stay), and lf_std_hit is shared by every filter.
# Sixteenth sweep, 2026-12-21 (/tmp/s18, -j 2, --set only), intel N = 8, seeds 1-100, same
# columns. B is the fifteenth sweep's best: lf_std_hit 0.05, motion 0.4, track_skipped (0.135 /
# 0.116, 0.082 / 0.064 (0)).
#   B with lf_hit_means           0.132 / 0.113, 0.084 / 0.060 (0), 10.4 s
#   B with lf_subcell             0.152 / 0.120, 0.107 / 0.067 (1: seed 97), 7.0 s
#   B with lf_free_check          0.179 / 0.117, 0.125 / 0.065 (1: seed 59), 4.9 s
#   B with occ_log_odds_miss -0.15  0.160 / 0.126, 0.114 / 0.063 (1: seed 49)
#   B, lf_decimation 2, lambda 0.5  0.131 / 0.109, 0.082 / 0.062 (0), 5.1 s
#   B, lf_decimation 1, lambda 1/3 (below: B with every beam)  0.124 / 0.098, 0.083 / 0.053 (1:
#                                 seed 89, 2.55 m), 9.3 s; seeds 101-200 0.102 / 0.092, 0.061 /
#                                 0.053 (0)
#     with lambda 0.25            0.107 / 0.093, 0.064 / 0.055 (0)
#     with lambda 0.4             0.102 / 0.090, 0.059 / 0.053 (0)
#     with motion 0.5 (the fit)   0.101 / 0.094, 0.060 / 0.052 (0), 9.9 s: bench/intel-target.yaml,
#                                 which gives 0.102 / 0.096, 0.058 / 0.054 (0) on seeds 101-200
#   lf_decimation 1, lambda 1/3 at the defaults otherwise: 0.212 / 0.154, 0.135 / 0.081 (1: seed
#   78). Every beam at a third of the weight each changes little by itself; with the sharper
#   kernel and the narrower motion model the medians fall from 0.116 to 0.090-0.098 m.
#   Seed 89 of B with every beam: at scan 835 the robot turns in place where scans 71, 520-558 and
#   698-700 had been, and its best particle's heading jumped 12.8 deg the wrong way; 4 of the 100
#   runs jumped 10-13 deg there and 3 of them recovered (ATE 0.10-0.12 m); seed 89 collapsed at
#   scans 841 and 843 (N_eff 1.03 and 1.00, classes 1 / 0 / 7, one ancestor left). At the
#   defaults 22 of 100 runs jump over 5 deg at scan 835.
#   Odometry calibrated against the reference (a throwaway copy of intel.clf.gz with each scan's
#   heading increment replaced by 0.969 dtheta + 0.0593 d, the least-squares fit; in the raw log a
#   straight metre's heading is off by about +3 to +5 deg), seeds 1-100: B 0.144 / 0.119, 0.090 /
#   0.062 (0); with motion 0.3 0.200 / 0.170, 0.143 / 0.088 (0). Not better.
#   Other logs: aces seeds 1-30, the default 0.512 / 0.347 (2, fourteenth sweep); B with every
#   beam 0.749 / 0.484, 1.025 / 0.667 (10); every beam at the defaults otherwise 0.511 / 0.357,
#   0.466 / 0.160 (1: seed 20); intel-target's tuned row 0.776 / 0.600, 1.130 / 0.959 (9).
#   freiburg-101 seeds 1-10, the default 0.074 / 0.074: B with every beam 0.068 / 0.067; every
#   beam at the defaults 0.075 / 0.073; the tuned row 0.068 / 0.068.
#   The likelihood and motion settings of B with every beam (without track_skipped, which the
#   baselines lack), seeds 1-10: basic 8.069 / 9.214 m and gaussian-resampling 9.488 / 9.604 m,
#   every run over 1 m: the settings alone do not bring the baselines near the target.
# The rows below pin draws: 1 and occ_log_odds_miss: -0.4, the single proposal draw per particle
# and the miss log-odds the first ten sweeps were measured with (the defaults are 16 since
# 2026-12-17, bench/draws.yaml, and -0.2 since 2026-12-18, the eleventh sweep above).
name: intel-tune
description: >-
  annealed-ga (mode P) on intel at N = 8 over 10 seeds: the default against the tuning candidates
  (GMapping's proposal alpha = 0, a constant alpha of 0.2, lf_std_hit at both ends of ALGORITHM.md's
  0.05-0.10 m range, a shorter usable range, the sub-cell likelihood field, GMapping's endpoint
  means and free-cell test).
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, threads: 1}
  - label: alpha=0
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, alpha_schedule: constant, alpha: 0,
             threads: 1}
  - label: alpha=0.2
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, alpha_schedule: constant, alpha: 0.2,
             threads: 1}
  - label: lf_std_hit=0.10
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, lf_std_hit: 0.10, threads: 1}
  - label: lf_std_hit=0.05
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, lf_std_hit: 0.05, threads: 1}
  - label: max_usable_range=15
    filter: annealed-ga
    params: {mode: P, draws: 1, occ_log_odds_miss: -0.4, max_usable_range: 15, threads: 1}
particles: [8]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
target: {metric: ate_rmse_m, at_most: 0.131}

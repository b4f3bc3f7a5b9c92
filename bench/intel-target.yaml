# Issue 3's target: annealed-ga with 8 particles at GMapping-30's accuracy on intel (ATE 0.131 m,
# loop error 0.070 m). The default against a configuration for intel's robot:
# - the motion noise at half of ALGORITHM.md section 12's (srr 0.05, srt 0.1, str 0.05, stt 0.1,
#   floors kept), the fit `rbpf eval --motion-noise` gives for intel's odometry (overall 1.009,
#   bench/intel-motion.yaml);
# - lf_std_hit 0.05, the lower end of section 12's 0.05-0.10 m;
# - every beam (lf_decimation 1) with the likelihood tempered by lambda = 1/3, section 12's
#   "smaller if N_eff collapses every step": the same sharpness as section 12's every third beam
#   at lambda 1, spread over three times the beams, so the climb and the Gaussian around the match
#   see a smoother field;
# - track_skipped (the skipped scans' path poses matched, not dead-reckoned).
# Run: rbpf bench bench/intel-target.yaml --out /tmp/intel-target -j 2 --quiet
# Time (2 shared cores, -j 2): about 4 s CPU per default run and 10 s per tuned run; 200 runs in
# 22 min beside another bench.
# Result, 2026-12-21, built from 07a773c (mean / median ATE, mean / median loop error in m, runs
# over 1 m; docs/results/intel-target):
#   annealed-ga P     0.187 / 0.166, 0.113 / 0.092 (0); local error 0.074 m, 1.60 deg; 4.0 s CPU
#   tuned for intel   0.102 / 0.096, 0.058 / 0.054 (0); local error 0.044 m, 0.64 deg; 9.9 s CPU
# The tuned row was chosen on seeds 1-100 (bench/intel-tune.yaml, sixteenth sweep), where it gave
# 0.101 / 0.094, 0.060 / 0.052 (0); over seeds 1-200 0.101 m ATE (standard error 0.003) and
# 0.059 m loop error (0.001), the worst run 0.251 m and 0.212 m. Both are under GMapping-30's
# 0.131 m and 0.070 m. They do not carry over to aces, whose odometry fits E1 at about the same
# scale (0.494 at the defaults): there the same row gave 0.776 / 0.600 m (9 runs over 1 m) on
# seeds 1-30 against the defaults' 0.512 / 0.347 m (2). On freiburg-101 (seeds 1-10) it gave
# 0.068 m against 0.074 m.
name: intel-target
description: >-
  annealed-ga (mode P) on intel at N = 8 over seeds 101-200: the default against the motion noise
  fitted to intel's odometry, lf_std_hit 0.05, every beam at lambda 1/3 and track_skipped.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, threads: 1}
  - label: tuned for intel
    filter: annealed-ga
    params: {mode: P, srr: 0.05, srt: 0.1, str: 0.05, stt: 0.1, lf_std_hit: 0.05,
             lf_decimation: 1, lambda: 0.3333, track_skipped: true, threads: 1}
particles: [8]
seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118,
        119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136,
        137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151, 152, 153, 154,
        155, 156, 157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172,
        173, 174, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190,
        191, 192, 193, 194, 195, 196, 197, 198, 199, 200]
# Pinned to the update thresholds and weighting these figures were measured with (the
# defaults before bench/robust.yaml; docs/TUNING.md).
map_args: [--set, output.octomap=false, --set, linear_update=1, --set, angular_update=0.5,
           --set, temper_cess=0]
target: {metric: ate_rmse_m, at_most: 0.131}

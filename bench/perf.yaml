# Cost of every filter at 8 and 30 particles: ms per scan, CPU seconds and peak resident memory
# (report.md's "Cost and filter behaviour" table), with the accuracy beside them, one seed, one
# run at a time so the runs do not share the cores; MRPT's rbpf-slam program (mrpt-apps) as the
# peer, with the mrpt-rbpf filter's settings (bench/peers/rbpf-slam.ini). The runs write every
# output `rbpf map` writes by default, so the peak is a user's. docs/PERFORMANCE.md quotes it.
# Run: rbpf bench bench/perf.yaml --out /tmp/perf -j 1 --quiet
name: perf
description: >-
  Every filter at its defaults on intel and aces, 8 and 30 particles, seed 1, one run at a time:
  the cost columns (ms/scan, CPU s, peak MB) beside the accuracy.
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
  - radish: aces
filters:
  - label: annealed-ga
    filter: annealed-ga
  - label: basic
    filter: basic
  - label: gaussian-resampling
    filter: gaussian-resampling
  - label: mrpt-rbpf
    filter: mrpt-rbpf
  - label: rbpf-slam
    peer: rbpf-slam
    config: peers/rbpf-slam.ini
particles: [8, 30]
seeds: [1]

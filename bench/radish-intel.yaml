# radish.yaml's intel rows again after the CARMEN reader's odometry fix (intel's ODOM timestamps
# step back 4 times, so each scan now takes its FLASER line's own odometry; before, ODOM
# interpolation gave those 4 scans headings up to 0.55 rad off). MRPT's RBPF is left out for
# time (an intel run takes 23-370 s). 5 filters x N in {8, 15, 30} x 3 seeds = 45 runs.
# Run: rbpf bench bench/radish-intel.yaml --out /tmp/radish-intel -j 2 --quiet
name: radish-intel
description: >-
  intel only, as in radish.yaml without mrpt-rbpf, with each scan's odometry from its FLASER
  line: basic vs gaussian-resampling vs annealed-ga (modes P and S, and alpha = 0).
datasets_dir: ../../shared/datasets
datasets:
  - radish: intel
filters:
  - label: basic
    filter: basic
    params: {threads: 1}
  - label: gaussian-resampling
    filter: gaussian-resampling
    params: {threads: 1}
  - label: annealed-ga P
    filter: annealed-ga
    params: {mode: P, threads: 1}
  - label: annealed-ga S
    filter: annealed-ga
    params: {mode: S, threads: 1}
  - label: annealed-ga alpha=0
    filter: annealed-ga
    params: {mode: P, alpha_schedule: constant, alpha: 0, threads: 1}
particles: [8, 15, 30]
seeds: [1, 2, 3]
map_args: [--set, output.octomap=false]

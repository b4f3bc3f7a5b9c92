# The foundation/paper issue's real-data table: three radish logs x six filter configurations x
# N in {8, 15, 30} x 3 seeds = 162 `rbpf map` runs.
# Run: rbpf bench bench/radish.yaml --out /tmp/radish -j 2
# Time on the team machine (2 shared cores, -j 2): seeds 1-2 without MRPT on intel took 29 min;
# MRPT's RBPF alone needs ~6 min per intel run at N = 8 (~25 min at N = 30), so a full run is
# about 60-80 min: over the 40-min budget; drop mrpt-rbpf or intel N = 30 for a quick one.
name: radish
description: >-
  Radish logs (intel, aces, freiburg-101): ATE against the GMapping-corrected reference, local
  (1/2/5 scans) and loop relative error, cost; basic vs gaussian-resampling vs annealed-ga
  (modes P and S, and alpha = 0, GMapping's improved proposal) vs MRPT's own RBPF.
datasets_dir: ../../shared/datasets
datasets:
  - radish: freiburg-101
  - radish: aces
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
  - label: mrpt-rbpf
    filter: mrpt-rbpf
particles: [8, 15, 30]
seeds: [1, 2, 3]
map_args: [--set, output.octomap=false]

#!/usr/bin/env bash
# Installs, builds and maps MRPT's sample rawlog with the paper's filter (annealed-ga, 8 particles);
# prints where the map is. Extra arguments go to `rbpf map` (e.g. --filter basic --particles 30).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/packaging/install-deps.sh"
RBPF_BUILD_TESTS=OFF "$top/packaging/build.sh" product  # no datasets needed
log="/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"
out="$top/out/sena"
"$top/build/bin/rbpf" map "$log" --filter annealed-ga --particles 8 --out "$out" "$@"

#!/usr/bin/env bash
# Configures and builds RBPF Studio into ./build (Release, warnings as errors): everything, or
# the targets given (e.g. `product`: the executables and plugins without the tests).
# RBPF_BUILD_TESTS=OFF configures without the tests.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
cmake -S "$top" -B "$top/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRBPF_WERROR=ON \
  -DRBPF_BUILD_TESTS="${RBPF_BUILD_TESTS:-ON}"
cmake --build "$top/build" -j2 ${1:+--target "$@"}

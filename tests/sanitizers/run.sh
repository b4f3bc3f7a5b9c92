#!/bin/bash
# The whole test suite under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: tests/sanitizers/run.sh [BUILD_DIR] (default ./build-sanitize).
# Builds every target with RBPF_SANITIZE=ON (gcc), then runs ctest with every report fatal.
# Takes about 50 minutes on 2 cores, so CI does not run it (docs/RELIABILITY.md has the last
# run's summary). Extra arguments after BUILD_DIR go to ctest (for example -R 'io\.').
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-sanitize}
shift || true
here="$src/tests/sanitizers"

# Set before the build too: it runs each test executable to list its tests. Child processes
# (the CLI runs the tests start, the bench's rbpf map runs) inherit these.
# alloc_dealloc_mismatch=0: the bounded operator new each target links allocates with malloc.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:alloc_dealloc_mismatch=0"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/ubsan.supp"
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBPF_SANITIZE=ON \
  -DRBPF_WERROR=OFF  # GCC warns falsely (maybe-uninitialized) under the sanitizers
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" -j "$(nproc)" --timeout 3600 --output-on-failure "$@"

#!/bin/bash
# A fuzzing campaign (docs/RELIABILITY.md): tests/fuzz/run-campaign.sh [RUNS] [TARGET...]
# Builds the libFuzzer targets with clang (AddressSanitizer, UndefinedBehaviorSanitizer) into
# build-fuzz/, runs each target (default: all) for RUNS inputs (default 1000000) from its kept
# corpus and the seeds, and merges what it found into the minimised corpus kept in
# tests/fuzz/corpus/<target>/, which fuzz_corpus_test replays in every test run. A crash, leak,
# timeout or out-of-memory input is written to build-fuzz/campaign/artifacts/ and stops that
# target: fix it, copy the input into tests/fuzz/regressions/<target>/ under a name that says
# what it did (replayed too, never merged away), run again. Needs clang and
# libclang-rt-dev (packaging/debian-packages.txt), and rbpf from ./build for the rawlog seeds.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
runs=${1:-1000000}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(carmen-reader rawlog-reader kobuki-packets scip-commands sick-cola sick-lms2xx
           yaml-config set-assignments session-file)
fi
build=${RBPF_FUZZ_BUILD:-$src/build-fuzz}
datasets=${RBPF_DATASETS_DIR:-$src/../shared/datasets}
work=${RBPF_FUZZ_WORK:-$build/campaign}

cmake -S "$src" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DRBPF_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz

# Seeds: frames and configs from the project's encoders; log heads from the real logs.
rm -rf "$work/seeds"
mkdir -p "$work/seeds" "$work/artifacts"
"$build/bin/fuzz-seeds" "$work/seeds"
carmen=$work/seeds/carmen-reader
rawlog=$work/seeds/rawlog-reader
mkdir -p "$carmen" "$rawlog"
cp "$src"/tests/fuzz/seeds/*.log "$carmen/"
if [ -f "$datasets/radish/aces.clf.gz" ]; then
  (zcat "$datasets/radish/aces.clf.gz" || true) | head -12 > "$carmen/aces-head.clf"
fi
gzip -c "$src/tests/fuzz/seeds/tiny.log" > "$carmen/tiny-gz.clf"
if [ -x "$src/build/bin/rbpf" ]; then
  for layout in obs sf; do
    "$src/build/bin/rbpf" convert "$src/tests/fuzz/seeds/tiny.log" "$rawlog/tiny-$layout.rawlog" \
      --format "$layout" > /dev/null
  done
  "$src/build/bin/rbpf" convert "$src/tests/fuzz/seeds/robotlaser.log" "$rawlog/robot.rawlog" \
    --format obs > /dev/null
  gzip -c "$rawlog/tiny-sf.rawlog" > "$rawlog/tiny-sf-gz.rawlog"
else
  echo "note: no ./build/bin/rbpf: the rawlog target starts from its kept corpus only"
fi

status=0
for t in "${targets[@]}"; do
  kept=$src/tests/fuzz/corpus/$t
  regressions=$src/tests/fuzz/regressions/$t
  found=$work/found/$t
  mkdir -p "$kept" "$found" "$regressions"
  echo "== $t: $runs inputs"
  max_len=4096
  [ "$t" = session-file ] && max_len=16384  # map tiles are 2 KB each
  if ! "$build/bin/fuzz-$t" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -max_len=$max_len \
       -print_final_stats=1 -artifact_prefix="$work/artifacts/$t-" \
       "$found" "$kept" "$regressions" "$work/seeds/$t" > "$work/$t.log" 2>&1; then
    echo "   FAILED: $(grep -m1 -E 'ERROR|SUMMARY|invariant' "$work/$t.log" || true)"
    echo "   input: $(ls -t "$work/artifacts/$t-"* 2>/dev/null | head -1)"
    status=1
    continue
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb" \
    "$work/$t.log" | sed 's/^/   /'
  # Minimise: keep the smallest set of inputs that covers what all of them cover.
  merged=$work/merged/$t
  rm -rf "$merged"
  mkdir -p "$merged"
  "$build/bin/fuzz-$t" -merge=1 -max_len=$max_len "$merged" "$kept" "$found" "$work/seeds/$t" \
    > "$work/$t-merge.log" 2>&1
  rm -f "$kept"/*
  cp "$merged"/* "$kept/"
  echo "   kept corpus: $(ls "$kept" | wc -l) inputs, $(du -sk "$kept" | cut -f1) KB"
done
exit $status

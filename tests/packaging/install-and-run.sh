#!/bin/bash
# Packaging.InstallsIntoAPrefixAndRuns: cmake --install into a temporary prefix, then the
# installed rbpf lists its plugins from that prefix and maps a log there, with nothing taken
# from the build tree. Usage: install-and-run.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
prefix=$(mktemp -d /tmp/rbpf-install-XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
fail() { echo "FAIL: $*" >&2; exit 1; }

for f in bin/rbpf bin/rbpf-studio share/applications/rbpf-studio.desktop \
         share/icons/hicolor/scalable/apps/rbpf-studio.svg \
         share/man/man1/rbpf.1.gz share/man/man1/rbpf-studio.1.gz; do
  [ -s "$prefix/$f" ] || fail "$f not installed"
done
# Installed binaries find their libraries relative to themselves, not in the build tree.
for exe in bin/rbpf bin/rbpf-studio; do
  runpath=$(readelf -d "$prefix/$exe" | grep -E 'RUNPATH|RPATH' || true)
  case "$runpath" in
    *'$ORIGIN'*) ;;
    *) fail "$exe: no \$ORIGIN-relative run path: $runpath" ;;
  esac
  case "$runpath" in *"$build"*) fail "$exe: run path into the build tree: $runpath" ;; esac
done

"$prefix/bin/rbpf" --version | grep -Eq '^rbpf [0-9]+\.[0-9]+\.[0-9]+ ' || fail "rbpf --version"
filters=$(env -u RBPF_PLUGIN_PATH "$prefix/bin/rbpf" filters 2> "$prefix/filters.err")
for plugin in annealed-ga gaussian-resampling mrpt-rbpf; do
  echo "$filters" | grep -q "^$plugin  ($prefix/" ||
    fail "plugin $plugin not listed from $prefix: $(cat "$prefix/filters.err")
installed plugins: $(ls -la "$prefix/lib/rbpf-studio/plugins" 2>&1)
filters: $(echo "$filters" | grep '^[a-z]')"
done
echo "$filters" | grep -q "^basic  (built-in)" || fail "basic not listed"

env -u RBPF_PLUGIN_PATH "$prefix/bin/rbpf" map "$src/datasets/radish/freiburg-101.clf.gz" \
  --filter annealed-ga --particles 2 --quiet --out "$prefix/out" || fail "rbpf map failed"
for f in map.png map-figure.png trajectory.txt report.json; do
  [ -s "$prefix/out/$f" ] || fail "rbpf map wrote no $f"
done
# annealed-ga's ICP matcher opens its library (MRPT's ICP) from beside rbpf-core when chosen.
env -u RBPF_PLUGIN_PATH "$prefix/bin/rbpf" map "$src/datasets/radish/freiburg-101.clf.gz" \
  --filter annealed-ga --particles 2 --set matcher=icp --quiet --out "$prefix/out-icp" ||
  fail "rbpf map --set matcher=icp failed"
zcat "$prefix/share/man/man1/rbpf.1.gz" | grep -q '^\.SH EXIT STATUS' || fail "rbpf.1 has no EXIT STATUS"
grep -q '^Exec=rbpf-studio' "$prefix/share/applications/rbpf-studio.desktop" || fail "desktop Exec"
echo "installed into $prefix and ran: $(echo "$filters" | grep -c '^[a-z]') filters, map written"

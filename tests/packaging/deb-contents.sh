#!/bin/bash
# Packaging.DebianPackageHoldsTheProduct: cpack -G DEB in the build folder, then dpkg-deb
# --info and --contents name the programs, the plugins, the desktop entry, the icon, the manual
# pages and Debian dependencies on the libraries they link. Usage: deb-contents.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d /tmp/rbpf-deb-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/rbpf-studio_*.deb)
info=$(dpkg-deb --info "$deb")
contents=$(dpkg-deb --contents "$deb")
echo "$info" | grep -q "Package: rbpf-studio" || fail "package name: $info"
depends=$(echo "$info" | grep "Depends:" || true)
for lib in libmrpt-maps libqt5widgets5 libopencv-core libfyaml zlib1g; do
  echo "$depends" | grep -q "$lib" || fail "no dependency on $lib: $depends"
done
for f in ./usr/bin/rbpf ./usr/bin/rbpf-studio ./usr/libexec/rbpf-tools ./usr/libexec/rbpf-lab \
         ./usr/libexec/rbpf-live ./usr/lib/librbpf-mrpt.so.0.1.0 \
         ./usr/lib/rbpf-studio/plugins/rbpf-plugin-annealed-ga.so \
         ./usr/lib/rbpf-studio/plugins/rbpf-plugin-gaussian-resampling.so \
         ./usr/lib/rbpf-studio/plugins/rbpf-plugin-mrpt-rbpf.so \
         ./usr/lib/librbpf-annealed-ga-icp.so.0.1.0 \
         ./usr/share/applications/rbpf-studio.desktop \
         ./usr/share/icons/hicolor/scalable/apps/rbpf-studio.svg \
         ./usr/share/man/man1/rbpf.1.gz ./usr/share/man/man1/rbpf-studio.1.gz; do
  echo "$contents" | grep -q " $f\$" || fail "$f not in the package"
done
echo "$(basename "$deb"): $(stat -c %s "$deb") bytes, $(echo "$contents" | wc -l) entries"

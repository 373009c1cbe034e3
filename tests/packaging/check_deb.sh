#!/usr/bin/env bash
# Build the Debian package from BUILD_DIR, unpack it into a temporary root (dpkg -x) and run
# the embedded S2 from there, outside the source and build trees.
set -euo pipefail
build_dir="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build_dir" && cpack -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/srpgnc_*_amd64.deb)
echo "package: $(basename "$deb")"
dpkg-deb --field "$deb" Depends
dpkg -x "$deb" "$work/root"
cd "$work"
"$work/root/usr/bin/srpgnc" run --out "$work/s2" --quiet
grep -q '"converged": true' "$work/s2/summary.json"
echo "deb: S2 from the unpacked package ok"

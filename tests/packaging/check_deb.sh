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
depends=$(dpkg-deb --field "$deb" Depends)
recommends=$(dpkg-deb --field "$deb" Recommends)
echo "Depends: $depends"
echo "Recommends: $recommends"
# srpgnc plot needs matplotlib; the headers and the CMake package need the -dev packages.
for p in python3-matplotlib python3-numpy; do
  case ", $depends," in *", $p"[,\ ]*) ;; *) echo "deb: Depends lacks $p"; exit 1 ;; esac
done
for p in libeigen3-dev libsundials-dev libyaml-cpp-dev; do
  case ", $recommends," in *", $p"[,\ ]*) ;; *) echo "deb: Recommends lacks $p"; exit 1 ;; esac
done
dpkg -x "$deb" "$work/root"
cd "$work"
"$work/root/usr/bin/srpgnc" run --out "$work/s2" --quiet
grep -q '"converged": true' "$work/s2/summary.json"
test -s "$work/s2/trajectory.oem" && test -s "$work/s2/attitude.aem"
if [ -d "$work/root/usr/lib/python3/dist-packages/srpgnc" ]; then
  PYTHONPATH="$work/root/usr/lib/python3/dist-packages" SRPGNC_DATA_DIR= /usr/bin/python3 -c "
import srpgnc
r = srpgnc.run(srpgnc.data_dir() / 'scenarios/paper/s3_transfer_osirisrex.yaml')
assert str(srpgnc.data_dir()).startswith('$work/root/usr/share/srpgnc'), srpgnc.data_dir()
assert r.converged, r
print('deb: python module from the unpacked package ok')"
fi
echo "deb: S2 from the unpacked package ok"

#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment (Debian's numpy through
# --system-site-packages; scikit-build-core from PyPI), then run S2 from the installed package
# with its own data, outside the source tree. Exit 77 (skipped) when PyPI is out of reach.
set -euo pipefail
source_dir="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
if ! "$work/venv/bin/pip" download --quiet --no-deps --dest "$work/probe" "scikit-build-core>=0.8" > /dev/null 2>&1; then
  echo "skipped: PyPI (scikit-build-core) is out of reach from this machine"
  exit 77
fi
"$work/venv/bin/pip" install --quiet "$source_dir" > "$work/pip.log" 2>&1 || { tail -40 "$work/pip.log"; exit 1; }
cd "$work"
unset SRPGNC_DATA_DIR PYTHONPATH
"$work/venv/bin/python" - <<PY
import srpgnc
assert srpgnc.__file__.startswith("$work/venv"), srpgnc.__file__
assert str(srpgnc.data_dir()).startswith("$work/venv"), srpgnc.data_dir()
r = srpgnc.run(srpgnc.data_dir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml")
assert r.converged, r
print("pip: srpgnc", srpgnc.__version__, "from", srpgnc.__file__, "converged:", r.summary["converged"])
PY

#!/usr/bin/env bash
# A virtual environment of Debian's python3 without its site packages, with the newest numpy 2
# and the independent readers the tests use from PyPI (pytest, pyyaml, matplotlib; oem and
# ccsds-ndm for the CCSDS files), kept in BUILD_DIR/venv-pypi between runs (installed without
# byte-compiling: 15 s instead of 24 s; Python compiles what the tests import). Then runs
# `CMD ARGS...` with its python first on PATH. Exit 77 (skipped) when PyPI is out of reach.
# Usage: venv.sh BUILD_DIR CMD [ARGS...]
set -euo pipefail
build_dir="$1"
shift
venv="$build_dir/venv-pypi"
packages=("numpy>=2" pytest pyyaml matplotlib "oem>=0.4" "ccsds-ndm>=3")
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import numpy, pytest, yaml, matplotlib, oem, ccsds_ndm" 2> /dev/null; then
  rm -rf "$venv"
  /usr/bin/python3 -m venv "$venv"
  if ! "$venv/bin/pip" install --quiet --disable-pip-version-check --no-compile "${packages[@]}" > "$build_dir/venv-pypi.log" 2>&1; then
    tail -5 "$build_dir/venv-pypi.log"
    echo "skipped: PyPI (${packages[*]}) is out of reach from this machine"
    rm -rf "$venv"
    exit 77
  fi
fi
export PATH="$venv/bin:$PATH"
exec "$@"

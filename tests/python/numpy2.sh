#!/usr/bin/env bash
# The Python suite and both Python examples under the newest numpy 2 (from PyPI, in a virtual
# environment of Debian's python3 without its site packages) against the build-tree module:
# the module is built with Debian's pybind11, and must give the same numbers under numpy 1.24
# (the ctest python.pytest) and numpy 2. Exit 77 (skipped) when PyPI is out of reach.
# Usage: numpy2.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir="$1"
source_dir="$2"
venv="$build_dir/venv-numpy2"  # kept between runs of the same build tree: the download happens once
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import numpy, pytest, yaml, matplotlib" 2> /dev/null; then
  rm -rf "$venv"
  /usr/bin/python3 -m venv "$venv"
  if ! "$venv/bin/pip" install --quiet --disable-pip-version-check "numpy>=2" pytest pyyaml matplotlib > "$build_dir/venv-numpy2.log" 2>&1; then
    tail -5 "$build_dir/venv-numpy2.log"
    echo "skipped: PyPI (numpy>=2, pytest, pyyaml, matplotlib) is out of reach from this machine"
    rm -rf "$venv"
    exit 77
  fi
fi
version=$("$venv/bin/python" -c "import numpy; print(numpy.__version__)")
case "$version" in 2.*) ;; *) echo "numpy2.sh: the venv has numpy $version, not 2.x"; exit 1 ;; esac
export PYTHONPATH="$build_dir/python"
"$venv/bin/python" -m pytest -q -p no:cacheprovider "$source_dir/python/tests"
"$venv/bin/python" "$source_dir/examples/python/fig8_s2.py" "$build_dir/fig8_s2_numpy2.png" | tail -1
"$venv/bin/python" "$source_dir/examples/python/controller_in_own_propagator.py" | tail -1
echo "numpy2: the suite and both examples passed under numpy $version"

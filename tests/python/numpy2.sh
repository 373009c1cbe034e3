#!/usr/bin/env bash
# The Python suite and both Python examples under the newest numpy 2 (from PyPI, venv.sh)
# against the build-tree module, which is built with Debian's pybind11 and must give the same
# numbers under numpy 1.24 (the ctest python.pytest) and numpy 2.
# Usage: venv.sh BUILD_DIR numpy2.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir="$1"
source_dir="$2"
version=$(python -c "import numpy; print(numpy.__version__)")
case "$version" in 2.*) ;; *) echo "numpy2.sh: the venv has numpy $version, not 2.x"; exit 1 ;; esac
export PYTHONPATH="$build_dir/python"
python -m pytest -q -p no:cacheprovider "$source_dir/python/tests"
python "$source_dir/examples/python/fig8_s2.py" "$build_dir/fig8_s2_numpy2.png" | tail -1
python "$source_dir/examples/python/controller_in_own_propagator.py" | tail -1
echo "numpy2: the suite and both examples passed under numpy $version"

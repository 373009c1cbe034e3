#!/usr/bin/env bash
# Configure and build srpgnc into build/ (Release, warnings as errors): every target, or only
# the targets named (tools/main-job.sh builds the executable alone).
# usage: bash tools/build.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release ${SRPGNC_CMAKE_ARGS:-}  # CMakePresets.json
if [ $# -gt 0 ]; then
  cmake --build build --parallel "$(nproc)" --target "$@"
else
  cmake --build build --parallel "$(nproc)"
fi

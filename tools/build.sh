#!/usr/bin/env bash
# Configure and build srpgnc into build/ (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSRPGNC_WERROR=ON ${SRPGNC_CMAKE_ARGS:-}
cmake --build build --parallel "$(nproc)"

#!/usr/bin/env bash
# The README's test command: install dependencies, build, run the whole ctest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600

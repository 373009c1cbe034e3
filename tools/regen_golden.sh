#!/usr/bin/env bash
# Regenerate the golden trajectory of tests/regression/golden/ (the only way it may change);
# then read `git diff tests/regression/golden` before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/bin/srpgnc run tests/regression/golden/s2_2day.yaml --out build/golden_s2_2day --quiet
cp build/golden_s2_2day/trajectory.csv tests/regression/golden/s2_2day_trajectory.csv
echo "updated tests/regression/golden/s2_2day_trajectory.csv"

#!/usr/bin/env bash
# The README's main-job command: install dependencies, build, and show the environment of the
# paper's headline scenario (Bennu at 2025-01-01 TDB).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
./build/bin/srpgnc ephemeris --body scenarios/bodies/bennu.yaml --epoch "2025-01-01T00:00:00 TDB"

#!/usr/bin/env bash
# The README's main-job command: install dependencies, build, run the paper's headline scenario
# (S2, Q-law stationkeeping at Bennu) and plot it. Outputs in runs/s2_stationkeeping_qlaw/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh srpgnc_cli   # the executable only: what the main job runs
./build/bin/srpgnc ephemeris --body scenarios/bodies/bennu.yaml --epoch "2025-01-01T00:00:00 TDB"
./build/bin/srpgnc run scenarios/paper/s2_stationkeeping_qlaw.yaml --out runs/s2_stationkeeping_qlaw
/usr/bin/python3 tools/plot_run.py runs/s2_stationkeeping_qlaw

#!/usr/bin/env bash
# The capture sweep of docs/capture.md: capture_8mmps.yaml at 2, 5, 8, 12 and 16 mm/s.
# usage: bash tools/capture_sweep.sh [OUT_DIR (default runs/capture_sweep)]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/capture_sweep}"
mkdir -p "$out"
for m in 2 5 8 12 16; do
  f="$out/capture_${m}mmps.yaml"
  sed "s/^name: capture_8mmps/name: capture_${m}mmps/; s/value: 8}/value: ${m}}/; s|base: ../paper|base: $PWD/scenarios/paper|" \
      scenarios/campaigns/capture_8mmps.yaml > "$f"
  build/bin/srpgnc campaign "$f" --out "$out/capture_${m}mmps" --quiet
  echo "capture_${m}mmps: $(grep -o '"converged": {"count": [0-9]*' "$out/capture_${m}mmps/campaign.json")"
done

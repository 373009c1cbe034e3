#!/usr/bin/env bash
# Regenerate the golden trajectory of tests/regression/golden/ (the only way it may change):
# prints, per numeric column, the largest absolute and relative difference between the committed
# file and the new run before overwriting it; then read `git diff tests/regression/golden`.
set -euo pipefail
cd "$(dirname "$0")/.."
golden=tests/regression/golden/s2_2day_trajectory.csv
./build/bin/srpgnc run tests/regression/golden/s2_2day.yaml --out build/golden_s2_2day --quiet
/usr/bin/python3 - "$golden" build/golden_s2_2day/trajectory.csv <<'PY'
import csv, sys
old = list(csv.DictReader(open(sys.argv[1], encoding="utf-8")))
new = list(csv.DictReader(open(sys.argv[2], encoding="utf-8")))
if len(old) != len(new) or (old and old[0].keys() != new[0].keys()):
    print(f"rows {len(old)} -> {len(new)}; columns added {sorted(set(new[0]) - set(old[0]))}, "
          f"removed {sorted(set(old[0]) - set(new[0]))}")
cols = [c for c in (new[0] if new else {}) if old and c in old[0]]
print(f"{'column':<20} {'max |diff|':>12} {'max rel':>10}")
for c in cols:
    worst = rel = 0.0
    for a, b in zip(old, new):
        try:
            x, y = float(a[c]), float(b[c])
        except ValueError:
            if a[c] != b[c]:
                worst = rel = float("inf")
            continue
        d = abs(x - y)
        worst = max(worst, d)
        rel = max(rel, d / max(abs(x), 1e-300))
    if worst > 0.0:
        print(f"{c:<20} {worst:>12.3e} {rel:>10.2e}")
print("(columns not listed are identical)")
PY
cp build/golden_s2_2day/trajectory.csv "$golden"
echo "updated $golden"

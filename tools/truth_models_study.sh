#!/usr/bin/env bash
# The truth-model table of docs/dynamics.md: paper S2 (and its polyhedron variant) with the
# body's shadow, the light from the body and a box-wing spacecraft in the truth, one at a time
# and all together, flown by the same flat-plate controller. Prints a Markdown table.
# usage: bash tools/truth_models_study.sh [OUT_DIR (default runs/truth_models)]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/truth_models}"
mkdir -p "$out"
root="$PWD"
# The box-wing facets of scenarios/examples/s2_box_wing.yaml (its truth block, indented).
facets=$(sed -n '/^truth:/,$p' scenarios/examples/s2_box_wing.yaml | tail -n +2)
variant() {  # name base truth-block
  local name="$1" base="$2" truth="$3"
  sed "s|^name: .*|name: $name|; s|\.\./bodies/|$root/scenarios/bodies/|; s|\.\./\.\./data/|$root/data/|" "$base" |
    sed '/^  oem:/d; /^  aem:/d' > "$out/$name.yaml"
  if [ -n "$truth" ]; then printf 'truth:\n%s\n' "$truth" >> "$out/$name.yaml"; fi
  build/bin/srpgnc run "$out/$name.yaml" --out "$out/$name" --quiet || true
}
s2=scenarios/paper/s2_stationkeeping_qlaw.yaml
poly=scenarios/examples/s2_polyhedron.yaml
light="  body_light: point
  bond_albedo: 0.016"
variant s2 "$s2" ""
variant s2_shadow "$s2" "  shadow: sphere"
variant s2_body_light "$s2" "$light"
variant s2_box_wing "$s2" "$facets"
variant s2_all "$s2" "$facets
  shadow: sphere
$light"
variant poly "$poly" ""
variant poly_shape_shadow_light "$poly" "  shadow: shape
  body_light: shape
  bond_albedo: 0.016"
/usr/bin/python3 - "$out" <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
rows = ["s2", "s2_shadow", "s2_body_light", "s2_box_wing", "s2_all", "poly", "poly_shape_shadow_light"]
print("| run | converged at (day) | final mean da (m) | final mean de | r min / max (km) | time in shadow (day) | wall (s) |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for name in rows:
    j = json.loads((out / name / "summary.json").read_text())
    t = j["t_converged_day"]
    e = j["final_mean_errors"]
    print(f"| {name} | {'no' if t is None else f'{t:.2f}'} | {e['da_m']:.2f} | {e['de']:.5f} | "
          f"{j['r_min_m']/1e3:.3f} / {j['r_max_m']/1e3:.3f} | {j['shadow']['time_in_shadow_day']:.3f} | {j['wall_s']:.2f} |")
PY

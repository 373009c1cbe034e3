#!/usr/bin/env bash
# The installed executable with its data, from a folder outside the source and build trees: the
# embedded S2, a shipped scenario and a few cases of a shipped campaign. check.sh runs it with
# the source and build trees hidden when the machine allows a mount namespace.
set -euo pipefail
prefix="$1"; work="$2"
cd "$work"
unset SRPGNC_DATA_DIR
"$prefix/bin/srpgnc" run --out "$work/s2" --quiet
grep -q '"converged": true' "$work/s2/summary.json"
"$prefix/bin/srpgnc" run "$prefix/share/srpgnc/scenarios/paper/s3_transfer_osirisrex.yaml" --out "$work/s3" --quiet
grep -q '"converged": true' "$work/s3/summary.json"
"$prefix/bin/srpgnc" campaign "$prefix/share/srpgnc/scenarios/campaigns/capture_8mmps.yaml" --cases 4 --jobs 2 --out "$work/camp" --quiet
test "$(wc -l < "$work/camp/cases.csv")" -eq 5
"$prefix/bin/srpgnc" validate "$prefix/share/srpgnc/scenarios/campaigns/realistic.yaml" > /dev/null
# The Python module when this build has it (not in the sanitizer build).
if [ -d "$prefix/lib/python3/dist-packages/srpgnc" ]; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import srpgnc
assert str(srpgnc.data_dir()) == '$prefix/share/srpgnc', srpgnc.data_dir()
r = srpgnc.run(srpgnc.data_dir() / 'scenarios/paper/s2_stationkeeping_qlaw.yaml')
assert r.converged and len(r.trajectory['t_s']) == 5041, r
print('installed: python module ok')"
fi

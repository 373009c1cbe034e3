#!/usr/bin/env bash
# Install srpgnc from BUILD_DIR into a temporary prefix, then configure, build and run a
# downstream project that uses find_package(srpgnc).
set -euo pipefail
build_dir="$1"; source_dir="$2"
cxx_flags="${3:-}"; link_flags="${4:-}"  # the build's own (the sanitizer leg links sanitized libraries)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
cmake -S "$source_dir/tests/packaging/consumer" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > /dev/null
cmake --build "$work/build" > /dev/null
"$work/build/consumer_closed_loop"
"$work/build/consumer"
# The installed executable with its data, from a folder outside the source and build trees:
# the embedded S2, a shipped scenario and a few cases of a shipped campaign.
prefix="$work/prefix"
cd "$work"
unset SRPGNC_DATA_DIR
"$prefix/bin/srpgnc" run --out "$work/s2" --quiet
grep -q '"converged": true' "$work/s2/summary.json"
"$prefix/bin/srpgnc" run "$prefix/share/srpgnc/scenarios/paper/s3_transfer_osirisrex.yaml" --out "$work/s3" --quiet
grep -q '"converged": true' "$work/s3/summary.json"
"$prefix/bin/srpgnc" campaign "$prefix/share/srpgnc/scenarios/campaigns/capture_8mmps.yaml" --cases 4 --jobs 2 --out "$work/camp" --quiet
test "$(wc -l < "$work/camp/cases.csv")" -eq 5
echo "installed: run, scenario and campaign from $prefix ok"

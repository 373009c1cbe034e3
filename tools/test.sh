#!/usr/bin/env bash
# The README's test command (what CI runs): install dependencies, then two builds, each running
# the whole ctest suite:
#   1. build/        Release, warnings as errors (the product as shipped);
#   2. build-check/  Debug with AddressSanitizer and UndefinedBehaviorSanitizer (asserts live,
#                    any sanitizer report fails the test that caused it).
# SRPGNC_TEST_LEGS=release runs the first only (a quick local check).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
start=$(date +%s)
bash tools/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
echo "test.sh: release leg done in $(( $(date +%s) - start )) s"
if [ "${SRPGNC_TEST_LEGS:-all}" = "release" ]; then exit 0; fi
start=$(date +%s)
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-check -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSRPGNC_WERROR=ON -DSRPGNC_BUILD_BENCH=OFF -DSRPGNC_PYTHON=OFF \
      -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize"
cmake --build build-check --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-check --output-on-failure --parallel "$(nproc)" --timeout 900
echo "test.sh: sanitizer + debug leg done in $(( $(date +%s) - start )) s"

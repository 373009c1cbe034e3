#!/usr/bin/env bash
# The README's test command (what CI runs): install dependencies, then two builds, each running
# its part of the ctest suite:
#   1. build/        Release, warnings as errors (the product as shipped): every test;
#   2. build-check/  AddressSanitizer and UndefinedBehaviorSanitizer, asserts kept (tests at -O0,
#                    the libraries and the executable at -O1), the flight core in its portable
#                    form (SRPGNC_PORTABLE: plain C++20, no GCC vectors, no AVX2 dispatch)
#                    (any sanitizer report fails the test that caused it): everything memory
#                    errors can affect (unit tests, fuzzing, the golden run, the campaign and
#                    CLI process tests), not the packaging checks nor the 35-day physics
#                    verdicts (labels packaging, physics), whose code paths the others cover.
# Both legs always run; the script fails when either failed, and says which.
# SRPGNC_TEST_LEGS=release runs the first only (a quick local check).
set -uo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh || exit 1

release=0
start=$(date +%s)
bash tools/build.sh && ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600 || release=1
release_s=$(( $(date +%s) - start ))
echo "test.sh: release leg $([ $release = 0 ] && echo passed || echo FAILED) in $release_s s"
if [ "${SRPGNC_TEST_LEGS:-all}" = "release" ]; then exit $release; fi

check=0
start=$(date +%s)
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# GCC 12 with the sanitizers warns maybe-uninitialized inside std::function (std::regex) at -O1:
# a false positive of the instrumented inlining, not of the code.
warnings="-Wno-maybe-uninitialized"
# Debug (-O0 -g, asserts live) for the tests, which compiles fast; -O1 for the libraries and the
# executable, whose code every test runs (SRPGNC_PRODUCT_COMPILE_OPTIONS). Not built here: the
# physics verdicts, the second -fno-exceptions compile of the core, benchmarks, studies, Python.
cmake -S . -B build-check -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSRPGNC_PRODUCT_COMPILE_OPTIONS=-O1 \
      -DSRPGNC_WERROR=ON -DSRPGNC_BUILD_BENCH=OFF -DSRPGNC_BUILD_STUDIES=OFF -DSRPGNC_PYTHON=OFF \
      -DSRPGNC_BUILD_PHYSICS_TESTS=OFF -DSRPGNC_CHECK_NOEXCEPT=OFF -DSRPGNC_FUZZ_MUTANTS=300 -DSRPGNC_PORTABLE=ON \
      -DCMAKE_CXX_FLAGS="$sanitize $warnings" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" &&
  cmake --build build-check --parallel "$(nproc)" &&
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-check --output-on-failure --parallel "$(nproc)" --timeout 600 -LE "packaging|physics" || check=1
check_s=$(( $(date +%s) - start ))
echo "test.sh: release leg $([ $release = 0 ] && echo passed || echo FAILED) in $release_s s;" \
     "sanitizer leg $([ $check = 0 ] && echo passed || echo FAILED) in $check_s s"
[ $release = 0 ] && [ $check = 0 ]

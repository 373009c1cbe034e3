#!/usr/bin/env bash
# The README's test command (what CI runs): install dependencies, check the layout of the C++
# files (clang-format), then two builds, each running its part of the ctest suite:
#   1. build/        Release, warnings as errors (the product as shipped): every test;
#   2. build-check/  AddressSanitizer and UndefinedBehaviorSanitizer, asserts kept (tests at -O0,
#                    the libraries and the executable at -O1, the flight core and the ground
#                    tools in unity batches), the flight core in its portable
#                    form (SRPGNC_PORTABLE: plain C++20, no AVX2 dispatch)
#                    (any sanitizer report fails the test that caused it): everything memory
#                    errors can affect (unit tests, fuzzing, the golden run, the campaign and
#                    CLI process tests), not the packaging checks, the 35-day physics
#                    verdicts (labels packaging, physics) nor the brute-force oracles
#                    (test_oracles), whose code paths the others cover.
# Both legs always run; the script fails when either failed, and says which.
# SRPGNC_TEST_LEGS=release runs the first only (a quick local check).
set -uo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh || exit 1

release=0
start=$(date +%s)
# The layout first (.clang-format): every tracked C++ file as clang-format writes it.
if ! git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror; then
  echo "test.sh: clang-format: the files above differ from .clang-format's layout (clang-format -i FILE)"
  release=1
fi
bash tools/build.sh && ctest --preset release --parallel "$(nproc)" || release=1
release_s=$(( $(date +%s) - start ))
echo "test.sh: release leg $([ $release = 0 ] && echo passed || echo FAILED) in $release_s s"
if [ "${SRPGNC_TEST_LEGS:-all}" = "release" ]; then exit $release; fi

check=0
start=$(date +%s)
# The sanitizer preset (CMakePresets.json): Debug (-O0; -g1, line tables for the sanitizers'
# stack traces; asserts live) for the tests, which compiles fast; -O1 -g0 for the libraries and
# the executable, whose code every test runs hot (SRPGNC_PRODUCT_COMPILE_OPTIONS; without line
# tables a report names their functions, not lines: -g1 cost 17 % of their compile time). Not
# built there: the physics verdicts and the brute-force oracles, the second -fno-exceptions
# compile of the core, benchmarks, studies, Python, the C++ examples (the Release leg runs them). GCC 12 with the sanitizers
# warns maybe-uninitialized inside std::function (std::regex) at -O1: a false positive of the
# instrumented inlining, not of the code, silenced in the preset.
cmake --preset sanitizer > /dev/null &&
  cmake --build --preset sanitizer --parallel "$(nproc)" &&
  ctest --preset sanitizer --parallel "$(nproc)" || check=1
check_s=$(( $(date +%s) - start ))
echo "test.sh: release leg $([ $release = 0 ] && echo passed || echo FAILED) in $release_s s;" \
     "sanitizer leg $([ $check = 0 ] && echo passed || echo FAILED) in $check_s s"
[ $release = 0 ] && [ $check = 0 ]

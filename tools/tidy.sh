#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over the flight core and the ground tools, with the compile commands
# of a build folder (default build/, configured here with CMAKE_EXPORT_COMPILE_COMMANDS). Fails
# on any finding. CI runs it after the test command (.ci/run); about 4 CPU-minutes.
# usage: bash tools/tidy.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
if ! command -v clang-tidy > /dev/null; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang-tidy
fi
cmake -S . -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > /dev/null
files=$(git ls-files 'src/*.cpp' 'ground/src/*.cpp')
# GCC-only warning options of the build are unknown to clang: not a finding.
printf '%s\n' $files | xargs -P "$(nproc)" -n 2 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option
echo "tidy: $(printf '%s\n' $files | wc -l) files clean"

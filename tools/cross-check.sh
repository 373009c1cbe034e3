#!/usr/bin/env bash
# The flight core as a flight computer would build it: plain C++20 (SRPGNC_PORTABLE: no AVX2
# dispatch, no x86 CPU detection), cross compiled for aarch64 with Debian's
# g++-aarch64-linux-gnu, its unit tests run under qemu-user. Core and ground tools only (Eigen,
# GoogleTest from Debian's sources); CI runs it after the test command (.ci/run).
# usage: bash tools/cross-check.sh
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(g++-aarch64-linux-gnu qemu-user libeigen3-dev libgtest-dev cmake ninja-build)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq "${missing[@]}"
fi
start=$(date +%s)
cmake --preset aarch64 > /dev/null  # CMakePresets.json
cmake --build --preset aarch64 --parallel "$(nproc)"
file build-aarch64/bin/test_gravity | grep -q "ARM aarch64" || { echo "cross-check: not an aarch64 build"; exit 1; }
ctest --preset aarch64 --parallel "$(nproc)"
echo "cross-check: aarch64 core and ground unit tests passed under qemu in $(( $(date +%s) - start )) s"

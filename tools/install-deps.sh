#!/usr/bin/env bash
# Install every build, test and plotting dependency of srpgnc from Debian 12 packages.
# Idempotent; run as root (or with sudo available). Nothing is downloaded outside apt.
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev libsundials-dev libyaml-cpp-dev
          libgtest-dev libbenchmark-dev python3 python3-matplotlib python3-numpy
          libopenmpi-dev openmpi-bin dpkg-dev file pkgconf clang-format
          libcli11-dev nlohmann-json3-dev pybind11-dev python3-pybind11 python3-dev
          python3-pytest python3-jsonschema python3-venv python3-yaml)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"

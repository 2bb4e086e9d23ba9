#!/usr/bin/env bash
# Installs the Debian packages ftsim needs (only those missing), then configures and builds.
# Usage: tools/setup.sh [build-dir]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
pkgs=(cmake ninja-build g++ pkg-config libeigen3-dev libsundials-dev libnlopt-cxx-dev libnlopt-dev
      libceres-dev libpugixml-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
      nlohmann-json3-dev libopencv-dev libpng-dev libnetcdf-dev netcdf-bin libproj-dev libboost-dev
      clang libclang-rt-14-dev clang-format ccache python3-scikit-fmm)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"

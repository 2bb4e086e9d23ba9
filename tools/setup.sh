#!/usr/bin/env bash
# Installs the Debian packages ftsim needs (only those missing), then configures and builds; then
# the Python package (python/, pyproject.toml, docs/python.md): a virtual environment .venv with the pinned build
# and test requirements (python/requirements.txt) and ftsim installed into it, built in
# <build-dir>-python (incremental). FTSIM_PYTHON=0 skips the Python part.
# Usage: tools/setup.sh [build-dir]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
pkgs=(cmake ninja-build g++ pkg-config libeigen3-dev libsundials-dev libnlopt-cxx-dev libnlopt-dev
      libceres-dev libpugixml-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
      nlohmann-json3-dev libopencv-dev libpng-dev libfmt-dev libnetcdf-dev netcdf-bin libproj-dev libboost-dev
      clang libclang-rt-14-dev clang-format ccache python3-scikit-fmm python3-venv python3-dev
      valgrind libgdal-dev gdal-bin chromium libminizip-dev patchelf)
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
# Paths relative to the checkout in ccache's hashes: the Python module's build (build-python/)
# and the wheel's build from the unpacked sdist (tools/build_wheel.sh) reuse these objects.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"

if [ "${FTSIM_PYTHON:-1}" = 1 ]; then
  venv="$here/.venv"
  [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$here/python/requirements.txt"
  # The same compiler as the build above: the library's compile lines are then identical
  # (CMakeLists.txt: position-independent everywhere) and ccache serves the objects instead of
  # compiling the library a second time (scikit-build-core would find g++, the build c++).
  cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' "$build/CMakeCache.txt")"
  skb=(-Cbuild-dir="$build-python" -Ccmake.define.CMAKE_CXX_COMPILER="$cxx")
  command -v ccache >/dev/null && skb+=(-Ccmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache)
  "$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation \
    --no-deps --force-reinstall "${skb[@]}" "$here"
fi

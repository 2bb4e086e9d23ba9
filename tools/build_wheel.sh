#!/usr/bin/env bash
# The Python package's sdist and, built from that sdist, its self-contained Linux wheel
# (docs/python.md, "Wheel and sdist"): the wheel carries every non-system shared library the
# engine links (auditwheel repair, patchelf from the package index, both in python/requirements.txt),
# so it installs and imports on a machine without the -dev packages of tools/setup.sh.
#
# The build reuses what tools/setup.sh built: the same compiler and ccache with CCACHE_BASEDIR at
# the project root, and the sdist unpacked to build-wheel/<name>/ with its CMake build folder at
# <name>/build, the place build/ has relative to the checkout, so the library's compile lines are
# the ones of build/ and ccache serves every object. Needs the build requirements in the Python
# that runs it (default .venv: scikit-build-core, nanobind, auditwheel, patchelf).
# Usage: tools/build_wheel.sh [OUTDIR]   (default dist/; prints the wheel's path last)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
py="${FTSIM_PYTHON_EXE:-$here/.venv/bin/python}"
out="$(mkdir -p "${1:-$here/dist}" && cd "${1:-$here/dist}" && pwd)"
work="$here/build-wheel"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
export PATH="$(dirname "$py"):$PATH"  # patchelf and auditwheel of that environment

SECONDS=0
rm -rf "$work" && mkdir -p "$work/sdist" "$work/raw"
sdist="$(cd "$here" && "$py" -c 'import sys
from scikit_build_core.build import build_sdist
print(build_sdist(sys.argv[1]))' "$work/sdist" | tail -n 1)"
tar -xzf "$work/sdist/$sdist" -C "$work"
src="$work/${sdist%.tar.gz}"

cxx=c++
[ -f "$here/build/CMakeCache.txt" ] && cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' "$here/build/CMakeCache.txt")"
skb=(-Cbuild-dir="$src/build" -Ccmake.define.CMAKE_CXX_COMPILER="$cxx")
command -v ccache >/dev/null && skb+=(-Ccmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache)
"$py" -m pip wheel -q --disable-pip-version-check --no-build-isolation --no-deps -w "$work/raw" \
  "${skb[@]}" "$src"
echo "build_wheel: sdist + wheel built in ${SECONDS} s" >&2
raw="$(ls "$work"/raw/*.whl)"
# The platform tag the libraries allow (auditwheel show; the repair below bundles what it lists).
"$py" -m auditwheel show "$raw" >"$work/show.txt"
rm -f "$out"/ftsim_ship-*.whl
"$py" -m auditwheel repair -w "$out" "$raw" >"$work/repair.log" 2>&1 || {
  cat "$work/repair.log" >&2
  exit 1
}
echo "build_wheel: repaired in ${SECONDS} s" >&2
cp "$work/sdist/$sdist" "$out/"
ls "$out"/ftsim_ship-*.whl

#!/usr/bin/env bash
# Builds the libFuzzer targets for long runs (fuzz/README.md):
#   tools/fuzz_build.sh fast   -> build-fuzz/: libFuzzer + UBSan only, -O2 (RelWithDebInfo): the
#                                 build for most of a target's executions
#   tools/fuzz_build.sh asan   -> build-asan/: libFuzzer + ASan + UBSan (as tools/test.sh), for
#                                 the share of executions under AddressSanitizer
# Only the fuzz_* targets are built (clang; the ccache launcher when ccache is installed).
# Then: FTSIM_FUZZ_MERGE=1 tools/fuzz.sh build-fuzz 0 -runs=10000000 -timeout=300
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
kind="${1:-fast}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
case "$kind" in
  fast) dir="$here/build-fuzz"; opts=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFTSIM_SANITIZE_UB=ON) ;;
  # (the configuration of tools/test.sh's build-asan, so that the two share it)
  asan) dir="$here/build-asan"; opts=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g0" -DFTSIM_SANITIZE=ON) ;;
  *) echo "usage: tools/fuzz_build.sh fast|asan" >&2; exit 2 ;;
esac
cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "${opts[@]}" "${launcher[@]}" \
  -DFTSIM_FUZZ=ON -DFTSIM_BENCHMARKS=OFF -DFTSIM_WERROR=OFF > /dev/null
targets=()
for src in "$here"/fuzz/fuzz_*.cpp; do targets+=("$(basename "$src" .cpp)"); done
nice ninja -C "$dir" "${targets[@]}"
echo "fuzz targets in $dir: ${targets[*]}"

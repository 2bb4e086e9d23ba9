#!/usr/bin/env bash
# Set up, build, and run the whole test suite; then the same suite under AddressSanitizer +
# UndefinedBehaviorSanitizer (clang, build-asan/, the *Slow suites left out) and a short run of
# every libFuzzer target (tools/fuzz.sh). The Python package's tests (pytest, python/tests) run
# after the suite. FTSIM_SANITIZERS=0 skips the sanitizer and fuzz steps.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
export CCACHE_BASEDIR="$here"  # as in setup.sh: clones share compiled objects
"$here/tools/setup.sh"
cd "$here/build"
ctest_log="$here/build/Testing/ctest_output.log"
mkdir -p "$(dirname "$ctest_log")"
rc=0
ctest --output-on-failure -j"$(nproc)" --timeout 900 2>&1 | tee "$ctest_log" || rc=$?
echo "== the five slowest tests (ctest's own times)"
"$here/tools/slowest_tests.sh" "$ctest_log" 5
[ "$rc" = 0 ] || exit "$rc"
echo "== the Python package (python/tests, against build/ftsim)"
cd "$here"
FTSIM_CLI="$here/build/ftsim" "$here/.venv/bin/python" -m pytest -q -p no:cacheprovider python/tests \
  --ignore=python/tests/test_fmu.py --ignore=python/tests/test_gis_report.py  # run by ctest (Fmu.FmpyCoSimulation, Gis.ExportAndStudyReport)

if [ "${FTSIM_SANITIZERS:-1}" = 1 ]; then
  asan="$here/build-asan"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$here" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g0" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DFTSIM_SANITIZE=ON -DFTSIM_FUZZ=ON -DFTSIM_WERROR=OFF -DFTSIM_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
  cmake --build "$asan" -j"$(nproc)"
  cd "$asan"
  echo "== the test suite under ASan + UBSan"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --output-on-failure -j"$(nproc)" --timeout 1800 -E 'Slow'
  echo "== fuzz smoke (fixed seed, a fixed number of runs: repeatable)"
  "$here/tools/fuzz.sh" "$asan" 0 -seed=1 -runs="${FTSIM_FUZZ_RUNS:-15000}"
fi

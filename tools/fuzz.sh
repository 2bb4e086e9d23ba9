#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (built by FTSIM_FUZZ=ON, e.g. in build-asan by
# tools/test.sh) on a seed corpus made from the shipped files.
#   tools/fuzz.sh [build-dir] [seconds per target] [extra libFuzzer flags...]
# CI (tools/test.sh) runs a short smoke; the long run of fuzz/README.md is
#   tools/fuzz.sh build-asan 0 -runs=10000000
# FTSIM_FUZZ_TARGETS="fuzz_track fuzz_grid" runs only those targets (default: every fuzz_*).
# Exits non-zero when a target finds a crash (its reproducer is left in the corpus folder).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$here/build-asan}" && pwd)"
seconds="${2:-10}"
shift 2 || true
work="$build/fuzz-corpus"
mkdir -p "$work"
seed() {  # seed TARGET FILES...
  local t="$1"; shift
  mkdir -p "$work/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$work/$t/$(echo "$f" | tr '/' '_')"; done
}
cd "$here"
seed fuzz_ship config/ships/*/ship.xml config/ships/*/*/ship.xml
seed fuzz_autopilot config/autopilots/*.xml
seed fuzz_scenario config/scenarios/*.xml
seed fuzz_track tracks/*
seed fuzz_calibration config/calibration/*.xml
seed fuzz_grid bathymetry/*.asc
seed fuzz_study config/studies/*.xml
seed fuzz_environment
printf '<environment><coeff name="depth" unit="m" value="25"/><coeff name="current_speed" unit="m/s" value="1"/></environment>' > "$work/fuzz_environment/uniform.xml"
printf '<environment><bathymetry type="canal" file="../../bathymetry/panama_canal_section.xml"/><coeff name="water_level" unit="m" value="0.5"/></environment>' > "$work/fuzz_environment/canal.xml"
printf 'ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\nNODATA_value -9999\n1 2 3\n4 -9999 6\n' > "$work/fuzz_grid/grid.asc"
status=0
for exe in "$build"/fuzz_*; do
  [ -x "$exe" ] || continue
  t="$(basename "$exe")"
  if [ -n "${FTSIM_FUZZ_TARGETS:-}" ] && [[ " $FTSIM_FUZZ_TARGETS " != *" $t "* ]]; then continue; fi
  mkdir -p "$work/$t"
  flags=(-max_len=65536 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1)
  [ "$seconds" != 0 ] && flags+=(-max_total_time="$seconds")
  echo "fuzz: $t (${seconds}s)"
  if ! (cd "$work" && ASAN_OPTIONS=detect_leaks=0 "$exe" "${flags[@]}" "$@" "$work/$t" \
          > "$work/$t.log" 2>&1); then
    echo "fuzz: $t FAILED, see $work/$t.log"; tail -40 "$work/$t.log"; status=1
  fi
  grep -E "stat::(number_of_executed_units|average_exec_per_sec)" "$work/$t.log" | sed "s/^/fuzz: $t /" || true
done
exit $status

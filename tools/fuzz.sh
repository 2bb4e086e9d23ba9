#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (built by FTSIM_FUZZ=ON: the ASan + UBSan build-asan of
# tools/test.sh, or the fast UBSan-only -O2 build-fuzz of tools/fuzz_build.sh) on the committed
# corpus fuzz/corpus/<target>/ plus a working corpus made from the shipped files.
#   tools/fuzz.sh [build-dir] [seconds per target] [extra libFuzzer flags...]
# CI (tools/test.sh) runs a short smoke; a long run of fuzz/README.md is
#   FTSIM_FUZZ_MERGE=1 tools/fuzz.sh build-fuzz 0 -runs=10000000 -timeout=300
# FTSIM_FUZZ_TARGETS="fuzz_track fuzz_grid" runs only those targets (default: every fuzz_*).
# FTSIM_FUZZ_MERGE=1 merges what the run found into fuzz/corpus/<target>/ afterwards (libFuzzer
# -merge=1: only inputs that add coverage), minimised again and capped at
# FTSIM_FUZZ_CORPUS_CAP_KB (default 1024) per target, so that runs add up across machines:
# commit fuzz/corpus/ after a long run.
# Exits non-zero when a target finds a crash (its reproducer crash-*/timeout-*/oom-* is left in
# build-dir/fuzz-corpus/; after the fix it goes to tests/data/fuzz_regressions/<target>/, which
# ctest replays: FuzzRegressions.<target>).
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
seed fuzz_capi  # raw bytes: a call sequence (fuzz/fuzz_capi.cpp)
printf '\x00\x00\x02\x01\x00\x00\x01\x03\x01\x01\x00\x02\x04\x06' > "$work/fuzz_capi/steps.bin"
seed fuzz_calibration config/calibration/*.xml
seed fuzz_grid bathymetry/*.asc
seed fuzz_study config/studies/*.xml
seed fuzz_environment
printf '<environment><coeff name="depth" unit="m" value="25"/><coeff name="current_speed" unit="m/s" value="1"/></environment>' > "$work/fuzz_environment/uniform.xml"
printf '<environment><bathymetry type="canal" file="../../bathymetry/panama_canal_section.xml"/><coeff name="water_level" unit="m" value="0.5"/></environment>' > "$work/fuzz_environment/canal.xml"
printf 'ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\nNODATA_value -9999\n1 2 3\n4 -9999 6\n' > "$work/fuzz_grid/grid.asc"
# Study manifests on the light model-scale scenarios, every axis kind: a full execution takes
# 30-60 ms under ASan where the shipped studies (real waterway meshes and currents) take ~250 ms.
light='<coeff name="scenario" type="string" value="../scenarios/l7_track_straight_speed.xml"/>'
printf '<study name="light_axes">%s<coeff name="combine" type="string" value="product"/><coeff name="ukc_min" unit="%%" value="12.5"/><coeff name="bin" unit="m" value="10"/><axis kind="speed"><col name="value" unit="m/s"/><row>1.0</row><row>1.2</row></axis><axis kind="ukc"><col name="value" unit="%%"/><row>50</row><row>100</row></axis><axis kind="initial_offset"><col name="value" unit="m"/><row>0</row><row>0.5</row></axis></study>' "$light" > "$work/fuzz_study/light_axes.xml"
printf '<study name="light_zip">%s<coeff name="combine" type="string" value="zip"/><axis kind="departure"><coeff name="from" type="string" value="2024-05-23T00:00:00Z"/><coeff name="to" type="string" value="2024-05-23T00:20:00Z"/><coeff name="step" unit="min" value="10"/></axis><axis kind="water_level_offset"><col name="value" unit="m"/><row>0</row><row>0.1</row><row>0.2</row></axis><axis kind="coeff" field="COURSECONTROL_P"><col name="value" unit="-"/><row>1</row><row>2</row><row>3</row></axis></study>' "$light" > "$work/fuzz_study/light_zip.xml"
printf '<study name="light_files"><coeff name="scenario" type="string" value="../scenarios/l7_course_pid.xml"/><axis kind="autopilot"><col name="value" type="string"/><row>../autopilots/l7_course_pid.xml</row><row>../autopilots/l7_course_fuzzy.xml</row></axis><axis kind="ship"><col name="value" type="string"/><row>../ships/kvlcc2_mmg_l7</row><row>../ships/kvlcc2_l7</row></axis></study>' > "$work/fuzz_study/light_files.xml"
# -max_len per target: the largest shipped input of its kind with room to grow (a ship file with
# its tables is 60 kB; an autopilot, scenario or environment a few kB).
max_len() {
  case "$1" in
    fuzz_ship) echo 131072 ;;
    fuzz_grid|fuzz_track|fuzz_calibration) echo 32768 ;;
    fuzz_autopilot|fuzz_scenario|fuzz_study) echo 8192 ;;
    fuzz_environment) echo 4096 ;;
    *) echo 65536 ;;
  esac
}
cap_kb="${FTSIM_FUZZ_CORPUS_CAP_KB:-1024}"
status=0
for exe in "$build"/fuzz_*; do
  [ -x "$exe" ] || continue
  t="$(basename "$exe")"
  if [ -n "${FTSIM_FUZZ_TARGETS:-}" ] && [[ " $FTSIM_FUZZ_TARGETS " != *" $t "* ]]; then continue; fi
  mkdir -p "$work/$t"
  committed="$here/fuzz/corpus/$t"
  corpora=("$work/$t")  # new units are written to the first folder only
  [ -d "$committed" ] && corpora+=("$committed")
  len="$(max_len "$t")"
  flags=(-max_len="$len" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1)
  [ "$seconds" != 0 ] && flags+=(-max_total_time="$seconds")
  echo "fuzz: $t (${seconds}s, -max_len=$len, corpora ${corpora[*]})"
  if ! (cd "$work" && ASAN_OPTIONS=detect_leaks=0 "$exe" "${flags[@]}" "$@" "${corpora[@]}" \
          > "$work/$t.log" 2>&1); then
    echo "fuzz: $t FAILED, see $work/$t.log"; tail -40 "$work/$t.log"; status=1
  fi
  grep -E "stat::(number_of_executed_units|average_exec_per_sec)" "$work/$t.log" | sed "s/^/fuzz: $t /" || true
  if [ "${FTSIM_FUZZ_MERGE:-0}" = 1 ]; then
    # Merge into the committed corpus, then minimise it afresh and cap its size (largest first).
    mkdir -p "$committed"
    fresh="$(mktemp -d)"
    (cd "$work" && ASAN_OPTIONS=detect_leaks=0 "$exe" -merge=1 -max_len="$len" -timeout=60 \
       "$fresh" "$committed" "$work/$t" > "$work/$t.merge.log" 2>&1) || {
      echo "fuzz: $t merge FAILED, see $work/$t.merge.log"; status=1; rm -rf "$fresh"; continue; }
    rm -rf "$committed" && mkdir -p "$committed" && cp "$fresh"/* "$committed"/ 2>/dev/null || true
    rm -rf "$fresh"
    while [ "$(du -sk "$committed" | cut -f1)" -gt "$cap_kb" ]; do
      rm -f "$(ls -S "$committed"/* | head -1)"
    done
    echo "fuzz: $t corpus fuzz/corpus/$t: $(ls "$committed" | wc -l) units, $(du -sk "$committed" | cut -f1) kB"
  fi
done
exit $status

#!/usr/bin/env bash
# Run every scenario of config/scenarios with an ftsim binary into one folder per scenario, or
# compare two such folders byte for byte (trajectory.csv, events.csv, summary.json).
#   tools/run_all_scenarios.sh run BIN OUTDIR [SCENARIO...]   (default: all of config/scenarios)
#   tools/run_all_scenarios.sh compare DIR_A DIR_B
# Used to show that a refactoring of the run loop changes no result (issue 22, step 1).
set -u
cd "$(dirname "$0")/.."
case "${1:-}" in
  run)
    bin=$2 out=$3
    shift 3
    mkdir -p "$out"
    list=("$@")
    [ ${#list[@]} -eq 0 ] && list=(config/scenarios/*.xml)
    for sc in "${list[@]}"; do
      name=$(basename "$sc" .xml)
      start=$(date +%s.%N)
      "$bin" run "$sc" --out "$out/$name" >"$out/$name.log" 2>&1
      echo "$name rc=$? $(awk -v a="$(date +%s.%N)" -v b="$start" 'BEGIN { printf "%.2f", a - b }') s"
    done
    ;;
  compare)
    a=$2 b=$3 bad=0 n=0
    for d in "$a"/*/; do
      name=$(basename "$d")
      for f in trajectory.csv events.csv summary.json; do
        if [ -e "$a/$name/$f" ] || [ -e "$b/$name/$f" ]; then
          n=$((n + 1))
          cmp -s "$a/$name/$f" "$b/$name/$f" || { echo "DIFFERS: $name/$f"; bad=1; }
        fi
      done
    done
    echo "$n files compared"
    exit $bad
    ;;
  *)
    echo "usage: $0 run BIN OUTDIR [SCENARIO...] | compare DIR_A DIR_B" >&2
    exit 2
    ;;
esac

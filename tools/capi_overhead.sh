#!/usr/bin/env bash
# The C interface's overhead against the in-process loop, in instructions (callgrind, so the
# count does not depend on the machine's load): the equivalence test runs each scenario both
# ways; callgrind counts, in one run of it, the instructions inside Simulation::run (ftsim run's
# loop: the pilot, the dynamics, the rows) and, in another, inside ftsim_controller_step +
# ftsim_ship_step (the host loop through the interface: no rows are recorded there).
#   tools/capi_overhead.sh [BUILD_DIR] [GTEST_FILTER]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
filter=${2:-CApiEquivalence.FoldingLineInputListTrackControl}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() {  # count OUT PATTERN...
  local out=$1
  shift
  local opts=()
  for p in "$@"; do opts+=(--toggle-collect="$p"); done
  valgrind --tool=callgrind --collect-atstart=no "${opts[@]}" --callgrind-out-file="$out" \
    "$build/ftsim_capi_tests" --gtest_filter="$filter" >/dev/null 2>&1
  callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}
inproc=$(count "$tmp/in.out" 'ftsim::Simulation::run(*')
abi=$(count "$tmp/abi.out" 'ftsim_controller_step' 'ftsim_ship_step')
echo "$filter: in-process Simulation::run $inproc instructions, through the C interface" \
  "(controller + ship steps) $abi instructions: ratio $(awk -v a="$abi" -v b="$inproc" 'BEGIN { printf "%.4f", a / b }')"

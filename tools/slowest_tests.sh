#!/usr/bin/env bash
# The N slowest tests of a ctest run, from ctest's output (the lines
# "  3/197 Test   #5: Suite.Name .......   Passed   12.34 sec"): tools/slowest_tests.sh LOG [N].
set -euo pipefail
log="$1"
n="${2:-5}"
# The whole sorted list goes to awk, which prints the first n: `| head` would close the pipe early
# and sort's SIGPIPE (exit 141 under pipefail) would end tools/test.sh after a passing suite.
awk '/Test +#[0-9]+: / && / sec *$/ {
       name = $0; sub(/.*Test +#[0-9]+: /, "", name); sub(/ .*/, "", name)
       t = $(NF - 1); printf "%10.2f s  %s\n", t, name }' "$log" | sort -rn | awk -v n="$n" 'NR <= n'

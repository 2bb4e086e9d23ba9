#!/usr/bin/env bash
# Runs every shipped scenario (config/scenarios/*.xml) with an ftsim binary into OUT/<name>/, from
# the checkout's root with relative paths (so summary.json's paths do not depend on where the
# checkout is); then, given a second folder, compares the two byte for byte.
#   tools/shipped_outputs.sh BIN OUT              write OUT/<name>/ for every scenario
#   tools/shipped_outputs.sh --compare A B        "same" / "DIFFERS" per scenario; exit 1 on any
# Use: the outputs of two builds (before/after a change that must not change results).
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${1:-}" = "--compare" ]; then
  a="$2"; b="$3"; bad=0
  for d in "$a"/*/; do
    n=$(basename "$d")
    if diff -rq "$a/$n" "$b/$n" >/dev/null 2>&1; then echo "same     $n"; else echo "DIFFERS  $n"; bad=1; fi
  done
  exit $bad
fi
bin="$(realpath "$1")"; out="$(realpath -m "$2")"
mkdir -p "$out"
cd "$here"
for f in config/scenarios/*.xml; do
  n=$(basename "$f" .xml)
  rm -rf "$out/$n"
  "$bin" run "$f" --out "$out/$n" >/dev/null 2>"$out/$n.stderr"
  echo "$?" >"$out/$n.rc"
done

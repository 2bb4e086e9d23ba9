#!/usr/bin/env bash
# Whole-study timing: the Western Scheldt study (78 runs) on 1 and on 2 threads: wall time, CPU
# time (user + system), speed-up and peak memory (GNU time). Run it on a quiet machine: the
# speed-up is only meaningful when two cores are free (the load average is printed).
# usage: tools/bench_study.sh [MANIFEST] [SHARD]
# (SHARD, e.g. 1/6, times a deterministic subset when the full study is too long for the machine).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="$here/build/ftsim"
manifest="${1:-$here/config/studies/western_scheldt_tidal.xml}"
shard=(); [ -n "${2:-}" ] && shard=(--shard "$2")
[ -x "$bin" ] || { echo "bench_study: $bin not built" >&2; exit 1; }
[ -f "$manifest" ] || { echo "bench_study: no manifest $manifest" >&2; exit 1; }
# BENCH_STUDY_OUT=DIR keeps the two studies' outputs (DIR/j1, DIR/j2) for their results.
if [ -n "${BENCH_STUDY_OUT:-}" ]; then
  out="$BENCH_STUDY_OUT"; rm -rf "$out/j1" "$out/j2"; mkdir -p "$out"
else
  out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
fi
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for j in 1 2; do
  rc=0
  /usr/bin/time -f "%e %U %S %M" -o "$out/time_$j" "$bin" study "$manifest" \
    --out "$out/j$j" --jobs "$j" --quiet "${shard[@]}" >"$out/log_$j" 2>&1 || rc=$?
  # rc 4: some cases failed (still a timing); anything else: the study did not run.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 4 ]; then
    echo "bench_study: ftsim study exited $rc:" >&2; cat "$out/log_$j" >&2; exit 1
  fi
  # GNU time prefixes "Command exited with non-zero status N" when rc != 0: the numbers are last.
  read -r wall user sys rss < <(tail -n 1 "$out/time_$j")
  cases=$(grep -E "run, .* skipped, .* failed" "$out/log_$j" || true)
  echo "threads $j: wall ${wall} s, cpu $(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }') s, peak RSS $((rss / 1024)) MiB ($cases)"
  eval "wall_$j=$wall"
done
echo "speed-up (wall, 1 -> 2 threads): $(echo "scale=2; $wall_1 / $wall_2" | bc)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

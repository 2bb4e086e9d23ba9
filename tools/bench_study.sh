#!/usr/bin/env bash
# Whole-study timing: the Western Scheldt study (78 runs) on 1 and on 2 threads: wall time, CPU
# time, speed-up and peak memory (GNU time). usage: tools/bench_study.sh [MANIFEST] [SHARD]
# (SHARD, e.g. 1/6, times a deterministic subset when the full study is too long for the machine).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
manifest="${1:-$here/config/studies/western_scheldt_tidal.xml}"
shard=(); [ -n "${2:-}" ] && shard=(--shard "$2")
out="$(mktemp -d)"
for j in 1 2; do
  /usr/bin/time -f "%e %U %M" -o "$out/time_$j" "$here/build/ftsim" study "$manifest" \
    --out "$out/j$j" --jobs "$j" --quiet "${shard[@]}" >/dev/null || true
  read -r wall user rss < "$out/time_$j"
  echo "threads $j: wall ${wall} s, cpu ${user} s, peak RSS $((rss / 1024)) MiB"
  eval "wall_$j=$wall"
done
echo "speed-up (wall, 1 -> 2 threads): $(echo "scale=2; $wall_1 / $wall_2" | bc)"
echo "load average during the run: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$out"

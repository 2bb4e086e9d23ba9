#!/usr/bin/env bash
# Whole-run benchmarks of the ftsim CLI, printed as one table (issue 9).
#   tools/bench.sh [FTSIM...]        default: build/ftsim
# With several executables (e.g. a "before" build and build/ftsim) every case runs with each of
# them in the same session, so the columns compare under the same machine load. Times are CPU
# seconds of the ftsim process (user + sys, tools/cpu_time.py; best of $BENCH_REPEAT runs, default
# 3): on a shared machine they are far steadier than wall-clock times, which are shown too.
# "x real time" = sailed time / CPU time. Peak RSS of the process. Then the Google Benchmark
# programs (whole runs in-process, batch on 1 vs 2 threads, one RHS per model) of the last
# executable's build folder, if built.
#
#   tools/bench.sh --instructions [FTSIM...]
# Instead: instructions (valgrind callgrind, deterministic: the measure of issue 27) of each
# whole process, and per tick (summary.json's `ticks`), for the Panama transit, the default
# zigzag and the Western Scheldt transit shortened to $BENCH_WS_DURATION s (default 1000 s of
# its 10,700 s: callgrind runs ~50x slower than the program); then the start-up (issue 27 item
# 5): `ftsim --help` whole and the share of it spent by the dynamic loader (relocating the
# shared libraries, before main), and the unit of calibration's cost, one Q-Flex LNG +20/5
# zigzag at 8 kn in h/T 2.0 (the ship's loading is its start-up). BENCH_CASES=zigzag (a
# comma-separated subset of panama,zigzag,scheldt,lng,help) runs only those.
#
#   tools/bench.sh --ab OLD NEW [ROUNDS]
# Interleaved A/B of CPU time: each round runs the Panama transit and the default zigzag with
# OLD, then with NEW (ROUNDS, default 5); prints every round and the medians and NEW/OLD.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
if [ "${1:-}" = "--ab" ]; then
  old="$2" new="$3" rounds="${4:-5}"
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  abcases=(
    "panama|FTSIM run config/scenarios/panama_canal.xml --out OUT"
    "zigzag|FTSIM run config/scenarios/default.xml --out OUT"
  )
  for c in "${abcases[@]}"; do
    name="${c%%|*}"
    tpl="${c#*|}"
    : >"$tmp/a" && : >"$tmp/b"
    for r in $(seq "$rounds"); do
      for side in a b; do
        b="$old"; [ "$side" = b ] && b="$new"
        cmd="${tpl//FTSIM/$b}"
        cmd="${cmd//OUT/$tmp/out}"
        rm -rf "$tmp/out"
        # shellcheck disable=SC2086
        read -r cpu _ _ < <("$here/tools/cpu_time.py" $cmd)
        echo "$cpu" >>"$tmp/$side"
      done
      echo "$name round $r: old $(tail -1 "$tmp/a") s, new $(tail -1 "$tmp/b") s"
    done
    python3 - "$name" "$tmp/a" "$tmp/b" <<'PY'
import statistics, sys
a = [float(x) for x in open(sys.argv[2])]
b = [float(x) for x in open(sys.argv[3])]
ma, mb = statistics.median(a), statistics.median(b)
print(f"{sys.argv[1]}: median CPU old {ma:.4f} s, new {mb:.4f} s, new/old {mb / ma:.3f} "
      f"(min {min(b) / min(a):.3f}), {len(a)} rounds")
PY
  done
  exit 0
fi
if [ "${1:-}" = "--instructions" ]; then
  shift
  command -v valgrind >/dev/null || { echo "bench.sh: valgrind is not installed (tools/setup.sh)" >&2; exit 1; }
  bins=("$@")
  [ ${#bins[@]} -eq 0 ] && bins=("$here/build/ftsim")
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  ws="${BENCH_WS_DURATION:-1000}"
  want="${BENCH_CASES:-panama,zigzag,scheldt,lng,help}"
  icases=(
    "panama|panama transit|FTSIM run config/scenarios/panama_canal.xml --out OUT"
    "zigzag|default zigzag 20/20|FTSIM run config/scenarios/default.xml --out OUT"
    "scheldt|western scheldt ${ws} s|FTSIM run config/scenarios/western_scheldt_inbound.xml --duration ${ws} --out OUT"
    "lng|lng zigzag +20/5 8 kn (calib.)|FTSIM zigzag --ship config/ships/qflex_lng --speed-kn 8 --ukc 100 --rudder 20 --heading 5 --executes 4 --out OUT"
    "help|ftsim --help|FTSIM --help"
  )
  printf "%-28s | %-40s | %8s | %16s | %10s\n" "case" "ftsim" "ticks" "instructions" "per tick"
  for c in "${icases[@]}"; do
    key="${c%%|*}"
    rest="${c#*|}"
    name="${rest%%|*}"
    tpl="${rest#*|}"
    [[ ",$want," == *",$key,"* ]] || continue
    for b in "${bins[@]}"; do
      cmd="${tpl//FTSIM/$b}"
      cmd="${cmd//OUT/$tmp/out}"
      rm -rf "$tmp/out" "$tmp/cg.out"
      # shellcheck disable=SC2086
      valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" $cmd >/dev/null 2>"$tmp/err" || {
        echo "FAILED: $cmd" >&2
        tail -5 "$tmp/err" >&2
        exit 1
      }
      ir=$(sed -n 's/^==[0-9]*== Collected : \([0-9]*\)$/\1/p' "$tmp/err")
      if [ ! -f "$tmp/out/summary.json" ]; then
        # No run (--help): the loader's share instead of ticks (everything before main).
        dl=$(callgrind_annotate --inclusive=yes "$tmp/cg.out" 2>/dev/null |
          sed -n 's/^ *\([0-9,]*\) .*rtld.c:_dl_start .*/\1/p' | head -1 | tr -d ,)
        printf "%-28s | %-40s | %8s | %16s | %10s\n" "$name" "$b" "-" \
          "$(printf "%'d" "$ir" 2>/dev/null || echo "$ir")" \
          "$(awk -v d="${dl:-0}" -v i="$ir" 'BEGIN{printf "ld.so %.0f%%", 100 * d / i}')"
        continue
      fi
      ticks=$(python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['ticks'])")
      printf "%-28s | %-40s | %8s | %16s | %10s\n" "$name" "$b" "$ticks" \
        "$(printf "%'d" "$ir" 2>/dev/null || echo "$ir")" "$(awk -v i="$ir" -v t="$ticks" 'BEGIN{printf "%.0f", i / t}')"
    done
  done
  exit 0
fi
bins=("$@")
[ ${#bins[@]} -eq 0 ] && bins=("$here/build/ftsim")
repeat="${BENCH_REPEAT:-3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# name | command (FTSIM and OUT are substituted) [| runs, default $BENCH_REPEAT]
cases=(
  "help|FTSIM --help"
  "panama transit|FTSIM run config/scenarios/panama_canal.xml --out OUT"
  "default zigzag 20/20|FTSIM run config/scenarios/default.xml --out OUT"
  "L7 turn 400 s, dt 0.01, row/step|FTSIM turn --ship config/ships/kvlcc2_l7 --speed-kn 2.29 --rudder 35 --dt 0.01 --output-period 0.01 --duration 400 --end-heading 1e9 --out OUT"
  "1e6-row turn (50000 s, dt 0.05)|FTSIM turn --ship config/ships/kvlcc2 --speed-kn 15.5 --rudder 35 --dt 0.05 --output-period 0.05 --duration 50000 --end-heading 1e9 --out OUT|1"
)

# Best CPU time (s), its wall time and peak RSS (MB) of `repeat` runs; sailed time from the summary.
measure() {
  local cmd="$1" runs="$2" best="" wall="" rss="" sailed="-"
  for _ in $(seq "$runs"); do
    rm -rf "$tmp/out"
    # shellcheck disable=SC2086
    "$here/tools/cpu_time.py" $cmd >"$tmp/time" 2>"$tmp/err" || {
      echo "FAILED: $cmd" >&2
      cat "$tmp/err" >&2
      return 1
    }
    read -r cpu e m <"$tmp/time"
    if [ -z "$best" ] || awk -v a="$cpu" -v b="$best" 'BEGIN{exit !(a<b)}'; then
      best=$cpu wall=$e rss=$m
    fi
  done
  if [ -f "$tmp/out/summary.json" ]; then
    sailed=$(python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['sailed_time_s'])")
  fi
  echo "$best $wall $rss $sailed"
}

printf "%-36s" "case"
for b in "${bins[@]}"; do printf " | %-44s" "$(basename "$(dirname "$b")")/$(basename "$b")"; done
echo
printf "%-36s" ""
for _ in "${bins[@]}"; do printf " | %9s %8s %9s %14s" "cpu s" "wall s" "RSS MB" "x real time"; done
echo
for c in "${cases[@]}"; do
  name="${c%%|*}"
  tpl="${c#*|}"
  runs="$repeat"
  if [[ "$tpl" == *"|"* ]]; then
    runs="${tpl##*|}"
    tpl="${tpl%|*}"
  fi
  printf "%-36s" "$name"
  for b in "${bins[@]}"; do
    cmd="${tpl//FTSIM/$b}"
    cmd="${cmd//OUT/$tmp/out}"
    read -r cpu wall rss sailed < <(measure "$cmd" "$runs")
    rt="-"
    [ "$sailed" != "-" ] && rt=$(awk -v s="$sailed" -v c="$cpu" 'BEGIN{printf "%.0f", (c > 0 ? s / c : 0)}')
    printf " | %9s %8s %9s %14s" "$cpu" "$wall" "$rss" "$rt"
  done
  echo
done

# Micro and batch benchmarks of the last build (Google Benchmark), if present.
bdir="$(dirname "${bins[-1]}")"
for prog in bench_rhs bench_runs; do
  if [ -x "$bdir/$prog" ]; then
    echo
    echo "== $prog"
    "$bdir/$prog" --benchmark_repetitions=1 2>/dev/null | grep -v '^-\|^Run on\|^CPU Caches\|^  L[123]\|^Load Average\|^\*\*\*'
  fi
done

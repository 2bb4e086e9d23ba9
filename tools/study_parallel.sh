#!/usr/bin/env bash
# Run an ftsim study as N shards with GNU parallel (on one or several hosts), then merge.
# usage: tools/study_parallel.sh MANIFEST OUTDIR [SHARDS=4] [THREADS_PER_SHARD=1] [parallel options...]
# e.g. tools/study_parallel.sh config/studies/western_scheldt_tidal.xml runs/ws 8 2 -S host1,host2
# The joblog (OUTDIR/joblog) makes a rerun with the same command skip finished shards
# (--resume-failed reruns failed ones); each shard also resumes its finished cases.
set -euo pipefail
manifest="$1"; out="$2"; shards="${3:-4}"; threads="${4:-1}"; shift $(( $# < 4 ? $# : 4 ))
ftsim="${FTSIM:-$(cd "$(dirname "$0")/.." && pwd)/build/ftsim}"
mkdir -p "$out"
seq 1 "$shards" | parallel --joblog "$out/joblog" --resume-failed "$@" \
  "$ftsim" study "$manifest" --out "$out/shard_{}" --shard "{}/$shards" --jobs "$threads" --resume --quiet
dirs=(); for i in $(seq 1 "$shards"); do dirs+=("$out/shard_$i"); done
"$ftsim" study-merge "${dirs[@]}" --out "$out/merged"

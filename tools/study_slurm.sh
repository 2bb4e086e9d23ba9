#!/usr/bin/env bash
# Run an ftsim study as a Slurm job array (one shard per task) and merge when all are done.
# usage: tools/study_slurm.sh MANIFEST OUTDIR [SHARDS=8] [THREADS_PER_SHARD=4]
# Each task runs `ftsim study MANIFEST --out OUTDIR/shard_<i> --resume` (ftsim reads its shard from
# SLURM_ARRAY_TASK_ID/COUNT/MIN); the merge job (afterok) writes OUTDIR/merged. Re-submitting
# after a failure redoes only unfinished cases (--resume).
set -euo pipefail
manifest="$1"; out="$2"; shards="${3:-8}"; threads="${4:-4}"
ftsim="${FTSIM:-$(cd "$(dirname "$0")/.." && pwd)/build/ftsim}"
mkdir -p "$out"
array=$(sbatch --parsable --array=1-"$shards" --cpus-per-task="$threads" --job-name=ftsim-study \
  --output="$out/slurm_%A_%a.log" \
  --wrap="$ftsim study '$manifest' --out '$out/shard_'\$SLURM_ARRAY_TASK_ID --jobs $threads --resume --quiet")
dirs=$(for i in $(seq 1 "$shards"); do printf '%s ' "$out/shard_$i"; done)
sbatch --dependency=afterok:"$array" --job-name=ftsim-merge --output="$out/slurm_merge_%j.log" \
  --wrap="$ftsim study-merge $dirs --out '$out/merged'"
echo "submitted array $array ($shards shards) and its merge"

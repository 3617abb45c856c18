#!/usr/bin/env bash
# The merge after every shard of eval_shards.sbatch: submit.sh queues it with
# --dependency=afterok:<array job>, so it runs only when all shards succeeded.
#SBATCH --job-name=sl-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:10:00
#SBATCH --output=%x-%j.log
set -euo pipefail
: "${OUT:?set OUT (the folder holding shard_*.json)}"
SPATIALLIDAR=${SPATIALLIDAR:-spatiallidar}
shopt -s nullglob
reports=("$OUT"/shard_*.json)
(( ${#reports[@]} > 0 )) || { echo "no shard reports in $OUT" >&2; exit 1; }
"$SPATIALLIDAR" merge-reports --out "$OUT/merged.json" --md "$OUT/merged.md" "${reports[@]}"

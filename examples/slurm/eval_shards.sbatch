#!/usr/bin/env bash
# One `spatiallidar eval` shard per Slurm array task. Submit with submit.sh (which also queues
# the merge), or by hand:
#   sbatch --array=0-7 eval_shards.sbatch
# and set the run below through the environment (sbatch --export=ALL,DATAROOT=...,QA=...).
#SBATCH --job-name=sl-eval
#SBATCH --cpus-per-task=4
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail
: "${DATAROOT:?set DATAROOT (the dataset root every node can read)}"
: "${QA:?set QA (the qa.jsonl)}"
: "${OUT:?set OUT (a shared folder for the shard reports)}"
SPATIALLIDAR=${SPATIALLIDAR:-spatiallidar}
SPLIT=${SPLIT:-val}
# The array's size is the shard count: each task evaluates one contiguous block of scans.
i=${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-N)}
n=${SLURM_ARRAY_TASK_COUNT:?run as an array job (sbatch --array=0-N)}
mkdir -p "$OUT"
extra=()
[[ -n ${CHECKPOINT:-} ]] && extra+=(--checkpoint "$CHECKPOINT")
[[ -n ${TRACES:-} ]] && extra+=(--traces "$OUT/traces_$i.jsonl")
"$SPATIALLIDAR" eval --dataroot "$DATAROOT" --qa "$QA" --split "$SPLIT" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --quiet --shard "$i/$n" --out "$OUT/shard_$i.json" "${extra[@]}"

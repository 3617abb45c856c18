#!/usr/bin/env bash
# Queues an N-shard evaluation and its merge on a Slurm cluster:
#   DATAROOT=/data/nuscenes QA=/data/qa_val.jsonl OUT=/scratch/run1 ./submit.sh 8
# The merge job waits for the whole array (afterok), so a failed shard leaves no merged report.
set -euo pipefail
n=${1:?usage: submit.sh N_SHARDS   (with DATAROOT, QA, OUT [, CHECKPOINT, TRACES=1, SPLIT] set)}
here=$(cd "$(dirname "$0")" && pwd)
array=$(sbatch --parsable --export=ALL --array="0-$((n - 1))" "$here/eval_shards.sbatch")
array=${array%%;*}  # "jobid;cluster" on federated clusters
sbatch --parsable --export=ALL --dependency="afterok:$array" "$here/merge.sbatch"
echo "queued eval array $array ($n shards) and its merge"

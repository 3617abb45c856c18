#!/usr/bin/env bash
# The Slurm example on one machine: the same shard commands in sequence, then the merge.
#   examples/slurm/run_local.sh --shards 4 --out run1 -- --dataroot D --qa qa.jsonl [eval flags]
# Shard i writes run1/shard_i.json (as eval_shards.sbatch does); run1/merged.json and
# run1/merged.md are the unsharded run's report and tables.
set -euo pipefail
SPATIALLIDAR=${SPATIALLIDAR:-spatiallidar}
n="" out=""
while (($#)); do
  case $1 in
    --shards) n=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "run_local.sh: unknown argument '$1' (eval flags go after --)" >&2; exit 2 ;;
  esac
done
[[ $n =~ ^[0-9]+$ ]] && ((n >= 2)) || { echo "run_local.sh: --shards N (N >= 2) is required" >&2; exit 2; }
[[ -n $out ]] || { echo "run_local.sh: --out DIR is required" >&2; exit 2; }
mkdir -p "$out"
reports=()
for ((i = 0; i < n; i++)); do
  "$SPATIALLIDAR" eval "$@" --shard "$i/$n" --out "$out/shard_$i.json"
  reports+=("$out/shard_$i.json")
done
"$SPATIALLIDAR" merge-reports --out "$out/merged.json" --md "$out/merged.md" "${reports[@]}"

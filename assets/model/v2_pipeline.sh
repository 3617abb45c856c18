#!/bin/sh
# Continuations of the shipped prl_keype checkpoint, one per variant, on the same data and
# the same number of steps, run side by side on one thread each so that they share the
# machine equally (commands.md, "Model v2"). Run from the repository root:
#   assets/model/v2_pipeline.sh [BIN] [WORK]
# Environment (the values of each recorded run are in commands.md):
#   VARIANTS   the variants to train (default: the paper's prl_keype and this project's three)
#   STEPS      optimiser steps of each run (the total, also when resuming)
#   KEYFRAMES  train keyframes whose questions are used (every k-th of the 7600)
#   TIME_BUDGET  safety stop per run, seconds
#   INIT       the model every run starts from (default: the base model, from git)
#   CFG        the training config (default: assets/model/finetune_config.json)
#   TAG        appended to every run's stage and file names, so a second round of runs
#              (another INIT or CFG) sits beside the first in the same WORK (default: none)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done (its command
# and the sha256 of its outputs) and is skipped; an interrupted training stage resumes exactly
# from its own checkpoint when the script runs again.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slv2}
VARIANTS=${VARIANTS:-prl_keype prl_keype_offset prl_keype_hops prl_keype_hops_offset}
STEPS=${STEPS:-5400}
KEYFRAMES=${KEYFRAMES:-5000}
TIME_BUDGET=${TIME_BUDGET:-5400}
# The base prl_keype model (2026-12-16) that every run continues; it was the shipped checkpoint
# until this run replaced it, so it is taken from that commit unless INIT names a file.
INIT=${INIT:-$WORK/base_prl_keype.ckpt}
CFG=${CFG:-assets/model/finetune_config.json}
TAG=${TAG:-}
export OMP_WAIT_POLICY=PASSIVE
mkdir -p "$WORK/stages"
[ -f "$INIT" ] || git show c786309:assets/model/spatiallidar_lm.ckpt > "$INIT"

. "$(dirname "$0")/pipeline_lib.sh"
# A training run starts from INIT, or resumes from its own checkpoint when one is there.

# The base model's data, regenerated bit for bit (the hashes equal those in assets/model/stages/).
data_stages
stage "subset_$KEYFRAMES" "qa_train_$KEYFRAMES.jsonl" \
  python3 assets/model/subset_qa.py "$WORK/qa_dense.jsonl" "$WORK/qa.jsonl" "$KEYFRAMES" "$WORK/qa_train_$KEYFRAMES.jsonl"

run() {  # run VARIANT
  # shellcheck disable=SC2046
  stage "train_$1$TAG" "$1$TAG.ckpt" \
    "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_train_$KEYFRAMES.jsonl" --variant "$1" --config "$CFG" \
    --out "$WORK/$1$TAG.ckpt" --export "$WORK/$1$TAG.export.ckpt" --max-steps "$STEPS" --epochs 1000 --threads 1 \
    --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" --log "$WORK/train_$1$TAG.log" --quiet \
    $(start_flag "$WORK/$1$TAG.ckpt" "$INIT")
}
pids=""
for v in $VARIANTS; do
  run "$v" > "$WORK/run_$v$TAG.out" 2>&1 &
  pids="$pids $!"
done
for p in $pids; do wait "$p"; done

for v in $VARIANTS; do
  stage "eval_$v$TAG" "eval_val_$v$TAG.json" \
    "$BIN" eval --checkpoint "$WORK/$v$TAG.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
    --out "$WORK/eval_val_$v$TAG.json" --md "$WORK/eval_val_$v$TAG.md" --traces "$WORK/traces_val_$v$TAG.jsonl"
done

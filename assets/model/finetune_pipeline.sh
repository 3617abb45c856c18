#!/bin/sh
# The offset experiment (commands.md, "Leaving the hull"): two continuations of the shipped
# prl_keype checkpoint on the same data, the same steps and one thread each, run side by side
# so that they share the machine equally:
#   A  prl_keype         -- the control: the paper's variant, trained longer;
#   B  prl_keype_offset  -- the same, plus the learned bounded offset (zero at the start).
# Run from the repository root:
#   assets/model/finetune_pipeline.sh [BIN] [WORK]
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done and is skipped;
# an interrupted training stage resumes exactly from its own checkpoint when run again.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slfinetune}
STEPS=${STEPS:-2400}              # optimiser steps of each run (the total, also when resuming)
TIME_BUDGET=${TIME_BUDGET:-4500}  # safety stop per run, seconds
KEYFRAMES=${KEYFRAMES:-2400}      # train keyframes whose questions are used (every k-th of 7600)
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
CFG=assets/model/finetune_config.json
export OMP_WAIT_POLICY=PASSIVE
mkdir -p "$WORK/stages"

stage() {
  name=$1; outputs=$2; shift 2
  if [ -f "$WORK/stages/$name.done" ]; then echo "== $name: done before, skipped"; return 0; fi
  echo "== $name: $*"
  "$@"
  { echo "$*"; (cd "$WORK" && sha256sum $outputs); } > "$WORK/stages/$name.tmp"
  mv "$WORK/stages/$name.tmp" "$WORK/stages/$name.done"
}
# A training run starts from INIT, or resumes from its own checkpoint when one is there.
start_flag() { [ -f "$1" ] && echo "--resume $1" || echo "--init $INIT"; }

# The data of the shipped checkpoint, regenerated bit for bit (compare the hashes with
# assets/model/stages/).
stage sim "sim/v1.0-sim/sample.json" \
  "$BIN" sim --out "$WORK/sim" --scenes 1000 --frames 8 --seed 11 --val-fraction 0.05 --quiet --force
stage qa "qa.jsonl" \
  "$BIN" qa --dataroot "$WORK/sim" --out "$WORK/qa.jsonl" --seed 11 --jobs 2 --stats "$WORK/qa_stats.md"
stage qa_dense "qa_dense.jsonl" \
  "$BIN" qa --dataroot "$WORK/sim" --out "$WORK/qa_dense.jsonl" --seed 11 --jobs 2 --localization 3 \
  --object-identification 2 --object-identification-prob 1.0 --single-step 4 --multi-step 4 --maneuver 3 \
  --stats "$WORK/qa_dense_stats.md"
# The train records of KEYFRAMES train keyframes (each run caches their point tokens first).
stage subset "qa_finetune.jsonl" \
  python3 assets/model/subset_qa.py "$WORK/qa_dense.jsonl" "$WORK/qa.jsonl" "$KEYFRAMES" "$WORK/qa_finetune.jsonl"

run() {  # run VARIANT
  # shellcheck disable=SC2046
  stage "train_$1" "$1.ckpt" \
    "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_finetune.jsonl" --variant "$1" --config "$CFG" \
    --out "$WORK/$1.ckpt" --export "$WORK/$1.export.ckpt" --max-steps "$STEPS" --epochs 1000 --threads 1 \
    --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" --log "$WORK/train_$1.log" --quiet \
    $(start_flag "$WORK/$1.ckpt")
}
run prl_keype > "$WORK/run_prl_keype.out" 2>&1 &
a=$!
run prl_keype_offset > "$WORK/run_prl_keype_offset.out" 2>&1 &
b=$!
wait $a; wait $b

for v in prl_keype prl_keype_offset; do
  stage "eval_$v" "eval_val_$v.json" \
    "$BIN" eval --checkpoint "$WORK/$v.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
    --out "$WORK/eval_val_$v.json" --md "$WORK/eval_val_$v.md" --traces "$WORK/traces_val_$v.jsonl"
done

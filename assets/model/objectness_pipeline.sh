#!/bin/sh
# The objectness seed gate (commands.md, "Objectness seed gate"): the shipped default continued
# with NetConfig::seed_objectness on, so that its retrieval trains on the gated proposals. Run
# from the repository root:
#   assets/model/objectness_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT         the model the stage continues (default: assets/model/spatiallidar_lm.ckpt)
#   STEPS        LM optimiser steps (the total, also when resuming); TIME_BUDGET its safety stop (s)
#   REAL         a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done (its command
# and the sha256 of its outputs) and is skipped; an interrupted training stage resumes exactly
# from its own checkpoint when the script runs again.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slobjectness}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
STEPS=${STEPS:-6000}
TIME_BUDGET=${TIME_BUDGET:-3300}
REAL=${REAL:-}
CFG=assets/model/objectness_config.json
. "$(dirname "$0")/pipeline_lib.sh"
start_work objectness_init.ckpt

data_stages
# Every dense train question, on the initial model's own encoder (its tokens are cached).
# shellcheck disable=SC2046
stage train_objectness "objectness.ckpt" \
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype_hops_offset --config "$CFG" \
  --out "$WORK/objectness.ckpt" --export "$WORK/objectness.export.ckpt" \
  --max-steps "$STEPS" --epochs 1000 --threads 2 --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" \
  --log "$WORK/train_objectness.log" --quiet $(start_flag "$WORK/objectness.ckpt" "$WORK/objectness_init.ckpt")
stage eval_objectness "eval_val_objectness.json" \
  "$BIN" eval --checkpoint "$WORK/objectness.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
  --out "$WORK/eval_val_objectness.json" --md "$WORK/eval_val_objectness.md" --traces "$WORK/traces_val_objectness.jsonl"
# The control: the same 6000 steps from the same model without the objectness gate
# (transfer_config.json, the initial model's own config), so that the comparison separates the
# gate from the extra steps.
# shellcheck disable=SC2046
stage train_objectness_control "objectness_control.ckpt" \
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype_hops_offset \
  --config assets/model/transfer_config.json --out "$WORK/objectness_control.ckpt" \
  --export "$WORK/objectness_control.export.ckpt" --max-steps "$STEPS" --epochs 1000 --threads 2 --save-every 200 \
  --log-every 20 --time-budget "$TIME_BUDGET" --log "$WORK/train_objectness_control.log" --quiet \
  $(start_flag "$WORK/objectness_control.ckpt" "$WORK/objectness_init.ckpt")
stage eval_objectness_control "eval_val_objectness_control.json" \
  "$BIN" eval --checkpoint "$WORK/objectness_control.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" \
  --split val --out "$WORK/eval_val_objectness_control.json" --md "$WORK/eval_val_objectness_control.md"
# The initial model with the gate switched on and nothing trained: what the gate alone does.
stage eval_gate_only "eval_val_gate_only.json" \
  "$BIN" eval --checkpoint "$WORK/objectness_init.ckpt" --seed-objectness on --dataroot "$WORK/sim" \
  --qa "$WORK/qa.jsonl" --split val --out "$WORK/eval_val_gate_only.json" --md "$WORK/eval_val_gate_only.md"
if [ -n "$REAL" ]; then
  for m in objectness_init objectness.export objectness_control.export; do
    "$BIN" eval --checkpoint "$WORK/$m.ckpt" --dataroot "$REAL" --qa "$REAL/qa_all_valid.jsonl" --split all \
      --out "$WORK/real_$m.json" --md "$WORK/real_$m.md" --traces "$WORK/real_traces_$m.jsonl"
  done
  "$BIN" eval --checkpoint "$WORK/objectness_init.ckpt" --seed-objectness on --dataroot "$REAL" \
    --qa "$REAL/qa_all_valid.jsonl" --split all --out "$WORK/real_gate_only.json" --md "$WORK/real_gate_only.md" \
    --traces "$WORK/real_traces_gate_only.jsonl"
fi

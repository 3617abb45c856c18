#!/bin/sh
# Real-street transfer (commands.md, "Height above the ground"): the encoder pretrained again with
# each point's height above the local ground as its height input, then the shipped default
# model continued on the new encoder's tokens. Run from
# the repository root:
#   assets/model/transfer_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT         the model the LM stage continues (default: assets/model/spatiallidar_lm.ckpt)
#   STEPS        LM optimiser steps (the total, also when resuming); TIME_BUDGET its safety stop (s)
#   REAL         a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done (its command
# and the sha256 of its outputs) and is skipped; an interrupted training stage resumes exactly
# from its own checkpoint when the script runs again.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/sltransfer}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
STEPS=${STEPS:-6000}
TIME_BUDGET=${TIME_BUDGET:-3300}
REAL=${REAL:-}
CFG=assets/model/transfer_config.json
. "$(dirname "$0")/pipeline_lib.sh"
start_work init.ckpt

data_stages
# One epoch of the 7600 train keyframes, with each point's height above the ground of its cell
# as the height input (ground_config.json = config.json + height_above_ground).
stage pretrain_ground "encoder_ground.ckpt" \
  "$BIN" pretrain-encoder --dataroot "$WORK/sim" --config assets/model/ground_config.json \
  --out "$WORK/encoder_ground.ckpt" --epochs 1 --lr 2e-3 --threads 1 --log "$WORK/pretrain_ground.log"
# The shipped default's LM, projector and heads on the new encoder's tokens (every dense train
# question; --encoder replaces the initial model's encoder).
# shellcheck disable=SC2046
stage train_transfer "transfer.ckpt" \
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype_hops_offset --config "$CFG" \
  --encoder "$WORK/encoder_ground.ckpt" --out "$WORK/transfer.ckpt" --export "$WORK/transfer.export.ckpt" \
  --max-steps "$STEPS" --epochs 1000 --threads 2 --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" \
  --log "$WORK/train_transfer.log" --quiet $(start_flag "$WORK/transfer.ckpt" "$WORK/init.ckpt")
stage eval_transfer "eval_val_transfer.json" \
  "$BIN" eval --checkpoint "$WORK/transfer.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
  --out "$WORK/eval_val_transfer.json" --md "$WORK/eval_val_transfer.md" --traces "$WORK/traces_val_transfer.jsonl"
# The control: the same continuation on the initial model's own encoder (sensor-frame z), so
# that the comparison separates the new encoder from the extra steps.
# shellcheck disable=SC2046
stage train_control "control.ckpt" \
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype_hops_offset \
  --config assets/model/transfer_control_config.json --out "$WORK/control.ckpt" --export "$WORK/control.export.ckpt" \
  --max-steps "$STEPS" --epochs 1000 --threads 2 --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" \
  --log "$WORK/train_control.log" --quiet $(start_flag "$WORK/control.ckpt" "$WORK/init.ckpt")
stage eval_control "eval_val_control.json" \
  "$BIN" eval --checkpoint "$WORK/control.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
  --out "$WORK/eval_val_control.json" --md "$WORK/eval_val_control.md" --traces "$WORK/traces_val_control.jsonl"
if [ -n "$REAL" ]; then
  for m in init transfer.export control.export; do
    "$BIN" eval --checkpoint "$WORK/$m.ckpt" --dataroot "$REAL" --qa "$REAL/qa_all_valid.jsonl" --split all \
      --out "$WORK/real_$m.json" --md "$WORK/real_$m.md" --traces "$WORK/real_traces_$m.jsonl"
  done
fi

#!/bin/sh
# Two more epochs for the barriers (commands.md, "Two more epochs on the barrier world"): the
# encoder of the concrete-barrier run pretrained two more epochs on the same world, then the
# shipped default continued on it with the gate it ships with (barrier_config.json, 0.8).
# Run from the repository root:
#   assets/model/barrier2_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT          the model the LM stage continues (default: assets/model/spatiallidar_lm.ckpt);
#                 its encoder is replaced by the new one
#   ENCODER_INIT  the encoder the pretraining continues (barrier_pipeline.sh's
#                 WORK/encoder_barrier.ckpt)
#   STEPS         LM optimiser steps (the total, also when resuming)
#   TIME_BUDGET   the LM stage's safety stop (s)
#   THREADS       threads per stage (default 2)
#   REAL          a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# The data are barrier_pipeline.sh's (the same commands and, with a binary of 75de7b9, the same
# bytes). Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done and is
# skipped; an interrupted LM stage resumes exactly from its own checkpoint.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slbarrier2}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
ENCODER_INIT=${ENCODER_INIT:?the encoder to continue (barrier_pipeline.sh WORK/encoder_barrier.ckpt)}
STEPS=${STEPS:-4000}
TIME_BUDGET=${TIME_BUDGET:-1500}
REAL=${REAL:-}
AUG=dropout=0.2,jitter=0.04,scale=0.6:1.6,offset=6,thin=0.5:10  # encoder_pipeline.sh's
. "$(dirname "$0")/pipeline_lib.sh"
start_work barrier2_init.ckpt
[ -f "$WORK/encoder_init.ckpt" ] || cp "$ENCODER_INIT" "$WORK/encoder_init.ckpt"

data_stages
stage pretrain_barrier2 "encoder_barrier2.ckpt" \
  "$BIN" pretrain-encoder --dataroot "$WORK/sim" --config assets/model/depth2_fgw2_encoder_config.json \
  --out "$WORK/encoder_barrier2.ckpt" --init "$WORK/encoder_init.ckpt" --epochs 2 \
  --lr 1e-3 --threads "${THREADS:-2}" --augment "$AUG" --quiet
lm_stage barrier2 assets/model/barrier_config.json "$WORK/barrier2_init.ckpt" --encoder "$WORK/encoder_barrier2.ckpt"
eval_stage barrier2

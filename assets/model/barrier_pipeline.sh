#!/bin/sh
# The world with dark concrete barriers (commands.md, "Concrete barriers"): the street world
# regenerated with barriers calibrated on the real keyframe, the shipped encoder pretrained on it
# for part of an epoch with the QA classes weighted 2 (depth2_fgw2_encoder_config.json), then the
# shipped default continued on it.
# Run from the repository root:
#   assets/model/barrier_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT          the model the LM stage continues (default: assets/model/spatiallidar_lm.ckpt);
#                 its encoder is replaced by the new one
#   ENCODER_INIT  the encoder the pretraining continues (the shipped model's: encoder_pipeline.sh's
#                 WORK/encoder_depth2_aug.ckpt)
#   ENC_EPOCHS    pretraining epochs (default 1)
#   ENC_STEPS     pretraining steps (one keyframe each; default 3800; empty: the whole epochs)
#   LM_CONFIG     the LM stage's config (default depth2_class_config.json)
#   NAME          the run's name in WORK's file and stage names (default barrier)
#   STEPS         LM optimiser steps (the total, also when resuming)
#   TIME_BUDGET   the LM stage's safety stop (s)
#   THREADS       threads per stage (default 2)
#   REAL          a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done and is skipped;
# an interrupted LM stage resumes exactly from its own checkpoint.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slbarrier}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
ENCODER_INIT=${ENCODER_INIT:?the encoder to continue (encoder_pipeline.sh WORK/encoder_depth2_aug.ckpt)}
ENC_EPOCHS=${ENC_EPOCHS:-1}
ENC_STEPS=${ENC_STEPS-3800}
LM_CONFIG=${LM_CONFIG:-assets/model/depth2_class_config.json}
NAME=${NAME:-barrier}
STEPS=${STEPS:-4000}
TIME_BUDGET=${TIME_BUDGET:-1500}
REAL=${REAL:-}
AUG=dropout=0.2,jitter=0.04,scale=0.6:1.6,offset=6,thin=0.5:10  # encoder_pipeline.sh's
. "$(dirname "$0")/pipeline_lib.sh"
start_work "${NAME}_init.ckpt"
[ -f "$WORK/encoder_init.ckpt" ] || cp "$ENCODER_INIT" "$WORK/encoder_init.ckpt"

data_stages
# shellcheck disable=SC2086
stage "pretrain_$NAME" "encoder_$NAME.ckpt" \
  "$BIN" pretrain-encoder --dataroot "$WORK/sim" --config assets/model/depth2_fgw2_encoder_config.json \
  --out "$WORK/encoder_$NAME.ckpt" --init "$WORK/encoder_init.ckpt" --epochs "$ENC_EPOCHS" ${ENC_STEPS:+--max-steps $ENC_STEPS} \
  --lr 1e-3 --threads "${THREADS:-2}" --augment "$AUG" --quiet
lm_stage "$NAME" "$LM_CONFIG" "$WORK/${NAME}_init.ckpt" --encoder "$WORK/encoder_$NAME.ckpt"
eval_stage "$NAME"
# The model before on this world's val split: the comparison the issue asks for.
stage eval_before "eval_val_before.json" \
  "$BIN" eval --checkpoint "$WORK/${NAME}_init.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
  --out "$WORK/eval_val_before.json" --md "$WORK/eval_val_before.md"

#!/bin/sh
# A deeper encoder, and point augmentation in its pretraining (commands.md, "A deeper
# encoder"): the encoder pretrained again with two blocks per stage (depth2), or with two blocks
# and augmented points (depth2_aug); then the shipped default continued on it with class evidence.
# Run from the repository root:
#   assets/model/encoder_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT         the model the LM stage continues (default: assets/model/spatiallidar_lm.ckpt);
#                its encoder is replaced by the new one
#   STEPS        LM optimiser steps of each arm (the total, also when resuming)
#   TIME_BUDGET  each arm's safety stop (s)
#   ARM          depth2 | depth2_aug | both (default both, one after the other); two processes
#                with ARM=depth2 and ARM=depth2_aug and THREADS=1 run the arms side by side
#   THREADS      threads per stage (default 2)
#   REAL         a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done (its command
# and the sha256 of its outputs) and is skipped; an interrupted LM stage resumes exactly from
# its own checkpoint when the script runs again (an interrupted pretraining starts again).
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slencoder}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
STEPS=${STEPS:-7000}
TIME_BUDGET=${TIME_BUDGET:-4800}
ARM=${ARM:-both}
REAL=${REAL:-}
# Stronger than train --augment's defaults: the real scan is the domain to reach.
AUG=dropout=0.2,jitter=0.04,scale=0.6:1.6,offset=6,thin=0.5:10
. "$(dirname "$0")/pipeline_lib.sh"
# WORK/encoder_init.ckpt: the model both LM stages start from (INIT), before its encoder is replaced.
start_work encoder_init.ckpt

# pretrain NAME [FLAGS...]: one epoch of the train keyframes' lidarseg labels -> WORK/encoder_NAME.ckpt
pretrain() {
  n=$1; shift
  stage "pretrain_$n" "encoder_$n.ckpt" \
    "$BIN" pretrain-encoder --dataroot "$WORK/sim" --config assets/model/depth2_encoder_config.json \
    --out "$WORK/encoder_$n.ckpt" --epochs 1 --lr 2e-3 --threads "${THREADS:-2}" --quiet "$@"
}

data_stages
for arm in depth2 depth2_aug; do
  if [ "$ARM" = "$arm" ] || [ "$ARM" = both ]; then
    if [ "$arm" = depth2_aug ]; then pretrain "$arm" --augment "$AUG"; else pretrain "$arm"; fi
    # depth2_class_config.json = class_config.json (the shipped model's) with enc_depths [2, 2].
    lm_stage "$arm" assets/model/depth2_class_config.json "$WORK/encoder_init.ckpt" --encoder "$WORK/encoder_$arm.ckpt"
    eval_stage "$arm"
  fi
done

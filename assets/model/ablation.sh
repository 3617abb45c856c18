#!/bin/sh
# Ablation of the four variants (docs/model.md) with one equal budget: the same
# pretrained encoder and config, the same training subset (subset_qa.py: the train records of
# 1200 keyframes of the dense training QA file), STEPS optimiser steps of 4 scans each on one
# thread, then eval on every val record of the evaluation QA file. The variants run one after
# the other (the shipped run: beside the main training run, which had the other core).
# usage: assets/model/ablation.sh BIN WORK [STEPS]
#   WORK holds sim/, qa_ablation.jsonl, encoder.ckpt, config.json
set -eu
BIN=$1
WORK=$2
STEPS=${3:-500}
export OMP_WAIT_POLICY=PASSIVE
run() {
  V=$1
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_ablation.jsonl" --variant "$V" --config "$WORK/config.json" \
    --encoder "$WORK/encoder.ckpt" --out "$WORK/abl_$V.ckpt" --epochs 100 --max-steps "$STEPS" --threads 1 \
    --save-every 100000 --log-every 20 --log "$WORK/abl_$V.log" --quiet
  "$BIN" eval --checkpoint "$WORK/abl_$V.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa_ablation.jsonl" --split val \
    --threads 1 --out "$WORK/abl_$V.json" --md "$WORK/abl_$V.md" --quiet
}
for V in language_ce smooth_l1 prl prl_keype; do run "$V"; done

#!/bin/sh
# The commands that produced assets/model/spatiallidar_lm.ckpt (commands.md has the timings and
# what each step reached), as stages that can each be interrupted and run again. Run from the
# repository root:
#   assets/model/train_pipeline.sh [BIN] [WORK]
# A finished stage leaves WORK/stages/<name>.done (its command and the sha256 of its outputs)
# and is skipped next time. An interrupted `train` (Ctrl-C, SIGTERM, the session ending)
# saves its checkpoint; running the script again resumes it exactly where it stopped. The
# data stages are deterministic in their seeds: regenerating them gives the same bytes, which
# the recorded hashes show.
# OMP_WAIT_POLICY=PASSIVE: on a loaded 2-core machine spinning OpenMP threads cost more than
# they give (measured: ~10x slower steps without it while 6 compiles ran).
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slrun}
# The LM's epochs and its safety stop in seconds (environment; the shipped runs' values are in
# commands.md).
EPOCHS=${EPOCHS:-7}
TIME_BUDGET=${TIME_BUDGET:-6600}
CFG=assets/model/config.json
export OMP_WAIT_POLICY=PASSIVE
mkdir -p "$WORK/stages"
cp "$CFG" "$WORK/config.json"

. "$(dirname "$0")/pipeline_lib.sh"
# The LM stage resumes from its own checkpoint when one is there.
resume_flag() { [ -f "$1" ] && echo "--resume $1" || true; }

data_stages
stage pretrain "encoder.ckpt" \
  "$BIN" pretrain-encoder --dataroot "$WORK/sim" --config "$CFG" --out "$WORK/encoder.ckpt" --epochs 1 \
  --max-steps 2560 --lr 2e-3 --threads 2 --log "$WORK/pretrain.log"
# EPOCHS epochs of 1900 steps; --time-budget is only a safety stop.
# shellcheck disable=SC2046
stage train "spatiallidar_lm.ckpt" \
  "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype --config "$CFG" \
  --encoder "$WORK/encoder.ckpt" --out "$WORK/prl_keype.ckpt" --export "$WORK/spatiallidar_lm.ckpt" \
  --epochs "$EPOCHS" --threads 2 --save-every 500 --log-every 20 --time-budget "$TIME_BUDGET" --log "$WORK/train.log" \
  $(resume_flag "$WORK/prl_keype.ckpt")
stage eval "eval_val.json" \
  "$BIN" eval --checkpoint "$WORK/spatiallidar_lm.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
  --out "$WORK/eval_val.json" --md "$WORK/eval_val.md" --traces "$WORK/traces_val.jsonl"
# The PRL ceiling with raw points instead of tokens (needs numpy).
stage raw_ceiling "raw_point_ceiling.md" \
  sh -c "python3 assets/model/raw_point_ceiling.py '$WORK/sim' '$WORK/qa.jsonl' > '$WORK/raw_point_ceiling.md'"

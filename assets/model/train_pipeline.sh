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

# stage NAME "OUTPUTS" CMD...: runs CMD unless NAME is done; records the hashes of OUTPUTS.
stage() {
  name=$1; outputs=$2; shift 2
  if [ -f "$WORK/stages/$name.done" ]; then echo "== $name: done before, skipped"; return 0; fi
  echo "== $name: $*"
  "$@"
  { echo "$*"; (cd "$WORK" && sha256sum $outputs); } > "$WORK/stages/$name.tmp"
  mv "$WORK/stages/$name.tmp" "$WORK/stages/$name.done"
}
# The LM stage resumes from its own checkpoint when one is there.
resume_flag() { [ -f "$1" ] && echo "--resume $1" || true; }

# 1000 scenes x 8 keyframes: 7600 train keyframes (950 scenes), 400 val keyframes (50 scenes).
stage sim "sim/v1.0-sim/sample.json" \
  "$BIN" sim --out "$WORK/sim" --scenes 1000 --frames 8 --seed 11 --val-fraction 0.05 --quiet --force
# Evaluation QA: the generator's default caps per keyframe.
stage qa "qa.jsonl" \
  "$BIN" qa --dataroot "$WORK/sim" --out "$WORK/qa.jsonl" --seed 11 --jobs 2 --stats "$WORK/qa_stats.md"
# Training QA: the same rules with higher caps, so every encoded scan carries ~15 questions
# (the prefix is shared, so more questions per scan are nearly free). Only its train split is used.
stage qa_dense "qa_dense.jsonl" \
  "$BIN" qa --dataroot "$WORK/sim" --out "$WORK/qa_dense.jsonl" --seed 11 --jobs 2 --localization 3 \
  --object-identification 2 --object-identification-prob 1.0 --single-step 4 --multi-step 4 --maneuver 3 \
  --stats "$WORK/qa_dense_stats.md"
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

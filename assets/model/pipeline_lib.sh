# Sourced by the pipeline scripts (train_pipeline.sh, v2_pipeline.sh and the continuations of
# the shipped model): the stage runner and the stages they share. Each expects BIN (the
# spatiallidar program) and WORK (the work folder) to be set.

# stage NAME "OUTPUTS" CMD...: runs CMD unless NAME is done; records the hashes of OUTPUTS.
# A finished stage leaves WORK/stages/<name>.done (its command and the sha256 of its outputs).
stage() {
  name=$1; outputs=$2; shift 2
  if [ -f "$WORK/stages/$name.done" ]; then echo "== $name: done before, skipped"; return 0; fi
  echo "== $name: $*"
  "$@"
  { echo "$*"; (cd "$WORK" && sha256sum $outputs); } > "$WORK/stages/$name.tmp"
  mv "$WORK/stages/$name.tmp" "$WORK/stages/$name.done"
}

# start_work NAME: what a continuation script does before its stages: threads that sleep when
# idle, WORK/stages, and INIT copied once to WORK/NAME (the model its LM stages start from).
start_work() {
  export OMP_WAIT_POLICY=PASSIVE
  mkdir -p "$WORK/stages"
  [ -f "$WORK/$1" ] || cp "$INIT" "$WORK/$1"
}

# start_flag CKPT INIT: "--resume CKPT" when a run left CKPT (it continues exactly), else
# "--init INIT" (the model a training stage starts from).
start_flag() { [ -f "$1" ] && echo "--resume $1" || echo "--init $2"; }

# The street-world data of the shipped models, deterministic in its seeds: a binary of 75de7b9
# (concrete barriers) gives the bytes that assets/model/barrier/stages/ records, and the world
# before, recorded in assets/model/stages/, needs a binary of an earlier commit. Later commits
# calibrate the pedestrians' intensity (docs/realism.md) and make other bytes.
data_stages() {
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
}

# lm_stage NAME CONFIG INIT [TRAIN FLAGS...]: continues INIT for STEPS optimiser steps (the
# total, also when resuming) on every dense train question with CONFIG, variant
# prl_keype_hops_offset, THREADS threads (default 2) and TIME_BUDGET (s) as its safety stop;
# writes WORK/NAME.ckpt (the resumable state), WORK/NAME.export.ckpt (weights only) and
# WORK/train_NAME.log. An interrupted run resumes exactly from WORK/NAME.ckpt.
lm_stage() {
  n=$1; cfg=$2; init=$3; shift 3
  # shellcheck disable=SC2046
  stage "train_$n" "$n.ckpt" \
    "$BIN" train --dataroot "$WORK/sim" --qa "$WORK/qa_dense.jsonl" --variant prl_keype_hops_offset --config "$cfg" \
    --out "$WORK/$n.ckpt" --export "$WORK/$n.export.ckpt" --max-steps "$STEPS" --epochs 1000 \
    --threads "${THREADS:-2}" --save-every 200 --log-every 20 --time-budget "$TIME_BUDGET" \
    --log "$WORK/train_$n.log" --quiet $(start_flag "$WORK/$n.ckpt" "$init") "$@"
}

# eval_stage NAME: the val split of the evaluation QA for WORK/NAME.export.ckpt, with traces;
# then, when REAL names a real nuScenes dataroot with qa_all_valid.jsonl, the same model on it.
eval_stage() {
  n=$1
  stage "eval_$n" "eval_val_$n.json" \
    "$BIN" eval --checkpoint "$WORK/$n.export.ckpt" --dataroot "$WORK/sim" --qa "$WORK/qa.jsonl" --split val \
    --out "$WORK/eval_val_$n.json" --md "$WORK/eval_val_$n.md" --traces "$WORK/traces_val_$n.jsonl"
  if [ -n "${REAL:-}" ]; then
    "$BIN" eval --checkpoint "$WORK/$n.export.ckpt" --dataroot "$REAL" --qa "$REAL/qa_all_valid.jsonl" --split all \
      --out "$WORK/real_$n.json" --md "$WORK/real_$n.md" --traces "$WORK/real_traces_$n.jsonl"
  fi
}

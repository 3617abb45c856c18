# Sourced by train_pipeline.sh and v2_pipeline.sh: the stage runner and the data stages they
# share. Both expect BIN (the spatiallidar program) and WORK (the work folder) to be set.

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

# start_flag CKPT INIT: "--resume CKPT" when a run left CKPT (it continues exactly), else
# "--init INIT" (the model a training stage starts from).
start_flag() { [ -f "$1" ] && echo "--resume $1" || echo "--init $2"; }

# The street-world data of the shipped models, deterministic in its seeds (regenerating it gives
# the bytes that assets/model/stages/ records).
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

#!/bin/sh
# Class evidence in the keys and the prefix (commands.md, "Class evidence"): the shipped default
# continued with NetConfig::class_evidence on, beside a control that continues it the same number
# of steps without. Run from the repository root:
#   assets/model/class_pipeline.sh [BIN] [WORK]
# Environment (the recorded run's values are in commands.md):
#   INIT         the model both arms continue (default: assets/model/spatiallidar_lm.ckpt)
#   STEPS        LM optimiser steps of each arm (the total, also when resuming)
#   TIME_BUDGET  each arm's safety stop (s)
#   ARM          class | control | both (default both, one after the other); two processes with
#                ARM=class and ARM=control and THREADS=1 run the arms side by side. ARM=more
#                continues the class arm's model (WORK/class.export.ckpt) for STEPS more steps
#                with the same config, as class_more
#   THREADS      threads per arm (default 2)
#   REAL         a real nuScenes dataroot with qa_all_valid.jsonl, evaluated zero-shot (optional)
# Stages as in train_pipeline.sh: a finished one leaves WORK/stages/<name>.done (its command
# and the sha256 of its outputs) and is skipped; an interrupted training stage resumes exactly
# from its own checkpoint when the script runs again.
set -eu
BIN=${1:-build/app/cli/spatiallidar}
WORK=${2:-/tmp/slclass}
INIT=${INIT:-assets/model/spatiallidar_lm.ckpt}
STEPS=${STEPS:-8000}
TIME_BUDGET=${TIME_BUDGET:-4800}
ARM=${ARM:-both}
REAL=${REAL:-}
. "$(dirname "$0")/pipeline_lib.sh"
start_work class_init.ckpt

data_stages
if [ "$ARM" = class ] || [ "$ARM" = both ]; then
  # class_config.json = objectness_config.json (the shipped model's) + class_evidence.
  lm_stage class assets/model/class_config.json "$WORK/class_init.ckpt"
  eval_stage class
fi
if [ "$ARM" = control ] || [ "$ARM" = both ]; then
  # The control: the same steps from the same model with its own config.
  lm_stage class_control assets/model/objectness_config.json "$WORK/class_init.ckpt"
  eval_stage class_control
fi
if [ "$ARM" = more ]; then
  lm_stage class_more assets/model/class_config.json "$WORK/class.export.ckpt"
  eval_stage class_more
fi

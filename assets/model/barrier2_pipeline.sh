#!/bin/sh
# Two more epochs for the barriers (commands.md, "Two more epochs on the barrier world"): the
# encoder of the concrete-barrier run pretrained two more epochs on the same world, then the
# shipped default continued on it with the gate it ships with (barrier_config.json, 0.8).
# barrier_pipeline.sh with these settings, on its data (the same commands, so with a binary of
# 75de7b9 the same bytes). Run from the repository root:
#   assets/model/barrier2_pipeline.sh [BIN] [WORK]
# Environment: barrier_pipeline.sh's; ENCODER_INIT is that run's WORK/encoder_barrier.ckpt.
set -eu
: "${ENCODER_INIT:?the encoder to continue (barrier_pipeline.sh WORK/encoder_barrier.ckpt)}"
export NAME=barrier2 ENC_EPOCHS=2 ENC_STEPS= LM_CONFIG=assets/model/barrier_config.json
exec sh "$(dirname "$0")/barrier_pipeline.sh" "${1:-build/app/cli/spatiallidar}" "${2:-/tmp/slbarrier2}"

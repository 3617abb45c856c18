#!/usr/bin/env bash
# Frame time of spatiallidar-studio at 1280x800 with software GL (Mesa llvmpipe) under Xvfb,
# every layer on, the view panning one pixel per frame: one scan (~30-35k points) and ten
# aggregated sweeps (~350k). Prints the median, p90 and the process CPU time per frame.
# Goals: median < 16 ms for one scan, < 33 ms for ten sweeps.
# The canvas is redrawn every frame (the view moves); the rest of the UI is redrawn only when
# its draw data changed (app/studio/ui_composer.h), and the output says in how many frames
# only the canvas was. Each case is then run again with --redraw full (the whole UI every
# frame) as the reference.
#
# usage: bench/studio/frame_time.sh BUILD_DIR [FRAMES]
set -euo pipefail
build=${1:?usage: frame_time.sh BUILD_DIR [FRAMES]}
frames=${2:-200}
studio=$build/app/studio/spatiallidar-studio
fixture=$build/tests/app/studio_fixture
for b in "$studio" "$fixture"; do [[ -x $b ]] || { echo "missing $b (ninja -C $build spatiallidar-studio studio_fixture)"; exit 1; }; done
tmp=$(mktemp -d /tmp/sl_bench_studio.XXXXXX)
disp=""
cleanup() { [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
"$fixture" --out "$tmp" --scenes 1 --frames 1 >/dev/null
for n in $(seq 99 160); do
  if [[ ! -e /tmp/.X11-unix/X$n && ! -e /tmp/.X$n-lock ]]; then disp=:$n; break; fi
done
Xvfb "$disp" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X${disp#:} ]] && break; sleep 0.1; done
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for sweeps in 1 10; do
  for redraw in auto full; do
    echo "--- $sweeps sweep(s), --redraw $redraw"
    DISPLAY=$disp XDG_CONFIG_HOME=$tmp/xdg XDG_CACHE_HOME=$tmp/cache "$studio" --dataroot "$tmp/data" --qa "$tmp/qa.jsonl" \
      --traces "$tmp/traces.jsonl" --size 1280x800 --bench-frames "$frames" --bench-sweeps "$sweeps" \
      --redraw "$redraw" 2>/dev/null
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

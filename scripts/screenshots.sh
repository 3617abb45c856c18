#!/usr/bin/env bash
# Redraws the studio's screenshots in screenshots/: every layout (triage, live model with the
# shipped checkpoint, annotate) and the comparison view, at 1280x800 and at 1600x1000, headless
# (OSMesa) on the test fixture's dataroot. Needs a build with the studio and the network.
#   scripts/screenshots.sh [BUILD_DIR]     (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
studio=$build/app/studio/spatiallidar-studio
fixture=$build/tests/app/studio_fixture
for b in "$studio" "$fixture"; do [[ -x $b ]] || { echo "screenshots.sh: missing $b (build it first)" >&2; exit 1; }; done
tmp=$(mktemp -d /tmp/sl_screens.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$fixture" --out "$tmp" --scenes 3 --frames 3 >/dev/null
export XDG_CONFIG_HOME=$tmp/xdg XDG_CACHE_HOME=$tmp/cache
record=2cb250d3cd8e693d2b5775ec6e262fd2/single_step/0
common=(--dataroot "$tmp/data" --qa "$tmp/qa.jsonl" --select "$record")
for size in 1280x800 1600x1000; do
  "$studio" "${common[@]}" --traces "$tmp/traces.jsonl" --layout triage --size "$size" \
    --screenshot "screenshots/studio_triage_$size.png" >/dev/null 2>&1
  "$studio" "${common[@]}" --checkpoint assets/model/spatiallidar_lm.ckpt --live --layout live --colour a_i \
    --size "$size" --screenshot "screenshots/studio_live_$size.png" >/dev/null 2>&1
  "$studio" "${common[@]}" --traces "$tmp/traces.jsonl" --layout annotate --size "$size" \
    --screenshot "screenshots/studio_annotate_$size.png" >/dev/null 2>&1
  "$studio" "${common[@]}" --traces "$tmp/traces.jsonl" --traces-b "$tmp/traces_b.jsonl" --layout triage \
    --size "$size" --screenshot "screenshots/studio_compare_$size.png" >/dev/null 2>&1
done
ls -1 screenshots/studio_*_*x*.png

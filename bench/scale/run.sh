#!/usr/bin/env bash
# Paper scale, end to end: simulate a val-sized dataroot (602 scenes x 10 keyframes, all val),
# generate its QA, evaluate it with traces, and open the studio headless on the result.
# Prints the traces' bytes per question, eval's peak memory (VmHWM, from its report) and the
# studio's wall time and peak resident memory to its first frame (--screenshot: a few frames,
# then exit; measured with /usr/bin/time; VmRSS and VmHWM after those frames from the studio
# itself, SL_REPORT_MEMORY=1), opened with an empty cache folder and again, and
# the triage table's sort and filter times on the result (bench_triage). Not a CTest test:
# timings are not pass/fail.
#
# usage: bench/scale/run.sh BUILD_DIR [--scenes N] [--frames K] [--limit Q] [--shards S]
#          [--work DIR] [--threads T]
#   --scenes 602 --frames 10 is the val-sized set (the default); smaller sizes for a quick run.
#   --limit Q evaluates only the first Q questions (0 = all).
#   --shards S evaluates in S shards (eval --shard), --jobs J of them at a time, and merges the
#   reports.
set -euo pipefail
build=${1:?usage: run.sh BUILD_DIR [--scenes N] [--frames K] [--limit Q] [--shards S] [--work DIR]}
shift
scenes=602 frames=10 limit=0 shards=1 jobs=1 work="" threads=0
while (($#)); do
  case $1 in
    --scenes) scenes=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
sl=$build/app/cli/spatiallidar
studio=$build/app/studio/spatiallidar-studio
[[ -x $sl ]] || { echo "missing $sl (ninja -C $build spatiallidar)"; exit 1; }
if [[ -z $work ]]; then work=$(mktemp -d /tmp/sl_bench_scale.XXXXXX); trap 'rm -rf "$work"' EXIT; fi
mkdir -p "$work"
tm() { /usr/bin/time -f '%e s, %M KB max resident' "$@"; }
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "--- sim: $scenes scenes x $frames keyframes"
tm "$sl" sim --out "$work/sim" --scenes "$scenes" --frames "$frames" --val-fraction 1 --seed 3 --quiet --force
echo "--- qa"
tm "$sl" qa --dataroot "$work/sim" --out "$work/qa.jsonl" --jobs 2 >/dev/null
echo "QA records: $(wc -l <"$work/qa.jsonl")"
echo "--- eval --traces ($shards shard(s), limit $limit)"
flags=(--dataroot "$work/sim" --qa "$work/qa.jsonl" --split all --limit "$limit" --threads "$threads" --quiet)
if ((shards > 1)); then
  reports=()
  for ((i = 0; i < shards; i++)); do
    tm "$sl" eval "${flags[@]}" --shard "$i/$shards" --traces "$work/traces_$i.jsonl" --out "$work/shard_$i.json" \
      >/dev/null &
    reports+=("$work/shard_$i.json")
    if (((i + 1) % jobs == 0)); then wait; fi
  done
  wait
  "$sl" merge-reports --out "$work/eval.json" "${reports[@]}" >/dev/null
  cat "$work"/traces_*.jsonl >"$work/traces.jsonl"
else
  tm "$sl" eval "${flags[@]}" --traces "$work/traces.jsonl" --out "$work/eval.json" >/dev/null
fi
python3 - "$work/eval.json" "$work/traces.jsonl" <<'PY'
import json, os, sys
rep = json.load(open(sys.argv[1]))
size = os.path.getsize(sys.argv[2])
q = rep["queries"]
print(f"eval: {q} questions on {rep['scans']} scans")
print(f"traces: {size} bytes, {size / max(q, 1):.0f} bytes per question")
for s in rep.get("shards", [rep]):
    print(f"eval peak memory (VmHWM){' shard ' + s['shard'] if 'shard' in s else ''}: {s['peak_rss_mb']:.0f} MB")
PY
if [[ -x $studio ]]; then
  # A cache folder of the run's own: the first open finds it empty, the second fills from it.
  senv=(env XDG_CONFIG_HOME="$work/xdg_config" XDG_CACHE_HOME="$work/cache" SL_REPORT_MEMORY=1)
  sargs=(--dataroot "$work/sim" --qa "$work/qa.jsonl" --traces "$work/traces.jsonl" --screenshot "$work/first_frame.png")
  rm -rf "$work/cache"
  echo "--- studio: first frame (headless --screenshot), empty cache folder"
  tm "${senv[@]}" "$studio" "${sargs[@]}" | grep "^memory"
  echo "--- studio: opened a second time"
  tm "${senv[@]}" "$studio" "${sargs[@]}" | grep "^memory"
  echo "cache folder: $(du -sk "$work/cache" | cut -f1) KB"
else
  echo "studio not built ($studio): skipped"
fi
bt=$build/bench/studio/bench_triage
if [[ -x $bt ]]; then
  echo "--- triage table: one sort or filter change (bench_triage, medians of 5)"
  SL_BENCH_DATAROOT="$work/sim" SL_BENCH_QA="$work/qa.jsonl" SL_BENCH_TRACES="$work/traces.jsonl" \
    "$bt" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>&1 | grep -E "_median"
fi

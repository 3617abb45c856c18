#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan, coverage-instrumented): the loaders, QA
# records, checkpoint header and config, recipes, journal lines, tokenizer, trace reader,
# backend protocol, and the figure builders with the GL renderer. Runs each for a bounded time
# (an input that takes over 10 s counts as a hang). Exit non-zero on the first finding.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]      (default 20; env SL_FUZZ_BUILD=build dir)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
secs="${1:-${SL_FUZZ_SECONDS:-20}}"
build="${SL_FUZZ_BUILD:-$here/build-fuzz}"
targets=(fuzz_scan_bin fuzz_nuscenes_table fuzz_kitti_text fuzz_pcd_boxes fuzz_qa_jsonl fuzz_checkpoint fuzz_tokenizer
         fuzz_recipe fuzz_journal_line fuzz_trace_reader fuzz_backend_protocol fuzz_figure)

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 2; }
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DSL_FUZZ=ON -DSL_WITH_TORCH=OFF -DSL_WITH_GUI=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
ninja -C "$build" -j"${SL_JOBS:-2}" "${targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# OSMesa's process-lifetime caches (fuzz_figure) are not ours to free: tests/sanitizers/lsan.supp.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/tests/sanitizers/lsan.supp}"
status=0
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"   # grows run to run; the seeds in fuzz/corpus stay untouched
  mkdir -p "$work" "$build/fuzz-artifacts"
  echo "== $t: ${secs}s"
  if ! "$build/fuzz/$t" "$work" "$here/fuzz/corpus/$t" -max_total_time="$secs" -timeout=10 -max_len=65536 -rss_limit_mb=2048 \
      -artifact_prefix="$build/fuzz-artifacts/$t-" -print_final_stats=1 2>"$build/fuzz-artifacts/$t.log"; then
    echo "fuzz.sh: $t found a problem; see $build/fuzz-artifacts/$t.log and the crash-* file beside it" >&2
    tail -40 "$build/fuzz-artifacts/$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/fuzz-artifacts/$t.log" | tr '\n' ' '
    echo
  fi
done
exit $status

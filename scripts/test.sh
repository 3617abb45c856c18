#!/usr/bin/env bash
# Set up, build, and run every test: the CTest suite (unit, golden-image, GUI and
# hostile-input tests), the same suite again under ASan+UBSan (without the GUI), the
# libFuzzer targets for a bounded time, and the end-to-end check of generated QA.
# .ci/run calls this script.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

export OMP_WAIT_POLICY=PASSIVE   # libtorch threads yield instead of spinning on a shared machine
echo "== ctest"
ctest --test-dir build --output-on-failure -j 2 --timeout 600

echo "== the whole CTest suite under ASan + UBSan (without the studio: its GUI tests are skipped)"
# Debug: compiling with the sanitizers at -O2 takes about 5x as long as at -O0 here.
SAN=build-asan
cmake -S . -B "$SAN" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSL_SANITIZE=ON -DSL_WITH_GUI=OFF >/dev/null
ninja -C "$SAN" -j 2
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/tests/sanitizers/lsan.supp" \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir "$SAN" --output-on-failure -j 2 --timeout 900

echo "== fuzz the parsers (bounded)"
SL_FUZZ_SECONDS=${SL_FUZZ_SECONDS:-20} scripts/fuzz.sh

echo "== end to end: simulate, generate QA, check it"
E2E=$(mktemp -d)
trap 'rm -rf "$E2E"' EXIT
build/app/cli/spatiallidar sim --out "$E2E/sim" --scenes 12 --frames 5 --seed 3
build/app/cli/spatiallidar qa --dataroot "$E2E/sim" --out "$E2E/qa.jsonl" --stats "$E2E/stats.md"
if [[ -f ../shared/tools/check_qa.py ]]; then
  python3 ../shared/tools/check_qa.py --dataroot "$E2E/sim" --qa "$E2E/qa.jsonl" --recount --show 5 | tail -n 3
fi
echo "all tests done"

#!/usr/bin/env bash
# What `spatiallidar` loads: nothing heavy at start-up (no libtorch, PCL or VTK among the
# libraries the loader maps), `render` without --checkpoint works with no run-time module
# at all, and a command whose module is missing says which module and where it looked.
# With the modules in place the same commands work (export-vtp, ask --help,
# render --checkpoint when the network is built).
set -u
BIN=$1
HAVE_NET=${2:-0}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/sim" --scenes 1 --frames 1 --seed 3 --quiet >/dev/null 2>&1 || fail "sim failed"
token=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["token"])' "$dir/sim/v1.0-sim/sample.json")

# Start-up: the libraries the dynamic loader maps before main().
heavy=$(ldd "$BIN" | grep -E 'libtorch|libc10|libpcl|libvtk|libgomp|libopenblas')
[[ -z $heavy ]] || fail "spatiallidar maps heavy libraries at start-up: $heavy"

# render (no --checkpoint) needs no module: an empty module folder is enough.
mkdir -p "$dir/no_modules"
SL_MODULE_DIR="$dir/no_modules" "$BIN" render --dataroot "$dir/sim" --sample "$token" --figure scene --size 256 \
  --out "$dir/scene.png" || fail "render without modules exited $?"
[[ -s $dir/scene.png ]] || fail "render wrote no PNG"

# A missing module is named, with the folder looked in; exit 1 and one line.
err=$(SL_MODULE_DIR="$dir/no_modules" "$BIN" export-vtp --dataroot "$dir/sim" --out "$dir/a.vtp" 2>&1 >/dev/null)
rc=$?
[[ $rc -eq 1 ]] || fail "export-vtp without its module: expected exit 1, got $rc: $err"
grep -q "libspatiallidar_vtp.so" <<<"$err" || fail "the VTK module is not named: $err"
grep -q "$dir/no_modules" <<<"$err" || fail "the folder looked in is not named: $err"
[[ $(wc -l <<<"$err") -eq 1 ]] || fail "expected one error line, got: $err"

# With the modules next to the binary.
"$BIN" export-vtp --dataroot "$dir/sim" --out "$dir/a.vtp" >/dev/null || fail "export-vtp exited $?"
[[ -s $dir/a.vtp ]] || fail "export-vtp wrote nothing"

if [[ $HAVE_NET == 1 ]]; then
  err=$(SL_MODULE_DIR="$dir/no_modules" "$BIN" ask --help 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 1 ]] || fail "ask without its module: expected exit 1, got $rc: $err"
  grep -q "libspatiallidar_net.so" <<<"$err" || fail "the network module is not named: $err"
  out=$("$BIN" ask --help) || fail "ask --help exited $?"
  grep -q "usage: spatiallidar ask" <<<"$out" || fail "ask --help: $out"
  # A usage error inside the module still exits 2 with main's usage line.
  err=$("$BIN" ask --bogus 1 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 ]] || fail "ask --bogus: expected exit 2, got $rc: $err"
  grep -q "^spatiallidar ask: .*(see --help)$" <<<"$err" || fail "ask --bogus: $err"
  # render --checkpoint computes the trace through the module.
  "$BIN" qa --dataroot "$dir/sim" --out "$dir/qa.jsonl" >/dev/null 2>&1 || fail "qa failed"
  id=$(python3 -c 'import json,sys; print(json.loads(open(sys.argv[1]).readline())["id"])' "$dir/qa.jsonl")
  # Under the sanitizers: LeakSanitizer without TLS roots for this process (tests/sanitizers/lsan.supp).
  LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}use_tls=0" \
    "$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --id "$id" --checkpoint default --figure scores \
    --size 256 --out "$dir/scores.png" || fail "render --checkpoint exited $?"
  [[ -s $dir/scores.png ]] || fail "render --checkpoint wrote no PNG"
fi
echo "render_modules_test: ok"

#!/usr/bin/env bash
# Every `spatiallidar` command (and the studio) as a user meets its flags: --help lists each
# option and exits 0; an unknown option, a number out of its range, a non-number and a word
# outside a choice exit 2 with one line that names the flag, before any file is written.
set -u
BIN=$1
HAVE_NET=${2:-0}
STUDIO=${3:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

commands=(sim info qa render export-vtp check-traces score realism merge-reports)
((HAVE_NET)) && commands+=(pretrain-encoder train eval ask serve)
for c in "${commands[@]}"; do
  out=$("$BIN" "$c" --help) || fail "$c --help exited $?"
  grep -q "^usage: spatiallidar $c" <<<"$out" || fail "$c --help: no usage line: $out"
  grep -q "^options:$" <<<"$out" && grep -q "^  --help " <<<"$out" || fail "$c --help: no option list: $out"
  err=$("$BIN" "$c" --bogus 1 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 ]] || fail "$c --bogus: expected exit 2, got $rc: $err"
  [[ $err == "spatiallidar $c: unknown option --bogus (see --help)" ]] || fail "$c --bogus: $err"
done
echo "ok   every command answers --help and names an unknown option"

# A command that reads a dataset takes the three flags dataset_options() reads, listed together
# in that order: --dataroot, then --format, then --version.
for c in "${commands[@]}"; do
  out=$("$BIN" "$c" --help)
  grep -q "^  --dataroot " <<<"$out" || continue
  flags=" $(grep -oE "^  --[a-z-]+" <<<"$out" | tr -d ' ' | paste -sd ' ') "
  [[ $flags == *" --dataroot --format --version "* ]] || fail "$c --help: the dataset flags are not together:$flags"
done
echo "ok   every command that reads a dataset lists --dataroot, --format and --version together"

# usage_error "what" "expected stderr line" command args...
usage_error() {
  local what=$1 want=$2
  shift 2
  local err rc
  err=$("$BIN" "$@" 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 ]] || fail "$what: expected exit 2, got $rc: $err"
  [[ $err == "$want" ]] || fail "$what: expected '$want', got '$err'"
}
usage_error "sim --scenes 0" "spatiallidar sim: --scenes: expected an integer in 1..100000, got '0' (see --help)" \
  sim --out "$dir/sim" --scenes 0
[[ ! -e $dir/sim ]] || fail "sim --scenes 0 wrote $dir/sim"
usage_error "sim --val-fraction x" "spatiallidar sim: --val-fraction: expected a number in [0, 1], got 'x' (see --help)" \
  sim --out "$dir/sim" --val-fraction x
usage_error "qa --jobs=0" "spatiallidar qa: --jobs: expected an integer in 1..256, got '0' (see --help)" \
  qa --dataroot "$dir" --out "$dir/qa.jsonl" --jobs=0
usage_error "qa --format pcd" "spatiallidar qa: --format: expected nuscenes or kitti, got 'pcd' (see --help)" \
  qa --dataroot "$dir" --out "$dir/qa.jsonl" --format pcd
usage_error "render --size 10" "spatiallidar render: --size: expected an integer in 64..8192, got '10' (see --help)" \
  render --dataroot "$dir" --figure scene --out "$dir/f.png" --size 10
usage_error "score --split test" "spatiallidar score: --split: expected val, train or all, got 'test' (see --help)" \
  score --traces "$dir/t" --qa "$dir/q" --out "$dir/r.json" --split test
usage_error "info stray" "spatiallidar info: unexpected argument 'stray' (see --help)" info --dataroot "$dir" stray
usage_error "info --dataroot" "spatiallidar info: --dataroot needs a value (see --help)" info --dataroot
if ((HAVE_NET)); then
  usage_error "eval --seed-min-fg 1" \
    "spatiallidar eval: --seed-min-fg: expected a number in [0, 1), got '1' (see --help)" \
    eval --dataroot "$dir" --qa "$dir/q" --out "$dir/r.json" --seed-min-fg 1
fi
[[ -z $(ls -A "$dir") ]] || fail "a refused command line left files: $(ls -A "$dir")"
echo "ok   values outside their definitions exit 2 naming the flag"

if [[ -n $STUDIO ]]; then
  out=$("$STUDIO" --help) || fail "studio --help exited $?"
  grep -q "^  --bench-sweeps K" <<<"$out" || fail "studio --help: $out"
  err=$("$STUDIO" --dataroot "" 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 ]] || fail "studio --dataroot '': expected exit 2, got $rc: $err"
  [[ $err == "spatiallidar-studio: --dataroot: expected a path, got '' (see --help)" ]] || fail "studio: $err"
  echo "ok   the studio's shared flags give the CLI's messages"
fi

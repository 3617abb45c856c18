#!/usr/bin/env bash
# A failed `eval` says why and leaves nothing behind:
#  - a split without records is named, with the splits the file holds and `--split all`,
#    before the model loads;
#  - QA records of another dataroot (none matches a keyframe here) fail the run, and neither
#    the report, the table nor the traces file is left (no empty traces file either).
set -u
BIN=$1
HAVE_NET=${2:-0}
[[ $HAVE_NET -eq 1 ]] || { echo "skipped: this build has no network"; exit 0; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/sim" --scenes 2 --frames 2 --seed 1 --val-fraction 0 --quiet >/dev/null 2>&1 || fail "sim failed"
"$BIN" qa --dataroot "$dir/sim" --out "$dir/qa.jsonl" >/dev/null 2>&1 || fail "qa failed"
"$BIN" sim --out "$dir/other" --scenes 1 --frames 2 --seed 9 --val-fraction 0 --quiet >/dev/null 2>&1 || fail "sim failed"
n=$(wc -l <"$dir/qa.jsonl")

# --- an empty split ---------------------------------------------------------------------------
out=$(cd "$dir" && "$BIN" eval --dataroot sim --qa qa.jsonl --split val --out r.json --md r.md --traces t.jsonl 2>&1)
rc=$?
[[ $rc -ne 0 && $rc -lt 128 ]] || fail "eval on an empty split exited $rc"
[[ $out == *"qa.jsonl: no records of split 'val'"* ]] || fail "the empty split is not named: $out"
[[ $out == *"$n train"* ]] || fail "the message does not say which splits the file holds: $out"
[[ $out == *"--split all"* ]] || fail "the message does not name --split all: $out"
[[ $out != *"| task |"* ]] || fail "an empty table was printed before the error: $out"

# --- records of another dataroot -------------------------------------------------------------
out=$(cd "$dir" && "$BIN" eval --dataroot other --qa qa.jsonl --split all --out r.json --md r.md --traces t.jsonl \
      --quiet 2>&1)
rc=$?
[[ $rc -ne 0 && $rc -lt 128 ]] || fail "eval with no matching keyframe exited $rc"
[[ $out == *"could be evaluated"* ]] || fail "unclear message: $out"

left=$(cd "$dir" && ls -A | grep -v -x -e sim -e other -e qa.jsonl)
[[ -z $left ]] || fail "a failed eval left files behind: $left"
echo "ok: eval errors name the split and leave nothing"

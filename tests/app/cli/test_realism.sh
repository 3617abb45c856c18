#!/usr/bin/env bash
# `spatiallidar realism` on two tiny simulated dataroots: the table on stdout, the markdown
# report and the PNG figure written; a missing dataroot is one error line and exit 1.
set -u
BIN=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/a" --scenes 2 --frames 1 --seed 5 --quiet >/dev/null 2>&1 || fail "sim a failed"
"$BIN" sim --out "$dir/b" --scenes 1 --frames 1 --seed 6 --quiet >/dev/null 2>&1 || fail "sim b failed"
out=$("$BIN" realism --sim "$dir/a" --real "$dir/b" --out "$dir/report.md" --figure "$dir/fig.png" 2>"$dir/err") \
  || fail "realism exited $?: $(cat "$dir/err")"
grep -q "^| clutter_share | " <<<"$out" || fail "no clutter_share row: $out"
grep -q "^| in_box_share | " <<<"$out" || fail "no in_box_share row: $out"
grep -q "1 real keyframe(s) against 2 simulated keyframes" <<<"$out" || fail "keyframe counts: $out"
grep -q "only 2 simulated keyframes" "$dir/err" || fail "no warning about a band of 2 keyframes: $(cat "$dir/err")"
cmp -s <(printf '%s\n' "$out") "$dir/report.md" || fail "the report file differs from stdout"
[[ $(head -c 8 "$dir/fig.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "the figure is not a PNG"

# A dataroot that is not there: one line naming it, exit 1, no report written.
err=$("$BIN" realism --sim "$dir/a" --real "$dir/missing" --out "$dir/r2.md" 2>&1 >/dev/null)
rc=$?
[[ $rc -eq 1 ]] || fail "expected exit 1 for a missing dataroot, got $rc"
[[ $(wc -l <<<"$err") -eq 1 ]] || fail "expected one error line, got: $err"
grep -q "$dir/missing" <<<"$err" || fail "the error does not name the dataroot: $err"
[[ ! -e "$dir/r2.md" ]] || fail "a report was written after an error"
echo "ok   realism on two tiny dataroots"

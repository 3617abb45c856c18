#!/usr/bin/env bash
# `spatiallidar info` on a simulated dataroot, on a dataroot with one broken scan, and on a
# folder that is not a dataroot: what it prints and how it exits.
set -u
BIN=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/sim" --scenes 2 --frames 2 --seed 5 --quiet >/dev/null 2>&1 || fail "sim failed"
out=$("$BIN" info --dataroot "$dir/sim") || fail "info exited $? on a good dataroot"
grep -q "keyframes  4 loaded, 0 skipped" <<<"$out" || fail "keyframe count missing: $out"
grep -q "^problems   0" <<<"$out" || fail "expected no problems: $out"
grep -qE "points     per scan over 4 scans: min [0-9]+, median [0-9]+, max [0-9]+" <<<"$out" || fail "points line: $out"

# A truncated scan is a problem named with its file, not a crash; the other scans still count.
scan=$(ls "$dir"/sim/samples/LIDAR_TOP/*.pcd.bin | head -n 1)
head -c 1003 "$scan" > "$scan.cut" && mv "$scan.cut" "$scan"
out=$("$BIN" info --dataroot "$dir/sim" 2>&1)
rc=$?
[[ $rc -eq 0 ]] || fail "a broken scan should be reported, not fatal (rc=$rc): $out"
grep -q "$(basename "$scan")" <<<"$out" || fail "the broken scan is not named: $out"

# Not a dataroot: one line on stderr, exit 1.
mkdir -p "$dir/empty"
err=$("$BIN" info --dataroot "$dir/empty" 2>&1 >/dev/null)
rc=$?
[[ $rc -eq 1 ]] || fail "expected exit 1 for a folder that is not a dataroot, got $rc"
[[ $(wc -l <<<"$err") -eq 1 ]] || fail "expected one error line, got: $err"
grep -q "$dir/empty" <<<"$err" || fail "the error does not name the folder: $err"
echo "info_test: ok"

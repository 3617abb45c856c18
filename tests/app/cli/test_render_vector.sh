#!/usr/bin/env bash
# `render --out` by extension: .svg and .pdf are vector files of the same figure (the SVG with
# its text as <text>, the PDF a real PDF with the text extractable), an unknown extension is a
# usage error that writes nothing (no PNG under another name).
set -u
BIN=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/sim" --scenes 1 --frames 1 --seed 3 --quiet >/dev/null 2>&1 || fail "sim failed"
token=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["token"])' "$dir/sim/v1.0-sim/sample.json")
render() { "$BIN" render --dataroot "$dir/sim" --sample "$token" --figure scene --size 400 "$@"; }

render --out "$dir/fig.svg" || fail "render --out fig.svg exited $?"
head -c 100 "$dir/fig.svg" | grep -q '<?xml' || fail "fig.svg is not XML"
grep -q "<text[^>]*>Scan $token</text>" "$dir/fig.svg" || fail "the title is not a <text> element of fig.svg"

render --out "$dir/fig.pdf" || fail "render --out fig.pdf exited $?"
[[ $(head -c 5 "$dir/fig.pdf") == "%PDF-" ]] || fail "fig.pdf is not a PDF"
if command -v pdftotext >/dev/null; then
  pdftotext "$dir/fig.pdf" - | grep -q "Scan $token" || fail "the title is not text in fig.pdf"
fi

err=$(render --out "$dir/fig.jpg" 2>&1 >/dev/null)
rc=$?
[[ $rc -eq 2 ]] || fail "--out fig.jpg: expected exit 2 (usage), got $rc: $err"
grep -q "fig.jpg" <<<"$err" && grep -q ".svg" <<<"$err" || fail "the error does not name the file and the formats: $err"
[[ ! -e $dir/fig.jpg ]] || fail "--out fig.jpg wrote a file"
echo "ok   render writes SVG and PDF by extension and refuses .jpg"

#!/usr/bin/env bash
# Long commands show progress (count, rate, ETA) on a terminal and stay quiet otherwise:
# sim, qa, batch render, and with the network eval and train. `script` gives the command a
# pseudo-terminal; the same command with stderr and stdout in a file must print no progress.
set -u
BIN=$1
HAVE_NET=${2:-0}
command -v script >/dev/null || { echo "skipped: script (util-linux) not found"; exit 0; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# on_tty NAME CMD...: runs CMD on a pseudo-terminal, its output in $dir/NAME.tty
on_tty() {
  local name=$1; shift
  script -qefc "$(printf '%q ' "$@")" /dev/null >"$dir/$name.tty" 2>&1 || fail "$name on a terminal exited $?"
}
# off_tty NAME CMD...: the same with output to a file
off_tty() {
  local name=$1; shift
  "$@" >"$dir/$name.log" 2>&1 </dev/null || fail "$name without a terminal exited $?"
}
check() {  # check NAME UNIT
  grep -q "ETA" "$dir/$1.tty" || fail "$1 shows no progress on a terminal: $(tail -c 300 "$dir/$1.tty")"
  grep -q "/s" "$dir/$1.tty" || fail "$1 shows no rate on a terminal"
  grep -q "$2" "$dir/$1.tty" || fail "$1 progress does not count $2"
  if grep -q "ETA" "$dir/$1.log"; then fail "$1 prints progress without a terminal: $(grep -m1 ETA "$dir/$1.log")"; fi
}

on_tty sim "$BIN" sim --out "$dir/sim_tty" --scenes 2 --frames 3 --seed 4
off_tty sim "$BIN" sim --out "$dir/sim" --scenes 2 --frames 3 --seed 4
check sim keyframes
on_tty qa "$BIN" qa --dataroot "$dir/sim" --out "$dir/qa_tty.jsonl"
off_tty qa "$BIN" qa --dataroot "$dir/sim" --out "$dir/qa.jsonl"
check qa keyframes
cut -d'"' -f4 "$dir/qa.jsonl" | head -n 3 >"$dir/ids.txt"
echo '{"figure": "qa", "size": 96, "out": "{id}.png"}' >"$dir/recipe.json"
on_tty render "$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --ids "$dir/ids.txt" --recipe "$dir/recipe.json" \
  --out "$dir/fig_tty"
off_tty render "$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --ids "$dir/ids.txt" --recipe "$dir/recipe.json" \
  --out "$dir/fig"
check render figures

[[ $HAVE_NET -eq 1 ]] || { echo "ok (eval and train skipped: this build has no network)"; exit 0; }
export OMP_NUM_THREADS=1
on_tty eval "$BIN" eval --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --out "$dir/r_tty.json"
off_tty eval "$BIN" eval --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --out "$dir/r.json"
check eval scans
on_tty train "$BIN" train --tiny --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --max-steps 3 --threads 1 \
  --out "$dir/t_tty.ckpt"
off_tty train "$BIN" train --tiny --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --max-steps 3 --threads 1 \
  --out "$dir/t.ckpt"
check train step
grep -q "ETA" "$dir/t.ckpt.log" || fail "train's log file lost its progress lines"
echo "ok: progress on a terminal only"

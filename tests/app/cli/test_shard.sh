#!/usr/bin/env bash
# Sharded evaluation on one machine: `eval --shard i/n` for i = 0..n-1 in sequence, then
# `merge-reports`, equals the unsharded `eval` number for number (JSON and Markdown tables),
# apart from latency and memory, which the merge lists per shard. The merge refuses a missing
# or repeated shard; `render --ids --shard` splits a batch by scan, each figure drawn once.
# Also runs examples/slurm/run_local.sh, the one-machine form of the Slurm example.
set -u
BIN=$1
HAVE_NET=${2:-0}
SRC=$(cd "$(dirname "$0")/../../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" sim --out "$dir/sim" --scenes 3 --frames 3 --seed 5 --quiet >/dev/null 2>&1 || fail "sim failed"
"$BIN" qa --dataroot "$dir/sim" --out "$dir/qa.jsonl" >/dev/null 2>&1 || fail "qa failed"

# --- render --ids --shard: every id drawn by exactly one shard ------------------------------
cut -d'"' -f4 "$dir/qa.jsonl" | head -n 12 >"$dir/ids.txt"
[[ $(head -c 7 "$dir/qa.jsonl") == '{"id":"' ]] || fail "qa.jsonl does not start with the id field"
echo '{"figure": "qa", "size": 96, "out": "{id}.png"}' >"$dir/recipe.json"
"$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --ids "$dir/ids.txt" --recipe "$dir/recipe.json" \
  --out "$dir/fig_all" 2>/dev/null || fail "render --ids exited $?"
# The batch writes each PNG on a thread beside the drawing of the next: every file is whole and
# equals the same figure drawn alone (written inline).
first=$(head -n 1 "$dir/ids.txt")
"$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --id "$first" --figure qa --size 96 \
  --out "$dir/alone.png" 2>/dev/null || fail "render --id exited $?"
cmp -s "$dir/alone.png" "$dir/fig_all/$(echo "$first" | tr '/' '_').png" ||
  cmp -s "$dir/alone.png" "$dir/fig_all/$first.png" || fail "the batch's first figure differs from it drawn alone"
for i in 0 1 2; do
  "$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --ids "$dir/ids.txt" --recipe "$dir/recipe.json" \
    --shard $i/3 --out "$dir/fig_shard" 2>/dev/null || fail "render --shard $i/3 exited $?"
  ls "$dir/fig_shard" | sort >"$dir/after_$i.txt"
done
diff <(ls "$dir/fig_all" | sort) "$dir/after_2.txt" >/dev/null || fail "the three render shards do not draw the batch"
[[ $(wc -l <"$dir/after_0.txt") -gt 0 && $(wc -l <"$dir/after_0.txt") -lt $(wc -l <"$dir/after_2.txt") ]] ||
  fail "render shard 0/3 drew nothing or everything"
out=$("$BIN" render --dataroot "$dir/sim" --shard 0/2 --figure scene --out "$dir/x.png" 2>&1) &&
  fail "render --shard without --ids was accepted"
[[ $out == *"--ids"* ]] || fail "render --shard without --ids: unclear error: $out"

[[ $HAVE_NET -eq 1 ]] || { echo "eval shards skipped: this build has no network"; exit 0; }

# --- eval: unsharded vs 3 shards merged ----------------------------------------------------
common=(--dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --limit 50 --threads 1 --quiet)
# Under the sanitizers: LeakSanitizer without TLS roots for eval (tests/sanitizers/lsan.supp).
eval_lsan="${LSAN_OPTIONS:+$LSAN_OPTIONS:}use_tls=0"
eval_cmd() { LSAN_OPTIONS=$eval_lsan "$BIN" eval "$@"; }
eval_cmd "${common[@]}" --out "$dir/full.json" --md "$dir/full.md" >/dev/null || fail "eval exited $?"
for i in 0 1 2; do
  eval_cmd "${common[@]}" --shard $i/3 --out "$dir/shard$i.json" >/dev/null || fail "eval --shard $i/3 exited $?"
done
"$BIN" merge-reports --out "$dir/merged.json" --md "$dir/merged.md" \
  "$dir/shard2.json" "$dir/shard0.json" "$dir/shard1.json" >/dev/null || fail "merge-reports exited $?"
python3 - "$dir" <<'PY' || fail "merged report differs from the unsharded one"
import json, sys
d = sys.argv[1]
full = json.load(open(f"{d}/full.json"))
merged = json.load(open(f"{d}/merged.json"))
shards = [json.load(open(f"{d}/shard{i}.json")) for i in range(3)]
assert full["queries"] > 0, "no query evaluated"
assert all(s["queries"] > 0 for s in shards), "a shard is empty: the test would not test the merge"
for k in ("mean_query_ms_batch1", "mean_encode_ms", "peak_rss_mb"):
    del full[k]
per_shard = merged.pop("shards")
assert [s["shard"] for s in per_shard] == ["0/3", "1/3", "2/3"], per_shard
assert sum(s["queries"] for s in per_shard) == full["queries"]
assert all(s["peak_rss_mb"] > 0 for s in per_shard)
# number for number, in the same order of keys
assert json.dumps(full) == json.dumps(merged), (json.dumps(full)[:400], json.dumps(merged)[:400])
# the shards' own tables are not the merged ones (else the test proves nothing)
assert any(s["tasks"] != full["tasks"] for s in shards)
has_median = any("failures" in t for t in full["tasks"].values())
print(f"merged == unsharded: {full['queries']} queries, {full['scans']} scans, PRL taxonomy: {has_median}")
PY
# the Markdown tables: equal but for the latency lines
diff <(grep -v -e 'latency' -e '^shard ' -e '^$' "$dir/full.md") <(grep -v -e 'latency' -e '^shard ' -e '^$' "$dir/merged.md") ||
  fail "merged tables differ from the unsharded ones"
[[ $(grep -c '^shard ' "$dir/merged.md") -eq 3 ]] || fail "merged tables do not list the 3 shards' latency"

# --- refusals --------------------------------------------------------------------------------
out=$("$BIN" merge-reports --out "$dir/m2.json" "$dir/shard0.json" "$dir/shard1.json" 2>&1) &&
  fail "a missing shard was accepted"
[[ $out == *"shard 2/3 is missing"* ]] || fail "missing shard: unclear error: $out"
out=$("$BIN" merge-reports --out "$dir/m2.json" "$dir/shard0.json" "$dir/shard0.json" "$dir/shard1.json" 2>&1) &&
  fail "a repeated shard was accepted"
[[ $out == *"shard0.json"*"already given"* ]] || fail "repeated shard: unclear error: $out"
out=$("$BIN" merge-reports --out "$dir/m2.json" "$dir/full.json" 2>&1) && fail "an unsharded report was accepted"
[[ $out == *"full.json"*"merge_data"* ]] || fail "unsharded report: unclear error: $out"
[[ ! -e $dir/m2.json ]] || fail "a refused merge wrote its output"

# --- the one-machine form of the Slurm example -----------------------------------------------
if [[ -f $SRC/examples/slurm/run_local.sh ]]; then
  # Its evals run with the same LeakSanitizer options as eval_cmd's.
  rc=0
  LSAN_OPTIONS=$eval_lsan SPATIALLIDAR=$BIN \
    bash "$SRC/examples/slurm/run_local.sh" --shards 2 --out "$dir/local" -- "${common[@]}" >"$dir/local.log" 2>&1 || rc=$?
  ((rc == 0)) || { cat "$dir/local.log"; fail "examples/slurm/run_local.sh exited $rc"; }
  python3 - "$dir/full.json" "$dir/local/merged.json" <<'PY' || fail "run_local.sh's merge differs from the unsharded eval"
import json, sys
full, merged = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for k in ("mean_query_ms_batch1", "mean_encode_ms", "peak_rss_mb"):
    del full[k]
assert len(merged.pop("shards")) == 2
assert json.dumps(full) == json.dumps(merged)
PY
fi
echo "shard test passed"

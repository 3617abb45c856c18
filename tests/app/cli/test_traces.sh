#!/usr/bin/env bash
# Traces as a public format, end to end on a small simulated dataroot:
#  - eval's traces (scan blocks) pass check-traces and the JSON Schema, and `score` on them
#    gives eval's report number for number (when the network is built);
#  - the Python geometric baseline (examples/) writes traces that pass check-traces, score and
#    render, and as a live backend (--serve) answers as its traces file does;
#  - each malformed case is reported as file:line: field: expected, with exit 1.
set -u
BIN=$1
HAVE_NET=${2:-0}
SRC=$(cd "$(dirname "$0")/../../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The example needs numpy: take the first python3 that has it (Debian's python3-numpy serves
# /usr/bin/python3, which need not be the python3 first on PATH).
PY=""
for p in python3 /usr/bin/python3; do
  command -v "$p" >/dev/null && "$p" -c "import numpy" 2>/dev/null && { PY=$p; break; }
done
[[ -n $PY ]] || fail "no python3 with numpy (apt-get install python3-numpy)"

"$BIN" sim --out "$dir/sim" --scenes 3 --frames 3 --seed 21 --quiet >/dev/null 2>&1 || fail "sim failed"
"$BIN" qa --dataroot "$dir/sim" --out "$dir/qa.jsonl" >/dev/null 2>&1 || fail "qa failed"

schema_check() {  # every line of $1 against assets/trace.schema.json
  "$PY" - "$SRC/assets/trace.schema.json" "$1" <<'EOF' || fail "schema validation of $1"
import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
v = jsonschema.Draft7Validator(schema)
n = 0
for i, line in enumerate(open(sys.argv[2]), 1):
    if line.strip():
        errs = list(v.iter_errors(json.loads(line)))
        if errs:
            sys.exit(f"{sys.argv[2]}:{i}: {errs[0].message}")
        n += 1
print(f"schema: {n} lines valid")
EOF
}
have_jsonschema=0
"$PY" -c "import jsonschema" 2>/dev/null && have_jsonschema=1
[[ $have_jsonschema -eq 1 ]] || echo "NOTE: python3-jsonschema is not installed (scripts/setup.sh installs it); schema checks skipped"

# --- eval's traces, and score == eval -------------------------------------------------------
if [[ $HAVE_NET -eq 1 ]]; then
  # Under the sanitizers: LeakSanitizer without TLS roots for eval (tests/sanitizers/lsan.supp).
  LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}use_tls=0" \
  "$BIN" eval --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --split all --limit 60 --threads 1 --quiet \
    --traces "$dir/eval_traces.jsonl" --out "$dir/eval.json" >/dev/null || fail "eval exited $?"
  grep -q '"kind":"scan"' "$dir/eval_traces.jsonl" || fail "eval's traces hold no scan block"
  out=$("$BIN" check-traces --traces "$dir/eval_traces.jsonl" --qa "$dir/qa.jsonl" --dataroot "$dir/sim") ||
    fail "check-traces on eval's traces: $out"
  [[ $have_jsonschema -eq 1 ]] && schema_check "$dir/eval_traces.jsonl"
  "$BIN" score --traces "$dir/eval_traces.jsonl" --qa "$dir/qa.jsonl" --dataroot "$dir/sim" \
    --out "$dir/score.json" --md "$dir/score.md" >/dev/null || fail "score exited $?"
  python3 - "$dir/eval.json" "$dir/score.json" <<'EOF' || fail "score differs from eval"
import json, sys
e, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert e["queries"] > 0
for k in ("queries", "scans", "tasks"):
    if e[k] != s[k]:
        sys.exit(f"{k}: eval {json.dumps(e[k])[:400]} vs score {json.dumps(s[k])[:400]}")
print("score == eval on", e["queries"], "queries")
EOF
  grep -q "PRL ceiling" "$dir/score.md" || fail "score's tables lack the PRL ceiling"

  # serve: the same model behind the backend protocol answers as eval did, from the dataroot
  # path and from inline points alike, and names errors without stopping.
  "$PY" - "$BIN" "$dir/sim" "$dir/qa.jsonl" "$dir/eval_traces.jsonl" <<'EOF' || fail "serve"
import base64, json, subprocess, sys
bin_, root, qa, traces = sys.argv[1:5]
recs = {r["id"]: r for r in map(json.loads, open(qa))}
evald = [t for t in map(json.loads, open(traces)) if t.get("kind") != "scan" and t["answer_text"].endswith("<loc>")][:3]
reqs = [{"id": 0, "op": "hello"}]
for k, t in enumerate(evald):
    r = recs[t["qa_id"]]
    pts = base64.b64encode(open(f"{root}/{r['lidar_path']}", "rb").read()).decode()
    reqs.append({"id": f"p{k}", "op": "answer", "sample": {"token": r["sample_token"], "lidar_path": r["lidar_path"]},
                 "question": r["question"], "qa_id": r["id"]})
    reqs.append({"id": f"i{k}", "op": "answer", "sample": {"token": r["sample_token"] + "-inline", "points": pts,
                 "num_fields": 5}, "question": r["question"], "qa_id": r["id"]})
reqs.append({"id": 9, "op": "answer", "sample": {"token": "t"}, "question": "x"})
text = "".join(json.dumps(q) + "\n" for q in reqs) + "garbage\n"
out = subprocess.run([bin_, "serve", "--dataroot", root], input=text, capture_output=True, text=True,
                     timeout=120).stdout.splitlines()
rep = [json.loads(l) for l in out]
assert len(rep) == len(reqs) + 1, out
assert rep[0]["ok"] and rep[0]["protocol"] == 1 and rep[0]["variant"], rep[0]
assert evald, "no coordinate answer in eval's traces"
for k, t in enumerate(evald):
    for got in (rep[1 + 2 * k], rep[2 + 2 * k]):
        assert got["ok"], got
        g = got["trace"]
        for f in ("answer_text", "pred_class", "pred_xy", "j_star", "p_coarse"):
            assert g[f] == t[f], (f, g[f], t[f])
assert rep[-2] == {"id": 9, "ok": False, "error": "sample: expected lidar_path or points"}, rep[-2]
assert not rep[-1]["ok"] and rep[-1]["id"] is None
print("serve == eval on", len(evald), "answers (path and inline points)")
EOF
fi

# --- the Python writer: a geometric baseline ----------------------------------------------
"$PY" "$SRC/examples/geometric_baseline.py" --dataroot "$dir/sim" --qa "$dir/qa.jsonl" \
  --out "$dir/geo.jsonl" >/dev/null || fail "the geometric baseline failed"
out=$("$BIN" check-traces --traces "$dir/geo.jsonl" --qa "$dir/qa.jsonl" --dataroot "$dir/sim") ||
  fail "check-traces on the baseline's traces: $out"
[[ $have_jsonschema -eq 1 ]] && schema_check "$dir/geo.jsonl"
# The same baseline as a live backend (--serve) answers each question as its traces file does.
"$PY" - "$PY" "$SRC/examples/geometric_baseline.py" "$dir/sim" "$dir/qa.jsonl" "$dir/geo.jsonl" <<'EOF' ||
import json, subprocess, sys
py, script, root, qa, traces = sys.argv[1:6]
recs = list(map(json.loads, open(qa)))
batch = {t["qa_id"]: t for t in map(json.loads, open(traces)) if t.get("kind") != "scan"}
reqs = [{"id": 0, "op": "hello"}] + [
    {"id": k + 1, "op": "answer", "sample": {"token": r["sample_token"], "lidar_path": r["lidar_path"]},
     "question": r["question"], "qa_id": r["id"]} for k, r in enumerate(recs)]
out = subprocess.run([py, script, "--dataroot", root, "--serve"], input="".join(json.dumps(q) + "\n" for q in reqs),
                     capture_output=True, text=True, timeout=240).stdout.splitlines()
rep = [json.loads(l) for l in out]
assert len(rep) == len(reqs) and rep[0]["name"] == "geometric_baseline", out[:2]
for r, q, got in zip(recs, reqs[1:], rep[1:]):
    assert got["ok"] and got["id"] == q["id"], got
    t, b = got["trace"], batch[r["id"]]
    for f in ("answer_text", "pred_class", "pred_xy", "j_star", "p_coarse"):
        assert t[f] == b[f], (r["id"], f, t[f], b[f])
print("geometric_baseline --serve == its traces file on", len(recs), "questions")
EOF
  fail "the baseline as a backend (--serve)"
"$BIN" score --traces "$dir/geo.jsonl" --qa "$dir/qa.jsonl" --dataroot "$dir/sim" --out "$dir/geo_score.json" \
  >/dev/null || fail "score on the baseline's traces exited $?"
"$PY" - "$dir/geo_score.json" "$dir/qa.jsonl" "$dir/geo.jsonl" <<'EOF' || fail "the baseline's score"
import json, math, sys
# score's accuracies equal the ones computed here from the traces' p^ and the QA targets.
s = json.load(open(sys.argv[1]))
recs = {r["id"]: r for r in map(json.loads, open(sys.argv[2]))}
traces = [t for t in map(json.loads, open(sys.argv[3])) if t.get("kind") != "scan"]
assert s["queries"] == len(recs) == len(traces), (s["queries"], len(recs), len(traces))
for task in ("localization", "single_step", "multi_step"):
    ts = [t for t in traces if recs[t["qa_id"]]["task"] == task]
    n = len(ts)
    assert s["tasks"][task]["n"] == n and "failures" in s["tasks"][task], (task, s["tasks"][task])
    for key, r in (("acc_0.5m", 0.5), ("acc_1m", 1.0), ("acc_2m", 2.0)):
        hits = sum(1 for t in ts if t["pred_xy"] and math.dist(t["pred_xy"], recs[t["qa_id"]]["target"]["xy"]) <= r)
        assert abs(s["tasks"][task][key] - 100.0 * hits / max(n, 1)) < 1e-9, (task, key, s["tasks"][task][key], hits, n)
EOF
id=$(python3 -c 'import json,sys
for l in open(sys.argv[1]):
    r = json.loads(l)
    if r["task"] == "multi_step": print(r["id"]); break' "$dir/qa.jsonl")
[[ -n $id ]] || fail "no multi_step record to render"
"$BIN" render --dataroot "$dir/sim" --qa "$dir/qa.jsonl" --id "$id" --traces "$dir/geo.jsonl" --figure composite \
  --size 512 --out "$dir/geo.png" >/dev/null || fail "render of a baseline trace exited $?"
[[ -s $dir/geo.png ]] || fail "render wrote no PNG"
[[ -n ${SL_TRACES_FIGURE:-} ]] && cp "$dir/geo.png" "$SL_TRACES_FIGURE"

# Outputs never replace inputs: score onto the QA file, --expand onto the traces.
before=$(md5sum < "$dir/qa.jsonl")
"$BIN" score --traces "$dir/geo.jsonl" --qa "$dir/qa.jsonl" --out "$dir/qa.jsonl" >/dev/null 2>&1 &&
  fail "score --out onto the QA file was not refused"
[[ $(md5sum < "$dir/qa.jsonl") == "$before" ]] || fail "score changed its QA input"
"$BIN" check-traces --traces "$dir/geo.jsonl" --expand "$dir/geo.jsonl" >/dev/null 2>&1 &&
  fail "check-traces --expand onto its input was not refused"
"$BIN" check-traces --traces "$dir/geo.jsonl" --expand "$dir/flat.jsonl" >/dev/null || fail "--expand exited $?"
[[ $(grep -c '"tokens"' "$dir/flat.jsonl") -eq $(grep -vc '"kind":"scan"' "$dir/geo.jsonl") ]] ||
  fail "--expand did not write one self-contained record per question"

# --- malformed traces -----------------------------------------------------------------------
# Each case edits the first question record (line 2) of the baseline's file in one way.
expect_problem() {  # name, python expression on the record r, expected message prefix (regex)
  python3 - "$dir/geo.jsonl" "$dir/bad.jsonl" "$2" <<'EOF' || fail "$1: could not build the case"
import json, sys
lines = open(sys.argv[1]).read().splitlines()
r = json.loads(lines[1])
exec(sys.argv[3])
lines[1] = r if isinstance(r, str) else json.dumps(r)
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
EOF
  out=$("$BIN" check-traces --traces "$dir/bad.jsonl" --qa "$dir/qa.jsonl" 2>/dev/null)
  rc=$?
  [[ $rc -eq 1 ]] || fail "$1: expected exit 1, got $rc"
  grep -qE "^$dir/bad.jsonl:2: $3" <<<"$out" || fail "$1: expected '$3', got: $out"
}
expect_problem "missing field" 'del r["answer_text"]' "answer_text: present \(a required field\)"
expect_problem "wrong type" 'r["fallback"] = "no"' "fallback: true or false, got a string"
expect_problem "NaN" 'r["beta"]["beta"][0] = float("nan")' "beta.beta\[0\]: a finite number, got NaN"
expect_problem "null" 'r["pred_xy"][1] = None' "pred_xy\[1\]: a finite number, got null"
expect_problem "index out of range" 'r["beta"]["index"][0] = 100000' "beta.index\[0\]: an integer in \[0, [0-9]+\], got 100000"
expect_problem "length mismatch" 'r["beta"]["beta"].append(0.0)' "beta.beta: as many entries as beta.index"
expect_problem "unknown id" 'r["qa_id"] = "no/such/id"' "qa_id: the id of a record of the QA file, no record 'no/such/id'"
expect_problem "newer format" 'r["format"] = 3' "format: a format this reader knows \(1 to 2\); this is format 3"
expect_problem "not JSON" 'r = "{\"format\": 2, "' "record: valid JSON"
echo "traces_test: ok"

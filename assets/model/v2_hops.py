"""Where the hop readouts of a traces file landed: hops.py QA.jsonl TRACES.jsonl
For each relational val record with hops: hop 1 within 1 / 2 m of the reference centre,
hop 2 within 1 / 2 m of the intermediate centre."""
import json, math, sys
qa = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    qa[r["id"]] = r
n = {"reference": 0, "intermediate": 0}
hit1 = {"reference": 0, "intermediate": 0}
hit2 = {"reference": 0, "intermediate": 0}
rel = 0
for line in open(sys.argv[2]):
    t = json.loads(line)
    if t.get("kind") == "scan" or "qa_id" not in t:
        continue
    r = qa.get(t["qa_id"])
    if not r or r["task"] not in ("single_step", "multi_step"):
        continue
    rel += 1
    for h in t.get("hops", []):
        obj = r.get(h["role"])
        if not obj or h.get("p_hat") is None:
            continue
        d = math.hypot(h["p_hat"][0] - obj["xy"][0], h["p_hat"][1] - obj["xy"][1])
        n[h["role"]] += 1
        hit1[h["role"]] += d <= 1
        hit2[h["role"]] += d <= 2
print("relational records: %d" % rel)
for k in n:
    if n[k]:
        print("%s hop: %d readouts, %.1f %% within 1 m, %.1f %% within 2 m of the %s" % (k, n[k], 100 * hit1[k] / n[k], 100 * hit2[k] / n[k], k))

#!/usr/bin/env python3
"""Training subset for the ablation: the train records of every k-th train keyframe (sorted
sample tokens) so that N keyframes remain, plus every val record of a second QA file (the
evaluation file with the QA rules' default caps).
usage: subset_qa.py TRAIN_QA.jsonl EVAL_QA.jsonl N OUT.jsonl"""
import json
import sys

train_path, eval_path, n, out_path = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
train = [json.loads(l) for l in open(train_path)]
tokens = sorted({r["sample_token"] for r in train if r["split"] == "train"})
step = max(1, len(tokens) // n)
keep = set(tokens[::step][:n])
with open(out_path, "w") as f:
    for r in train:
        if r["split"] == "train" and r["sample_token"] in keep:
            f.write(json.dumps(r) + "\n")
    for line in open(eval_path):
        if json.loads(line)["split"] == "val":
            f.write(line if line.endswith("\n") else line + "\n")

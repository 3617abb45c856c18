#!/usr/bin/env python3
"""A geometric baseline for SpatialLiDAR-QA with PRL-shaped traces, numpy only.

No learning: point tokens are the non-ground points pooled in 1.2 m BEV cells (a_i = log of
the points in the cell), proposals are NMS seeds over a_i with their r_agg neighbourhoods,
and each question scores the proposals by geometry:
  localization   the nearest proposal to the ego (the class is not looked at);
  single_step    the nearest proposal in the named direction of the reference, 3..20 m away;
  multi_step     the same twice, through the intermediate (two hops in the trace);
  object id      "car" or "pedestrian" by the extent of the tokens near the query point;
  maneuver       "yes" where no token stands in the corridor.
s_j is minus the distance in metres (-50 where the direction does not hold), alpha =
softmax(s / 0.5), and p^ the a-weighted mean of the tokens within r_agg of p_j*.

usage: geometric_baseline.py --dataroot D --qa qa.jsonl --out traces.jsonl [--split val] [--limit N]
       geometric_baseline.py --dataroot D --serve
With --serve it is a live backend (docs/backend.md) on stdin/stdout, e.g. for the studio:
  spatiallidar-studio --dataroot D --qa Q --layout live \
      --backend "python3 examples/geometric_baseline.py --dataroot D --serve"
"""

import argparse
import json
import math
import os
import re
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import spatiallidar_traces as st  # noqa: E402

CELL = 1.2           # m, token cell
MAX_TOKENS = 384
M, R_NMS, R_AGG = 64, 2.0, 2.5
RANGE = 54.0
GROUND_CLEARANCE = 0.3  # m above the lowest points of the scan

COORD = r"\((-?\d+\.\d+), (-?\d+\.\d+)\)"
REL = {"in front of": "front", "behind": "back", "to the left of": "left", "to the right of": "right"}
REL_RE = "|".join(REL)
Q_LOC = re.compile(r"Where is the closest (\w+) to the ego vehicle\?")
Q_ID = re.compile(r"What object is at " + COORD + r"\?")
Q_SINGLE = re.compile(r"What is (" + REL_RE + r") the (\w+) at " + COORD + r"\?")
Q_MULTI = re.compile(r"What is (" + REL_RE + r") the object (" + REL_RE + r") the (\w+) at " + COORD + r"\?")
CORRIDORS = {"continue straight": (-1.75, 1.75, 0, 20), "change lanes to the left": (-5.25, -1.75, -10, 15),
             "change lanes to the right": (1.75, 5.25, -10, 15)}


def load_scan(path):
    pts = np.fromfile(path, dtype=np.float32).reshape(-1, 5)
    keep = (np.abs(pts[:, 0]) <= RANGE) & (np.abs(pts[:, 1]) <= RANGE)
    pts = pts[keep]
    ground = np.percentile(pts[:, 2], 5) if len(pts) else 0.0
    return pts[pts[:, 2] > ground + GROUND_CLEARANCE]


def tokens_of(pts):
    """c (P,2) cell means and a (P) log point counts of the densest MAX_TOKENS cells."""
    cells = np.floor(pts[:, :2] / CELL).astype(np.int64)
    keys, inverse, counts = np.unique(cells, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    sums = np.zeros((len(keys), 2))
    np.add.at(sums, inverse, pts[:, :2])
    c = (sums / counts[:, None]).astype(np.float32)
    a = np.log(counts.astype(np.float32))
    order = np.argsort(-counts, kind="stable")[:MAX_TOKENS]
    return c[order], a[order]


def proposals_of(c, a):
    """Seeds o (M,2) by NMS over a, centres p_j = sum softmax(a) c over N(j), member counts."""
    seeds = []
    for i in np.argsort(-a, kind="stable"):
        if all(np.hypot(*(c[i] - c[j])) > R_NMS for j in seeds):
            seeds.append(i)
        if len(seeds) == M:
            break
    o = c[seeds]
    p, members = [], []
    for s in o:
        n = np.hypot(c[:, 0] - s[0], c[:, 1] - s[1]) <= R_AGG
        w = np.exp(a[n] - a[n].max())
        p.append((w[:, None] * c[n]).sum(0) / w.sum())
        members.append(int(n.sum()))
    return o, np.array(p, dtype=np.float32), members


def relation_holds(d, rel):
    dx, dy = d[..., 0], d[..., 1]
    return {"front": (dy > 0) & (dy >= 3 * np.abs(dx)), "back": (dy < 0) & (-dy >= 3 * np.abs(dx)),
            "right": (dx > 0) & (dx >= 3 * np.abs(dy)), "left": (dx < 0) & (-dx >= 3 * np.abs(dy))}[rel]


def softmax(x, t=1.0):
    e = np.exp((x - x.max()) / t)
    return e / e.sum()


class Scan:
    def __init__(self, token, path):
        self.token = token
        self.c, self.a = tokens_of(load_scan(path))
        self.o, self.p, self.members = proposals_of(self.c, self.a)

    def retrieve(self, s):
        """alpha, j*, p~, N_ref, beta and p^ for proposal scores s (M)."""
        alpha = softmax(s, 0.5)
        j = int(np.argmax(s))
        p_coarse = (alpha[:, None] * self.p).sum(0)
        ref = np.nonzero(np.hypot(self.c[:, 0] - self.p[j, 0], self.c[:, 1] - self.p[j, 1]) <= R_AGG)[0]
        beta = softmax(self.a[ref])
        p_hat = (beta[:, None] * self.c[ref]).sum(0)
        return alpha, j, p_coarse, ref, beta, p_hat

    def in_direction(self, origin, rel):
        d = self.p - np.asarray(origin, dtype=np.float32)
        dist = np.hypot(d[:, 0], d[:, 1])
        ok = relation_holds(d, rel) & (dist >= 3) & (dist <= 20)
        return np.where(ok, -dist, -50.0 - dist).astype(np.float32)


def answer(scan, rec, model="geometric_baseline"):
    q = rec["question"]
    t0 = time.perf_counter()
    out = dict(model=model, variant="geometric", answer_text="", pred_class=None)
    hops = []
    s = None
    if m := Q_LOC.fullmatch(q):
        s = -np.hypot(scan.p[:, 0], scan.p[:, 1]).astype(np.float32)
        out["answer_text"] = "<loc>"
    elif m := Q_SINGLE.fullmatch(q):
        s = scan.in_direction((float(m[3]), float(m[4])), REL[m[1]])
        out.update(answer_text="car <loc>", pred_class="car")
    elif m := Q_MULTI.fullmatch(q):
        s1 = scan.in_direction((float(m[4]), float(m[5])), REL[m[2]])
        a1, j1, _, _, _, mid = scan.retrieve(s1)
        top = np.argsort(-a1, kind="stable")[:3]
        hops.append(st.hop(j1, top, a1[top], mid, role="intermediate"))
        s = scan.in_direction(mid, REL[m[1]])
        out.update(answer_text="car <loc>", pred_class="car")
    elif m := Q_ID.fullmatch(q):
        x, y = float(m[1]), float(m[2])
        near = scan.c[np.hypot(scan.c[:, 0] - x, scan.c[:, 1] - y) <= 3.0]
        extent = float(np.ptp(near, axis=0).max()) if len(near) > 1 else 0.0
        cls = "car" if extent >= 1.5 else "pedestrian"
        out.update(answer_text=cls, pred_class=cls)
    else:
        for what, (x0, x1, y0, y1) in CORRIDORS.items():
            if what in q:
                inside = (scan.c[:, 0] >= x0) & (scan.c[:, 0] <= x1) & (scan.c[:, 1] >= y0) & (scan.c[:, 1] <= y1)
                out["answer_text"] = "no" if inside.any() else "yes"
    lm_ms = (time.perf_counter() - t0) * 1e3
    if s is None:
        return out, lm_ms
    alpha, j, p_coarse, ref, beta, p_hat = scan.retrieve(s)
    if hops:
        top = np.argsort(-alpha, kind="stable")[:3]
        hops.append(st.hop(j, top, alpha[top], p_hat, role="target"))
    out.update(pred_xy=p_hat, s=s, alpha=alpha, j_star=j, p_coarse=p_coarse, beta_index=ref, beta=beta,
               hops=hops or None)
    return out, lm_ms


def serve(dataroot):
    """The backend protocol: each answer is one self-contained trace record of the sample's scan."""
    scans = {}

    def scan_of(sample):
        token = sample["token"]
        if token not in scans:
            if "lidar_path" not in sample:
                raise ValueError("sample.lidar_path: this backend reads the scan from --dataroot")
            t0 = time.perf_counter()
            scans.clear()  # one scan at a time, as the protocol's encode means
            scans[token] = (Scan(token, os.path.join(dataroot, sample["lidar_path"])), (time.perf_counter() - t0) * 1e3)
        return scans[token]

    def answer_fn(sample, question, qa_id):
        scan, enc_ms = scan_of(sample)
        out, lm_ms = answer(scan, {"question": question})
        if "s" in out:  # PRL ran: the proposals with their scores
            out.update(proposals_o=scan.o, proposals_p=scan.p, members=scan.members)
        return st.record(qa_id, sample_token=scan.token, tokens_c=scan.c, tokens_a=scan.a, prl=(R_AGG, R_NMS, M),
                         timing_ms={"encoder": enc_ms, "lm": lm_ms}, **out)

    st.serve(answer_fn, name="geometric_baseline", variant="geometric", encode_fn=scan_of)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataroot", required=True)
    ap.add_argument("--qa")
    ap.add_argument("--out")
    ap.add_argument("--split", default="all", choices=["train", "val", "all"])
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--serve", action="store_true", help="answer backend-protocol requests on stdin/stdout")
    args = ap.parse_args()
    if args.serve:
        return serve(args.dataroot)
    if not args.qa or not args.out:
        ap.error("--qa and --out are required (or --serve)")
    records = []
    with open(args.qa, encoding="utf-8") as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                if args.split == "all" or r["split"] == args.split:
                    records.append(r)
    if args.limit:
        records = records[:args.limit]
    by_scan = {}
    for r in records:
        by_scan.setdefault(r["sample_token"], []).append(r)
    with st.TraceWriter(args.out, inputs=[args.qa]) as w:
        for token, recs in by_scan.items():
            t0 = time.perf_counter()
            scan = Scan(token, os.path.join(args.dataroot, recs[0]["lidar_path"]))
            enc_ms = (time.perf_counter() - t0) * 1e3
            block = w.scan(token, tokens_c=scan.c, tokens_a=scan.a, proposals_o=scan.o, proposals_p=scan.p,
                           members=scan.members, prl=(R_AGG, R_NMS, M))
            for r in recs:
                out, lm_ms = answer(scan, r)
                w.question(block, r["id"], timing_ms={"encoder": enc_ms, "lm": lm_ms}, **out)
    print(f"geometric_baseline: {len(records)} traces on {len(by_scan)} scans -> {args.out}")


if __name__ == "__main__":
    main()

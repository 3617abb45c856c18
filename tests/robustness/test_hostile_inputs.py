#!/usr/bin/env python3
"""Hostile-input matrix: drives the real `spatiallidar` CLI with broken, hostile and
self-destructive arguments, one class of attack at a time, and checks that every case

  * ends by itself (a wall-clock timeout) within bounded memory (RLIMIT_AS) and CPU,
  * exits 0, 1 or 2, never by a signal,
  * says what it expects on stderr (file, line, field), and
  * changes no input file: every file it may read is checksummed before and after.

usage: test_hostile_inputs.py --cli build/app/cli/spatiallidar [--keep]
SL_ROBUSTNESS_NO_MEMORY_LIMIT=1 drops the address-space limit (ASan reserves terabytes).
"""
import argparse
import hashlib
import json
import math
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

TIMEOUT_S = 120
MEMORY_BYTES = 6 << 30
FAILURES = []
COUNTS = {}


def limits():
    if not os.environ.get("SL_ROBUSTNESS_NO_MEMORY_LIMIT"):
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
    resource.setrlimit(resource.RLIMIT_CPU, (TIMEOUT_S * 2, TIMEOUT_S * 2))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run(cli, args, cwd, extra_limits=None):
    def pre():
        limits()
        if extra_limits:
            extra_limits()
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t = time.time()
    try:
        p = subprocess.run([cli] + args, cwd=cwd, capture_output=True, text=True, errors="replace",
                           timeout=TIMEOUT_S, preexec_fn=pre, env=env)
    except subprocess.TimeoutExpired:
        return None, "", time.time() - t
    return p.returncode, p.stdout + p.stderr, time.time() - t


def case(klass, name, cli, args, cwd, expect_rc, expect_text=(), absent=(), extra_limits=None):
    """expect_rc: an int or a set of allowed exit codes (all < 128: never a signal)."""
    COUNTS[klass] = COUNTS.get(klass, 0) + 1
    rc, out, secs = run(cli, args, cwd, extra_limits)
    allowed = expect_rc if isinstance(expect_rc, set) else {expect_rc}
    problems = []
    if rc is None:
        problems.append(f"did not end within {TIMEOUT_S} s")
    elif rc < 0 or rc >= 128:
        problems.append(f"ended by signal {-rc if rc < 0 else rc - 128}")
    elif rc not in allowed:
        problems.append(f"exit {rc}, expected {sorted(allowed)}")
    for t in expect_text:
        if t not in out:
            problems.append(f"output lacks {t!r}")
    for path in absent:
        if os.path.lexists(os.path.join(cwd, path)):
            problems.append(f"{path} exists")
    status = "ok" if not problems else "FAIL"
    print(f"[{status}] {klass}: {name} (exit {rc}, {secs:.1f} s)")
    if problems:
        FAILURES.append(f"{klass}: {name}: {'; '.join(problems)}\n    {' '.join(args)}\n    {out.strip()[-600:]}")


def checksums(root):
    sums = {}
    for d, _, files in os.walk(root):
        for f in files:
            p = os.path.join(d, f)
            if os.path.islink(p) or not os.path.isfile(p):
                continue
            with open(p, "rb") as fh:
                sums[os.path.relpath(p, root)] = hashlib.sha256(fh.read()).hexdigest()
    return sums


def fnv1a(data):
    h = 1469598103934665603
    for b in data:
        h ^= b
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def checkpoint_parts(data):
    """(header dict, tensor bytes, optimiser bytes) of a checkpoint file."""
    pos = 12
    (hlen,) = struct.unpack_from("<Q", data, pos)
    header = json.loads(data[pos + 8:pos + 8 + hlen])
    pos += 8 + hlen
    (blen,) = struct.unpack_from("<Q", data, pos)
    body = data[pos + 8:pos + 8 + blen]
    pos += 8 + blen
    (olen,) = struct.unpack_from("<Q", data, pos)
    return header, body, data[pos + 8:pos + 8 + olen]


def pack_checkpoint(header, body, opt):
    h = json.dumps(header).encode()
    out = b"SLLMCKPT" + struct.pack("<I", 1) + struct.pack("<Q", len(h)) + h
    out += struct.pack("<Q", len(body)) + body + struct.pack("<Q", len(opt)) + opt
    return out + struct.pack("<Q", fnv1a(out))


def write(path, data, mode="w"):
    with open(path, mode) as f:
        f.write(data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    cli = os.path.abspath(a.cli)
    w = tempfile.mkdtemp(prefix="sl_hostile_")
    try:
        return matrix(cli, os.path.abspath(a.checkpoint), w)
    finally:
        if a.keep:
            print("kept", w)
        else:
            shutil.rmtree(w, ignore_errors=True)


def matrix(cli, shipped_ckpt, w):
    inp = os.path.join(w, "in")  # every file here is an input; none may change
    os.makedirs(inp)
    sim = os.path.join(inp, "sim")
    rc, out, _ = run(cli, ["sim", "--out", sim, "--scenes", "2", "--frames", "3", "--seed", "5", "--quiet"], w)
    assert rc == 0, out
    qa = os.path.join(inp, "qa.jsonl")
    rc, out, _ = run(cli, ["qa", "--dataroot", sim, "--out", qa], w)
    assert rc == 0, out
    ckpt = os.path.join(inp, "model.ckpt")
    shutil.copyfile(shipped_ckpt, ckpt)
    traces = os.path.join(inp, "traces.jsonl")
    rc, out, _ = run(cli, ["eval", "--dataroot", sim, "--qa", qa, "--checkpoint", ckpt, "--split", "all", "--limit", "6",
                           "--out", os.path.join(w, "report.json"), "--traces", traces, "--quiet"], w)
    assert rc == 0, out
    records = [json.loads(l) for l in open(qa) if l.strip()]
    trace_lines = [json.loads(l) for l in open(traces) if l.strip()]
    grounded = [t for t in trace_lines if t.get("pred_xy") and t.get("p_coarse")] or [t for t in trace_lines if "qa_id" in t]
    tid = grounded[0]["qa_id"]
    scans = sorted(os.listdir(os.path.join(sim, "samples", "LIDAR_TOP")))
    scan0 = os.path.join(sim, "samples", "LIDAR_TOP", scans[0])
    tables = os.path.join(sim, "v1.0-sim")
    os.symlink(qa, os.path.join(w, "qa_link.jsonl"))
    os.link(os.path.join(tables, "sample.json"), os.path.join(w, "sample_hard.json"))
    os.mkfifo(os.path.join(w, "fifo"))
    os.makedirs(os.path.join(w, "folder"))

    # Hostile variants of the inputs, each in its own file (also checksummed).
    bad = os.path.join(inp, "bad")
    os.makedirs(bad)
    def qa_variant(name, edit):
        lines = [json.dumps(r) for r in records]
        lines = edit(lines)
        write(os.path.join(bad, name), "\n".join(lines) + "\n")
        return os.path.join(bad, name)
    qa_dup = qa_variant("dup.jsonl", lambda l: l + [l[0]])
    qa_inf = qa_variant("inf.jsonl", lambda l: l[:2] + [l[2].replace('"query_xy": null', '"query_xy": [1e999, 0]')
                                                        if '"query_xy": null' in l[2] else
                                                        l[2].replace('"feasible":', '"query_xy": [1e999, 0], "feasible":')] + l[3:])
    qa_str = qa_variant("str.jsonl", lambda l: [json.dumps(dict(records[0], target=dict(records[0]["target"] or
                                                {"class": "car", "annotation_token": "x"}, xy=["3", 4])))] + l[1:])
    qa_empty_q = qa_variant("emptyq.jsonl", lambda l: [json.dumps(dict(records[0], question="   "))] + l[1:])
    def trace_variant(name, field, value):
        ts = [dict(t) for t in trace_lines]
        for t in ts:
            if t.get("qa_id") == tid:  # scan blocks (format 2) have no qa_id
                t[field] = value
        write(os.path.join(bad, name), "".join(json.dumps(t) + "\n" for t in ts))
        return os.path.join(bad, name)
    traces_png = os.path.join(bad, "traces.png")  # a traces file whose name a figure could have
    write(traces_png, open(traces).read())
    tr_huge = trace_variant("huge_pred.jsonl", "pred_xy", [1e30, -3e38])
    tr_far = trace_variant("far_coarse.jsonl", "p_coarse", [3e38, 3e38])
    tr_mid = trace_variant("mid_pred.jsonl", "pred_xy", [4e6, 7e5])
    recipe_big = os.path.join(bad, "recipe.json")
    write(recipe_big, json.dumps({"figure": "qa", "extent_m": 1e9}))

    pcd_dir = os.path.join(bad, "pcd")
    os.makedirs(pcd_dir)
    write(os.path.join(pcd_dir, "empty.pcd"), "")
    write(os.path.join(pcd_dir, "garbage.pcd"), bytes(range(256)) * 40, "wb")
    hdr = "VERSION 0.7\nFIELDS x y z\nSIZE {s} {s} {s}\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {n}\nHEIGHT 1\nPOINTS {n}\nDATA binary\n"
    write(os.path.join(pcd_dir, "double.pcd"), hdr.format(s=8, n=2).encode() + struct.pack("<6d", 1, 2, 3, 4, 5, 6), "wb")
    write(os.path.join(pcd_dir, "short.pcd"), hdr.format(s=4, n=1000000).encode() + b"\0" * 48, "wb")

    ck_header, ck_body, ck_opt = checkpoint_parts(open(ckpt, "rb").read())
    def ckpt_variant(name, edit_header=None, edit_body=None):
        h = json.loads(json.dumps(ck_header))
        body = bytearray(ck_body)
        if edit_header:
            edit_header(h)
        if edit_body:
            edit_body(body)
        write(os.path.join(bad, name), pack_checkpoint(h, bytes(body), ck_opt), "wb")
        return os.path.join(bad, name)
    ck_heads = ckpt_variant("heads0.ckpt", lambda h: h["config"].update(lm_heads=0))
    ck_neg = ckpt_variant("neg.ckpt", lambda h: h["tensors"][0].update(shape=[-4, -8]))
    ck_ovf = ckpt_variant("ovf.ckpt", lambda h: h["tensors"][0].update(shape=[2**62, 2**62]))
    ck_nan = ckpt_variant("nan.ckpt", edit_body=lambda b: b.__setitem__(slice(8, 12), struct.pack("<f", math.nan)))
    ck_width = ckpt_variant("wide.ckpt", lambda h: h["config"].update(d_model=2048, lm_layers=64))

    # Datasets with damage: duplicate rows, a NaN point, a table that is a folder.
    dup_root = os.path.join(bad, "dup_sim")
    shutil.copytree(sim, dup_root)
    samples = json.load(open(os.path.join(dup_root, "v1.0-sim", "sample.json")))
    json.dump(samples + [samples[0]], open(os.path.join(dup_root, "v1.0-sim", "sample.json"), "w"))
    poses = json.load(open(os.path.join(dup_root, "v1.0-sim", "ego_pose.json")))
    json.dump(poses + [dict(poses[0], translation=[999.0, 999.0, 0.0])],
              open(os.path.join(dup_root, "v1.0-sim", "ego_pose.json"), "w"))
    nan_root = os.path.join(bad, "nan_sim")
    shutil.copytree(sim, nan_root)
    nan_scan = os.path.join(nan_root, "samples", "LIDAR_TOP", scans[0])
    data = bytearray(open(nan_scan, "rb").read())
    data[20:24] = struct.pack("<f", math.nan)
    write(nan_scan, bytes(data), "wb")
    dir_root = os.path.join(bad, "dir_sim")
    shutil.copytree(sim, dir_root)
    os.remove(os.path.join(dir_root, "v1.0-sim", "scene.json"))
    os.makedirs(os.path.join(dir_root, "v1.0-sim", "scene.json"))
    big_report = os.path.join(bad, "big_report.json")
    write(big_report, '{"checkpoint": "c", "queries": 1e999}\n')
    dev_root = os.path.join(bad, "dev_sim")  # a table that is an endless device
    shutil.copytree(sim, dev_root)
    os.remove(os.path.join(dev_root, "v1.0-sim", "sample_data.json"))
    os.symlink("/dev/zero", os.path.join(dev_root, "v1.0-sim", "sample_data.json"))

    before = checksums(inp)
    ev = ["eval", "--dataroot", sim, "--qa", qa, "--checkpoint", ckpt, "--split", "all", "--quiet"]

    # 1. Outputs never destroy inputs.
    k = "1 outputs"
    case(k, "eval --out the QA file", cli, ev + ["--out", qa], w, 1, ["is an input"])
    case(k, "eval --out a symlink to the QA file", cli, ev + ["--out", "qa_link.jsonl"], w, 1, ["the input"])
    case(k, "eval --out the checkpoint", cli, ev + ["--out", ckpt], w, 1, ["is an input"])
    case(k, "eval --out a folder", cli, ev + ["--out", "folder"], w, 1, ["folder"])
    case(k, "eval --out a FIFO", cli, ev + ["--out", "fifo"], w, 1, ["FIFO"])
    case(k, "eval --out a device", cli, ev + ["--out", "/dev/null"], w, 1, ["character device"])
    case(k, "eval --out and --md the same", cli, ev + ["--out", "r.json", "--md", "./r.json"], w, 1, ["same file"])
    case(k, "qa --out a table of the dataroot", cli, ["qa", "--dataroot", sim, "--out",
                                                      os.path.join(tables, "sample.json")], w, 1, ["is an input"])
    case(k, "qa --out a hard link to a table", cli, ["qa", "--dataroot", sim, "--out", "sample_hard.json"], w, 1,
         ["sample.json"])
    case(k, "qa --out in a missing folder", cli, ["qa", "--dataroot", sim, "--out", "nowhere/qa.jsonl"], w, 1,
         ["does not exist"])
    case(k, "render --out the traces", cli, ["render", "--dataroot", sim, "--qa", qa, "--traces", traces, "--id", tid,
                                             "--figure", "qa", "--out", traces], w, 2, ["unknown figure extension"])
    case(k, "render --out the traces, named .png", cli, ["render", "--dataroot", sim, "--qa", qa, "--traces",
                                                         traces_png, "--id", tid, "--figure", "qa", "--out",
                                                         traces_png], w, 1, ["is an input"])
    case(k, "export-vtp --out the scan", cli, ["export-vtp", "--dataroot", sim, "--out", scan0], w, 1, ["is an input"])
    os.symlink(os.path.join(inp, "qa.jsonl"), os.path.join(w, "planted.jsonl.tmp"))
    case(k, "qa --out beside a symlink planted at <out>.tmp", cli, ["qa", "--dataroot", sim, "--out", "planted.jsonl"],
         w, 0)
    ignore_xfsz = lambda: (signal.signal(signal.SIGXFSZ, signal.SIG_IGN),
                           resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096)))
    case(k, "qa --out on a full disk (RLIMIT_FSIZE)", cli, ["qa", "--dataroot", sim, "--out", "full.jsonl"], w, 1,
         ["write failed"], absent=["full.jsonl"], extra_limits=ignore_xfsz)
    leftovers = [f for f in os.listdir(w) if f.endswith(".tmp") and f != "planted.jsonl.tmp"]
    if leftovers:
        FAILURES.append(f"{k}: temp files left behind: {leftovers}")

    # 2. Trace and flag values do not crash or hang the renderer.
    k = "2 renderer"
    r = ["render", "--dataroot", sim, "--qa", qa, "--id", tid, "--size", "256"]
    for fig in ("qa", "composite"):
        case(k, f"{fig} figure, pred_xy 1e30 / -3e38", cli, r + ["--traces", tr_huge, "--figure", fig, "--out",
                                                                f"huge_{fig}.png"], w, {0, 1})
        case(k, f"{fig} figure, p_coarse 3e38", cli, r + ["--traces", tr_far, "--figure", fig, "--out",
                                                         f"far_{fig}.png"], w, {0, 1})
        case(k, f"{fig} figure, pred_xy 4e6 (finite, far off)", cli, r + ["--traces", tr_mid, "--figure", fig, "--out",
                                                                         f"mid_{fig}.png"], w, {0, 1})
    for ext in ("inf", "1e999", "nan", "-5", "1e9"):
        case(k, f"--extent {ext}", cli, r + ["--figure", "scene", "--extent", ext, "--out", "e.png"], w, 2, ["--extent"])
    case(k, "recipe extent_m 1e9", cli, ["render", "--dataroot", sim, "--recipe", recipe_big, "--id", tid, "--qa", qa,
                                         "--out", "rec.png"], w, 1, ["extent_m"])

    # 3. Third-party readers get only what they can read.
    k = "3 readers"
    for name in ("empty.pcd", "garbage.pcd", "double.pcd", "short.pcd"):
        case(k, f"PCD {name}", cli, ["info", "--dataroot", os.path.join(pcd_dir, name), "--format", "pcd"], w, {0, 1},
             [name])
    for name, path, text in (("lm_heads 0", ck_heads, "lm_heads"), ("negative shape", ck_neg, "sizes must be"),
                             ("overflowing shape", ck_ovf, "runs past"), ("a NaN weight", ck_nan, "must be finite"),
                             ("a huge width", ck_width, "1e8 weights")):
        case(k, f"checkpoint with {name}", cli, ["eval", "--dataroot", sim, "--qa", qa, "--checkpoint", path,
                                                 "--out", "ck.json"], w, 1, [path, text])

    # 4. Bad input is reported, not used silently.
    k = "4 accepted silently"
    case(k, "duplicate sample and ego_pose rows", cli, ["info", "--dataroot", dup_root, "--no-points"], w, 0,
         ["duplicate token", "sample.json", "ego_pose.json"])
    case(k, "duplicate QA id", cli, ev[:4] + [qa_dup] + ev[5:] + ["--out", "d.json"], w, 1, ["dup.jsonl:", "unique id"])
    case(k, "a NaN point skips its keyframe", cli, ["eval", "--dataroot", nan_root, "--qa", qa, "--checkpoint", ckpt,
                                                    "--split", "all", "--out", "nan.json", "--quiet"], w, 0,
         ["keyframe skipped", "field 'x'"])
    case(k, "an empty question", cli, ev[:4] + [qa_empty_q] + ev[5:] + ["--out", "q.json"], w, 1,
         ["emptyq.jsonl:1", "'question'"])
    case(k, "ask an empty question", cli, ["ask", "--dataroot", sim, "--checkpoint", ckpt, "--sample",
                                           records[0]["sample_token"], "  "], w, 2, ["empty"])

    # 6. Every parse error names the file and line.
    k = "6 messages"
    case(k, "a table that is a folder", cli, ["info", "--dataroot", dir_root], w, 1, ["scene.json", "is a folder"])
    case(k, "1e999 in QA", cli, ev[:4] + [qa_inf] + ev[5:] + ["--out", "i.json"], w, 1, ["inf.jsonl:3"])
    case(k, "a string where a QA number belongs", cli, ev[:4] + [qa_str] + ev[5:] + ["--out", "s.json"], w, 1,
         ["str.jsonl:1", "target.xy"])
    case(k, "1e999 in a shard report", cli, ["merge-reports", "--out", "m.json", big_report], w, 1,
         ["big_report.json", "not JSON"])
    # Inputs that never end: a device is refused by name before anything reads it.
    case(k, "--qa /dev/zero", cli, ev[:4] + ["/dev/zero"] + ev[5:] + ["--out", "z.json"], w, 1,
         ["/dev/zero", "character device"])
    case(k, "--traces /dev/zero", cli, ["check-traces", "--traces", "/dev/zero"], w, 1, ["/dev/zero", "character device"])
    case(k, "--checkpoint /dev/zero", cli, ev[:6] + ["/dev/zero"] + ev[7:] + ["--out", "c.json"], w, 1,
         ["/dev/zero", "character device"])
    case(k, "--recipe /dev/urandom", cli, ["render", "--dataroot", sim, "--recipe", "/dev/urandom", "--out", "u.png"],
         w, 1, ["/dev/urandom", "character device"])
    case(k, "a table that is /dev/zero", cli, ["info", "--dataroot", dev_root], w, 1,
         ["sample_data.json", "character device"])

    after = checksums(inp)
    changed = sorted(p for p in set(before) | set(after) if before.get(p) != after.get(p))
    if changed:
        FAILURES.append(f"input files changed: {changed}")
    print("cases per class:", ", ".join(f"{c}: {n}" for c, n in sorted(COUNTS.items())))
    print(f"{len(before)} input files checksummed before and after: {'unchanged' if not changed else 'CHANGED'}")
    if FAILURES:
        print("\nFAILURES:\n" + "\n".join(FAILURES))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

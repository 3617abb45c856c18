"""Write SpatialLiDAR traces (docs/traces.md, format 2) from your own model, and serve it.

Standard library only. Arrays may be plain lists or numpy arrays (anything with .tolist()).

    import spatiallidar_traces as st
    with st.TraceWriter("traces.jsonl") as w:
        scan = w.scan(sample_token, tokens_c=c, tokens_a=a,
                      proposals_o=o, proposals_p=p, members=n, prl=(2.5, 2.0, 96))
        w.question(scan, qa_id, model="mine", variant="baseline", answer_text="<loc>",
                   pred_xy=p_hat, s=s, alpha=alpha, j_star=j, p_coarse=p_tilde,
                   beta_index=idx, beta=beta)

`serve(answer_fn)` runs the model behind the JSON-lines protocol of docs/backend.md.
Check the output with `spatiallidar check-traces --traces traces.jsonl --qa qa.jsonl`.
"""

import base64
import json
import math
import os
import struct
import sys

FORMAT = 2
PROTOCOL = 1


def _plain(x):
    """A list (or scalar) of Python values from a list, tuple or numpy array."""
    return x.tolist() if hasattr(x, "tolist") else x


def _f32(v, field):
    """The float32 value of v as the Python float of its shortest decimal form."""
    v = float(v)
    if not math.isfinite(v):
        raise ValueError(f"{field}: expected a finite number, got {v}")
    f = struct.unpack("f", struct.pack("f", v))[0]
    for digits in range(1, 10):
        s = f"{f:.{digits}g}"
        if struct.unpack("f", struct.pack("f", float(s)))[0] == f:
            return float(s)
    return f


def _floats(x, field, lo=None, hi=None):
    out = []
    for i, v in enumerate(_plain(x)):
        f = _f32(v, f"{field}[{i}]")
        if (lo is not None and f < lo) or (hi is not None and f > hi):
            raise ValueError(f"{field}[{i}]: expected a number in [{lo}, {hi}], got {f}")
        out.append(f)
    return out


def _ints(x, field, lo=None, hi=None):
    out = []
    for i, v in enumerate(_plain(x)):
        if isinstance(v, float) and not v.is_integer():
            raise ValueError(f"{field}[{i}]: expected an integer, got {v}")
        n = int(v)
        if (lo is not None and n < lo) or (hi is not None and n > hi):
            raise ValueError(f"{field}[{i}]: expected an integer in [{lo}, {hi}], got {n}")
        out.append(n)
    return out


def _xy(p, field):
    if p is None:
        return None
    p = _plain(p)
    if len(p) != 2:
        raise ValueError(f"{field}: expected [x, y], got {len(p)} values")
    return [_f32(p[0], f"{field}[0]"), _f32(p[1], f"{field}[1]")]


def _xy_list(x, field):
    return [_xy(p, f"{field}[{i}]") for i, p in enumerate(_plain(x))]


def _prl(prl):
    if prl is None:
        return None
    if isinstance(prl, dict):
        prl = (prl["r_agg"], prl["r_nms"], prl["M"])
    r_agg, r_nms, m = prl
    return {"r_agg": _f32(r_agg, "prl.r_agg"), "r_nms": _f32(r_nms, "prl.r_nms"), "M": int(m)}


def hop(j_star, top_index, top_alpha, p_hat=None, role=""):
    """One retrieval hop: the proposals with the highest alpha (best first), j*, the hop's p^."""
    top_index, top_alpha = _ints(top_index, "top.index", 0), _floats(top_alpha, "top.alpha", 0, 1)
    if len(top_index) != len(top_alpha):
        raise ValueError("hop: top_index and top_alpha must have the same length")
    return {"role": role, "top": {"index": top_index, "alpha": top_alpha}, "j_star": int(j_star),
            "p_hat": _xy(p_hat, "p_hat")}


def _answer(qa_id, model, variant, answer_text, pred_class, pred_xy):
    return {"format": FORMAT, "qa_id": str(qa_id), "model": str(model), "variant": str(variant),
            "answer_text": str(answer_text), "pred_class": pred_class, "pred_xy": _xy(pred_xy, "pred_xy")}


def _tail(rec, n_tokens, n_props, j_star, p_coarse, beta_index, beta, fallback, hops, timing_ms):
    beta_index = _ints(beta_index, "beta.index", 0, n_tokens - 1)
    beta = _floats(beta, "beta.beta", 0, 1)
    if len(beta_index) != len(beta):
        raise ValueError("beta_index and beta must have the same length")
    if not -1 <= int(j_star) < n_props and int(j_star) != -1:
        raise ValueError(f"j_star: expected -1 or an index below {n_props} (the proposals), got {j_star}")
    rec["j_star"] = int(j_star)
    rec["p_coarse"] = _xy(p_coarse, "p_coarse")
    rec["beta"] = {"index": beta_index, "beta": beta}
    rec["fallback"] = bool(fallback)
    if hops:
        rec["hops"] = list(hops)
    t = dict(timing_ms or {})
    rec["timing_ms"] = {k: float(t.get(k, 0.0)) for k in ("encoder", "lm", "prl")}
    return rec


def record(qa_id, model, variant, answer_text, *, pred_class=None, pred_xy=None, tokens_c=(), tokens_a=(),
           proposals_o=(), proposals_p=(), members=(), s=(), alpha=(), j_star=-1, p_coarse=None,
           beta_index=(), beta=(), fallback=False, sample_token=None, prl=None, hops=None, timing_ms=None):
    """A self-contained question record (a dict ready for json.dumps)."""
    rec = _answer(qa_id, model, variant, answer_text, pred_class, pred_xy)
    if sample_token:
        rec["sample_token"] = str(sample_token)
    if prl is not None:
        rec["prl"] = _prl(prl)
    c = _xy_list(tokens_c, "tokens.c")
    rec["tokens"] = {"c": c, "a": _floats(tokens_a, "tokens.a")}
    o, p = _xy_list(proposals_o, "proposals.o"), _xy_list(proposals_p, "proposals.p")
    n, s, alpha = _ints(members, "members", 0, len(c)), _floats(s, "s"), _floats(alpha, "alpha", 0, 1)
    if not len(o) == len(p) == len(n) == len(s) == len(alpha):
        raise ValueError("proposals: o, p, members, s and alpha must have the same length")
    rec["proposals"] = [{"o": o[j], "p": p[j], "s": s[j], "alpha": alpha[j], "members": n[j]} for j in range(len(o))]
    return _tail(rec, len(c), len(o), j_star, p_coarse, beta_index, beta, fallback, hops, timing_ms)


class TraceWriter:
    """Writes a traces file in the scan-block form; the file appears complete or not at all.
    `inputs` are files the traces must not replace (the QA file, say)."""

    def __init__(self, path, inputs=()):
        for i in inputs:
            if os.path.exists(path) and os.path.exists(i) and os.path.samefile(path, i):
                raise ValueError(f"{path}: is the input {i}; write the traces to another file")
        self.path = path
        self._tmp = f"{path}.{os.getpid()}.tmp"
        self._f = open(self._tmp, "x", encoding="utf-8")
        self._scans = {}  # block id -> (number of tokens, number of proposals)

    def _line(self, obj):
        self._f.write(json.dumps(obj, separators=(",", ":"), allow_nan=False) + "\n")

    def scan(self, sample_token, *, tokens_c, tokens_a=(), proposals_o=(), proposals_p=(), members=(), prl=None,
             block_id=None):
        """Writes one scan block (tokens and the query-independent proposals) and returns its id."""
        block_id = str(block_id or sample_token)
        if block_id in self._scans:
            raise ValueError(f"scan block '{block_id}' was written already")
        c = _xy_list(tokens_c, "tokens.c")
        a = _floats(tokens_a, "tokens.a")
        if a and len(a) != len(c):
            raise ValueError("tokens_a must be empty or as long as tokens_c")
        o, p = _xy_list(proposals_o, "proposals.o"), _xy_list(proposals_p, "proposals.p")
        n = _ints(members, "proposals.members", 0, len(c))
        if not len(o) == len(p) == len(n):
            raise ValueError("proposals_o, proposals_p and members must have the same length")
        blk = {"format": FORMAT, "kind": "scan", "id": block_id, "sample_token": str(sample_token)}
        if prl is not None:
            blk["prl"] = _prl(prl)
        blk["tokens"] = {"c": c, "a": a}
        blk["proposals"] = {"o": o, "p": p, "members": n}
        self._line(blk)
        self._scans[block_id] = (len(c), len(o))
        return block_id

    def question(self, scan, qa_id, *, model, variant, answer_text, pred_class=None, pred_xy=None, s=None,
                 alpha=None, j_star=-1, p_coarse=None, beta_index=(), beta=(), fallback=False, hops=None,
                 timing_ms=None):
        """Writes one question record on a scan block returned by scan(); s and alpha per proposal."""
        if scan not in self._scans:
            raise ValueError(f"no scan block '{scan}' in this file")
        n_tokens, n_props = self._scans[scan]
        rec = _answer(qa_id, model, variant, answer_text, pred_class, pred_xy)
        rec["scan"] = scan
        used = 0
        if s is not None:
            s, alpha = _floats(s, "scores.s"), _floats(alpha, "scores.alpha", 0, 1)
            if len(s) != n_props or len(alpha) != n_props:
                raise ValueError(f"s and alpha need one value per proposal of the block ({n_props})")
            rec["scores"] = {"s": s, "alpha": alpha}
            used = n_props
        self._line(_tail(rec, n_tokens, used, j_star, p_coarse, beta_index, beta, fallback, hops, timing_ms))

    def write(self, rec):
        """Writes a record made by record()."""
        self._line(rec)

    def close(self):
        self._f.close()
        os.replace(self._tmp, self.path)

    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        if kind is None:
            self.close()
        else:
            self._f.close()
            os.unlink(self._tmp)
        return False


def points_from_base64(data, num_fields=5):
    """The (x, y, z, ...) rows of base64 little-endian float32 points (the `encode` request)."""
    raw = base64.b64decode(data)
    if len(raw) % (4 * num_fields):
        raise ValueError(f"points: {len(raw)} bytes is not a whole number of {num_fields}-float points")
    vals = struct.unpack(f"<{len(raw) // 4}f", raw)
    return [vals[i:i + num_fields] for i in range(0, len(vals), num_fields)]


def serve(answer_fn, *, name="model", variant="", encode_fn=None, stdin=None, stdout=None):
    """Runs the backend side of docs/backend.md on stdin/stdout until stdin closes.

    answer_fn(sample, question, qa_id) returns a record() dict (a self-contained trace).
    encode_fn(sample), if given, is called on `encode` (a new scan); `sample` is the request's
    sample object: {"token", and "lidar_path" or "points" (base64 float32) with "num_fields"}.
    """
    stdin = stdin or sys.stdin
    stdout = stdout or sys.stdout

    def reply(obj):
        stdout.write(json.dumps(obj, separators=(",", ":"), allow_nan=False) + "\n")
        stdout.flush()

    encoded = None  # the token of the last scan handed to encode_fn
    for line in stdin:
        if not line.strip():
            continue
        rid = None
        try:
            req = json.loads(line)
            if not isinstance(req, dict):
                raise ValueError("a request is a JSON object")
            rid = req.get("id")
            op = req.get("op")
            if op == "hello":
                reply({"id": rid, "ok": True, "name": name, "variant": variant, "protocol": PROTOCOL})
            elif op == "encode":
                if encode_fn:
                    encode_fn(req["sample"])
                encoded = req["sample"].get("token")
                reply({"id": rid, "ok": True})
            elif op == "answer":
                if encode_fn and req["sample"].get("token") != encoded:
                    encode_fn(req["sample"])
                    encoded = req["sample"].get("token")
                rec = answer_fn(req["sample"], req["question"], req.get("qa_id", ""))
                reply({"id": rid, "ok": True, "trace": rec})
            else:
                raise ValueError(f"unknown op {op!r} (hello, encode, answer)")
        except Exception as e:  # the protocol answers every request, errors included
            reply({"id": rid, "ok": False, "error": f"{type(e).__name__}: {e}"})

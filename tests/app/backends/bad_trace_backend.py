#!/usr/bin/env python3
"""A backend whose reply is well formed but whose trace is not: j_star names a proposal in a
record that has none."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fake_backend import reply, serve  # noqa: E402


def answer(req):
    trace = {"format": 2, "qa_id": req.get("qa_id", ""), "model": "bad_trace_backend", "variant": "hostile",
             "answer_text": "<loc>", "pred_class": None, "pred_xy": [3.0, 4.0], "tokens": {"c": [], "a": []},
             "proposals": [], "j_star": 5, "p_coarse": None, "beta_index": [], "beta": [], "fallback": False}
    reply({"id": req.get("id"), "ok": True, "trace": trace})


serve("bad_trace_backend", answer)

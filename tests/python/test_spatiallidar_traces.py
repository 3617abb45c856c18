"""The Python trace writer (python/spatiallidar_traces.py): records from lists and numpy
arrays, the scan-block writer, and the serve() side of the backend protocol. With the path of
`spatiallidar` as argv[1], the written file must also pass check-traces."""

import io
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import spatiallidar_traces as st  # noqa: E402

BIN = None

try:
    import numpy as np
except ImportError:  # the writer itself needs no numpy
    np = None


def scan_kwargs(arr):
    return dict(tokens_c=arr([[0.0, 0.0], [1.0, 1.0], [2.0, 2.5]]), tokens_a=arr([0.5, 1.5, -2.0]),
                proposals_o=arr([[0.0, 0.0], [2.0, 2.5]]), proposals_p=arr([[0.5, 0.5], [2.0, 2.5]]),
                members=[2, 1], prl=(2.5, 2.0, 96))


class Writer(unittest.TestCase):
    def test_floats_are_float32_in_shortest_form(self):
        self.assertEqual(st._f32(0.1, "x"), 0.1)
        self.assertEqual(repr(st._f32(1 / 3, "x")), "0.33333334")
        with self.assertRaisesRegex(ValueError, r"tokens.a\[1\]: expected a finite number"):
            st.record("q", "m", "v", "", tokens_c=[[0, 0], [1, 1]], tokens_a=[0.0, math.nan])

    def test_record_checks_lengths_and_ranges(self):
        with self.assertRaisesRegex(ValueError, r"beta.index\[0\]: expected an integer in \[0, 2\], got 3"):
            st.record("q", "m", "v", "", tokens_c=[[0, 0], [1, 1], [2, 2]], beta_index=[3], beta=[1.0])
        with self.assertRaisesRegex(ValueError, "j_star"):
            st.record("q", "m", "v", "", j_star=0)
        rec = st.record("q", "m", "v", "<loc>", pred_xy=(1, 2), **{k: v for k, v in scan_kwargs(list).items()},
                        s=[1.0, 0.0], alpha=[0.75, 0.25], j_star=0, beta_index=[0, 1], beta=[0.5, 0.5])
        self.assertEqual(rec["format"], 2)
        self.assertEqual(rec["proposals"][1], {"o": [2.0, 2.5], "p": [2.0, 2.5], "s": 0.0, "alpha": 0.25, "members": 1})
        self.assertEqual(rec["prl"], {"r_agg": 2.5, "r_nms": 2.0, "M": 96})

    def write_file(self, path, arr):
        with st.TraceWriter(path) as w:
            blk = w.scan("tok", **scan_kwargs(arr))
            w.question(blk, "tok/localization/0", model="m", variant="v", answer_text="<loc>", pred_xy=arr([1.0, 1.0]),
                       s=arr([3.0, 1.0]), alpha=arr([0.875, 0.125]), j_star=0, p_coarse=[0.6, 0.6],
                       beta_index=arr([0, 1]), beta=arr([0.25, 0.75]),
                       hops=[st.hop(0, arr([0, 1]), arr([0.875, 0.125]), [1.0, 1.0], role="target")])
            w.question(blk, "tok/maneuver/0", model="m", variant="v", answer_text="yes")

    def test_scan_block_file(self):
        for arr in [list] + ([np.asarray] if np is not None else []):
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "t.jsonl")
                self.write_file(path, arr)
                lines = [json.loads(l) for l in open(path)]
                self.assertEqual([l.get("kind") for l in lines], ["scan", None, None])
                self.assertEqual(lines[1]["scan"], "tok")
                self.assertEqual(lines[1]["scores"]["alpha"], [0.875, 0.125])
                self.assertNotIn("scores", lines[2])
                self.assertEqual(lines[1]["hops"][0]["role"], "target")
                if BIN:
                    r = subprocess.run([BIN, "check-traces", "--traces", path], capture_output=True, text=True)
                    self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_writer_refuses_to_replace_an_input(self):
        with tempfile.TemporaryDirectory() as d:
            qa = os.path.join(d, "qa.jsonl")
            open(qa, "w").write("{}\n")
            with self.assertRaisesRegex(ValueError, "is the input"):
                st.TraceWriter(qa, inputs=[qa])
            self.assertEqual(open(qa).read(), "{}\n")

    def test_failed_writer_leaves_no_file(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.jsonl")
            with self.assertRaises(ValueError):
                with st.TraceWriter(path) as w:
                    w.question("nope", "q", model="m", variant="v", answer_text="")
            self.assertEqual(os.listdir(d), [])


class Serve(unittest.TestCase):
    def run_serve(self, requests, answer_fn):
        out = io.StringIO()
        st.serve(answer_fn, name="geo", variant="geometric", stdin=io.StringIO("".join(r + "\n" for r in requests)),
                 stdout=out)
        return [json.loads(l) for l in out.getvalue().splitlines()]

    def test_requests_and_errors(self):
        def answer(sample, question, qa_id):
            if question == "boom":
                raise RuntimeError("the model failed")
            return st.record(qa_id, "geo", "geometric", "yes", sample_token=sample["token"])

        pts = st.base64.b64encode(st.struct.pack("<10f", *range(10))).decode()
        replies = self.run_serve([
            '{"id": 1, "op": "hello"}',
            '{"id": 2, "op": "encode", "sample": {"token": "t", "points": "%s", "num_fields": 5}}' % pts,
            '{"id": 3, "op": "answer", "sample": {"token": "t"}, "question": "Can the ego vehicle continue straight?", "qa_id": "t/maneuver/0"}',
            '{"id": 4, "op": "answer", "sample": {"token": "t"}, "question": "boom"}',
            'not json',
            '{"id": 6, "op": "fly"}',
        ], answer)
        self.assertEqual(replies[0], {"id": 1, "ok": True, "name": "geo", "variant": "geometric", "protocol": 1})
        self.assertEqual(replies[1], {"id": 2, "ok": True})
        self.assertTrue(replies[2]["ok"])
        self.assertEqual(replies[2]["trace"]["qa_id"], "t/maneuver/0")
        self.assertEqual(replies[3], {"id": 4, "ok": False, "error": "RuntimeError: the model failed"})
        self.assertFalse(replies[4]["ok"])
        self.assertIn("JSONDecodeError", replies[4]["error"])
        self.assertEqual(replies[5]["id"], 6)
        self.assertIn("unknown op 'fly'", replies[5]["error"])
        self.assertEqual(len(st.points_from_base64(pts, 5)), 2)


if __name__ == "__main__":
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        BIN = sys.argv.pop(1)
    unittest.main()

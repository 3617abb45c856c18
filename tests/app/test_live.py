#!/usr/bin/env python3
"""The live model in the studio with a real checkpoint (the shipped one by default): headless
`--screenshot` runs of the Live layout on the simulated fixture.

1. `--select ID --live --ask "... zorblax ..."`: the checkpoint answers the record's question (the
   start-up log names the answer, its proposals with alpha, N_ref with beta and the point tokens
   with a_i, and the encoding time), and the typed question is refused naming 'zorblax' without
   failing the run.
2. The layers of the answer on the canvas, one at a time (`--layers`): with the scan alone
   coloured by beta, the N_ref tokens add saturated (turbo) pixels to a grey scan; the proposals
   layer draws the alpha-shaded proposals and j*; the N_ref layer its circle and p~. The same
   layers without a live answer (no trace) draw no saturated pixel.
3. `--live --ask "<a question in the vocabulary>"`: both are answered; the second reuses the
   scan's encoding ("encode (cached)").

Exits 77 (CTest: skipped) when the studio was built without the network (no libtorch).

usage: test_live.py --studio BIN --fixture BIN --checkpoint CKPT [--out DIR]"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_test_util import Image, live_fixture  # noqa: E402

SKIP = 77
UNKNOWN = "zorblax"
# The canvas of the live layout at 1280x800 (app/studio/ui_layout.cpp), less a margin and the
# colour bar's band at the bottom.
CANVAS = (392, 66, 940 - 392, 715 - 66)
# Saturated pixels a layer must add (a beta token is a 6 px disc, a proposal 5-22 px).
MIN_SATURATED = {"points": 40, "proposals": 200, "n_ref": 20}


def saturated(r, g, b):
    return max(r, g, b) - min(r, g, b) > 80

def dark(r, g, b):
    return max(r, g, b) < 50


failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)
    return cond


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--fixture", required=True)
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--out", help="keep the screenshots here")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sl_live_")
    try:
        fx, rec, env = live_fixture(a.fixture, tmp)

        def studio(name, extra):
            out = os.path.join(tmp, name)
            cmd = [a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--checkpoint", a.checkpoint,
                   "--select", rec["id"], "--layout", "live", "--colour", "beta", "--size", "1280x800",
                   "--screenshot", out] + extra
            res = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                 timeout=240)
            print("$ " + " ".join(cmd[1:]))
            print(res.stdout.strip())
            return res, out

        res, plain = studio("plain.png", [])
        if "built without the network" in res.stdout:
            print("skipped: this studio was built without the network (configure with -DSL_WITH_TORCH=ON)")
            return SKIP
        if not check(res.returncode == 0 and os.path.exists(plain), "the checkpoint loads and the view renders"):
            return 1

        question = "Where is the %s closest to the ego vehicle?" % UNKNOWN
        res, live = studio("live.png", ["--live", "--ask", question])
        check(res.returncode == 0 and os.path.exists(live), "--live and a question with an unknown word: exit 0")
        m = re.search(r"live A on %s: answer '([^']*)'.*; (\d+) proposals \(alpha max ([0-9.]+), j\* = (-?\d+)\), "
                      r"\|N_ref\| = (\d+) \(beta\), (\d+) point tokens \(a_i\); encode ([0-9.]+) ms"
                      % re.escape(rec["id"]), res.stdout)
        if check(m is not None, "the record's question is answered by the checkpoint"):
            answer, n_prop, amax, j_star, n_ref, n_tok, enc = m.groups()
            check("<loc>" in answer, "the answer to a localization question has <loc> (PRL ran): %r" % answer)
            check(int(n_prop) > 0 and float(amax) > 0, "proposals with alpha (%s, max %s)" % (n_prop, amax))
            check(int(j_star) >= 0, "j* chosen (%s)" % j_star)
            check(int(n_ref) > 0, "N_ref with beta (%s tokens)" % n_ref)
            check(int(n_tok) > 0, "point tokens with a_i (%s)" % n_tok)
            check(float(enc) > 0, "the scan was encoded (%s ms)" % enc)
        check(re.search(r"live A: .*unknown words: '%s'" % UNKNOWN, res.stdout) is not None,
              "the typed question's unknown word is named")
        for layer, need in MIN_SATURATED.items():
            res, with_live = studio("layer_%s.png" % layer, ["--live", "--layers", layer])
            res0, without = studio("layer_%s_none.png" % layer, ["--layers", layer])
            if not check(res.returncode == 0 and res0.returncode == 0, "layer %s rendered" % layer):
                continue
            what = {"points": "beta on the N_ref tokens", "proposals": "proposals shaded by alpha, j*",
                    "n_ref": "the N_ref circle and p~"}[layer]
            if layer == "n_ref":  # drawn in the figures' ink: a dark dashed circle and an outlined p~
                n = Image(with_live).count(CANVAS, dark)
                n0 = Image(without).count(CANVAS, dark)
                check(n - n0 >= need, "layer %s: %s (%d dark pixels; %d without the answer)" % (layer, what, n, n0))
                continue
            n = Image(with_live).count(CANVAS, saturated)
            n0 = Image(without).count(CANVAS, saturated)
            check(n >= need and n0 < 10, "layer %s: %s (%d saturated pixels; %d without the answer)" % (layer, what, n, n0))

        res, asked = studio("asked.png", ["--live", "--ask", "Where is the closest car to the ego vehicle?"])
        check(res.returncode == 0, "a question in the vocabulary: exit 0")
        check(re.search(r"live A on the typed question: answer '[^']*'.*; encode \(cached\) 0\.0 ms", res.stdout)
              is not None, "the typed question is answered, reusing the scan's encoding")
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            for p in (plain, live, asked, os.path.join(tmp, "layer_proposals.png")):
                if os.path.exists(p):
                    shutil.copy(p, os.path.join(a.out, "live_" + os.path.basename(p)))
        print("%d check(s) failed" % len(failures) if failures else "all checks passed")
        return 1 if failures else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The project's own model behind the backend protocol draws exactly what it draws in process:
headless `--screenshot` runs of the Live layout on the simulated fixture, one with
`--checkpoint C`, one with `--backend "spatiallidar serve --checkpoint C --dataroot D"`, both
`--live` on the same localization record with the scan coloured by beta.

1. Both print the same answer line (answer, p^, proposals with alpha and j*, |N_ref| with beta,
   point tokens with a_i; the times aside), and the backend's hello is logged.
2. Everything outside the toolbar and the Live panel (the table, the canvas with p^, alpha,
   beta, the proposals and N_ref, the colour bar) is the same pixel for pixel. The toolbar names
   the source and the Live panel the times, which differ by run.
3. The answer is on that picture: without --live the canvas differs (so 2 compares something).

Exits 77 (CTest: skipped) when the studio was built without the network (no libtorch).

usage: test_backend_screenshot.py --studio BIN --cli BIN --fixture BIN --checkpoint CKPT [--out DIR]"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_test_util import Image, live_fixture, write_diff  # noqa: E402

SKIP = 77
# At 1280x800 the Live layout (app/studio/ui_layout.cpp) has its toolbar above y = 58 and the
# Live panel right of x = 948.
COMPARED = (0, 58, 948, 800 - 58)

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def count_differing(a, b, rect):
    """Pixels of `rect` that are not the same in images a and b (same size)."""
    x0, y0, w, h = rect
    n = 0
    for y in range(y0, y0 + h):
        i, j = (y * a.w + x0) * 3, (y * a.w + x0 + w) * 3
        if a.px[i:j] != b.px[i:j]:
            n += sum(1 for k in range(i, j, 3) if a.px[k:k + 3] != b.px[k:k + 3])
    return n


def answer_line(log, rec_id):
    """The start-up log's summary of the live answer, without the times."""
    m = re.search(r"^live A on %s: (answer .*); encode " % re.escape(rec_id), log, re.M)
    return m.group(1) if m else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--cli", required=True, help="the spatiallidar program (its serve command)")
    ap.add_argument("--fixture", required=True)
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--out", help="keep the screenshots here")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sl_backend_shot_")
    try:
        fx, rec, env = live_fixture(a.fixture, tmp)

        def studio(name, extra):
            out = os.path.join(tmp, name)
            cmd = [a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--select", rec["id"], "--layout", "live",
                   "--colour", "beta", "--size", "1280x800", "--screenshot", out] + extra
            res = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                 timeout=400)
            print("$ " + " ".join(cmd[1:]))
            print(res.stdout.strip(), flush=True)
            return res, out

        res, builtin = studio("checkpoint.png", ["--checkpoint", a.checkpoint, "--live"])
        if "built without the network" in res.stdout:
            print("skipped: this studio was built without the network (configure with -DSL_WITH_TORCH=ON)")
            return SKIP
        if not check(res.returncode == 0 and os.path.exists(builtin), "--checkpoint --live renders"):
            return 1
        serve = "%s serve --checkpoint %s --dataroot %s" % (a.cli, a.checkpoint, fx["dataroot"])
        res_b, backend = studio("backend.png", ["--backend", serve, "--backend-timeout", "180", "--live"])
        if not check(res_b.returncode == 0 and os.path.exists(backend), "--backend \"spatiallidar serve ...\" --live renders"):
            return 1
        check(re.search(r"^live A: spatiallidar\S* \(\w+\), backend '%s' ready$" % re.escape(serve), res_b.stdout, re.M)
              is not None, "the backend's hello (name, variant) is logged")
        line, line_b = answer_line(res.stdout, rec["id"]), answer_line(res_b.stdout, rec["id"])
        check(line is not None and "<loc>" in line and "p^ = (" in line, "the checkpoint answers with p^: %s" % line)
        check(line_b == line, "the backend gives the same answer, p^, proposals, N_ref and tokens")

        got, ref = Image(backend), Image(builtin)
        differ = count_differing(got, ref, COMPARED)
        check(differ == 0, "table and canvas (%dx%d px) identical pixel for pixel (%d differ)"
              % (COMPARED[2], COMPARED[3], differ))
        if differ:
            write_diff(got, ref, os.path.join(tmp, "backend_diff.ppm"), 0)

        _, plain = studio("no_live.png", ["--checkpoint", a.checkpoint])
        n = count_differing(Image(plain), ref, COMPARED) if os.path.exists(plain) else 0
        check(n > 500, "without the live answer the picture differs (%d px): the answer's layers are drawn" % n)
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            for p in (builtin, backend, plain, os.path.join(tmp, "backend_diff.ppm")):
                if os.path.exists(p):
                    shutil.copy(p, os.path.join(a.out, "backend_shot_" + os.path.basename(p)))
        print("%d check(s) failed" % len(failures) if failures else "all checks passed")
        return 1 if failures else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

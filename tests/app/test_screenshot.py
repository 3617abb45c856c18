#!/usr/bin/env python3
"""Headless `--screenshot` (OSMesa, no display) compared loosely against a golden PNG: a fixed
simulated fixture, the triage layout at 1280x800 with one record selected. Pixels differing by more
than TOL in any channel may cover at most MAX_FRAC of the image (outside the toolbar's status text,
which names temporary paths). On failure a diff image is written next to the output. The fixture
comes from the simulator and the QA generator, so an intended change to either changes the
picture: check the diff, then rerun with --update.

Before that, the frame composer (app/studio/ui_composer.h) is checked: the default run must have
redrawn only the canvas in at least one of its frames, and give exactly the pixels of a run with
`--redraw full` (the whole UI every frame); so must the last of PAN_FRAMES frames in which the
view pans (the benchmark's motion, `--bench-frames`), most of them canvas-only. The offscreen-copy
variant may differ by rounding (at most 2 levels in a channel).

usage: test_screenshot.py --studio BIN --fixture BIN --golden PNG [--update] [--out DIR]"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_test_util import Image, make_fixture, write_diff  # noqa: E402

TOL = 48
MAX_FRAC = 0.01
SELECT_TASK = "single_step"
PAN_FRAMES = 25


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--fixture", required=True)
    ap.add_argument("--golden", required=True)
    ap.add_argument("--update", action="store_true", help="write the golden instead of comparing")
    ap.add_argument("--out", help="keep the rendered PNG (and a diff) here")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sl_shot_")
    try:
        fx = make_fixture(a.fixture, tmp)
        with open(fx["qa"]) as f:
            ids = [json.loads(line)["id"] for line in f if line.strip()]
        select = next(i for i in ids if "/" + SELECT_TASK + "/" in i)
        env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(tmp, "xdg"))
        env.pop("DISPLAY", None)  # prove that no display is needed

        def shot(name, extra):
            out = os.path.join(tmp, name)
            # Each run its own cache folder: a second open would say "(tables from the cache)"
            # in the status line, and the runs are compared pixel for pixel.
            env["XDG_CACHE_HOME"] = os.path.join(tmp, "cache_" + name)
            res = subprocess.run([a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--traces", fx["traces"],
                                  "--select", select, "--layout", "triage", "--size", "1280x800", "--screenshot", out]
                                 + extra, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                 timeout=180)
            print(res.stdout.strip())
            if res.returncode != 0 or not os.path.exists(out):
                print("FAIL: the studio did not write %s (exit %d)" % (out, res.returncode))
                return None, res.stdout
            return out, res.stdout

        out, log = shot("shot.png", [])
        full, _ = shot("shot_full.png", ["--redraw", "full"])
        offscreen, _ = shot("shot_offscreen.png", ["--redraw", "offscreen"])
        if not (out and full and offscreen):
            return 1
        m = re.search(r"canvas only in (\d+) of (\d+) frames", log)
        if not m or int(m.group(1)) < 1:
            print("FAIL: the default run never redrew the canvas alone")
            return 1
        got, ref = Image(out), Image(full)
        if got.px != ref.px:
            n = sum(1 for i in range(0, len(got.px), 3) if got.px[i:i + 3] != ref.px[i:i + 3])
            print("FAIL: %d pixels differ between the canvas-only redraw and a full redraw" % n)
            return 1
        print("ok   canvas-only redraws (%s of %s frames) give exactly the full redraw's pixels" % m.groups())
        worst = max(abs(x - y) for x, y in zip(Image(offscreen).px, ref.px))
        if worst > 2:
            print("FAIL: the offscreen composition differs from a full redraw by %d levels" % worst)
            return 1
        print("ok   offscreen composition within %d level(s) of the full redraw" % worst)
        pan = ["--bench-frames", str(PAN_FRAMES)]
        panned, log = shot("pan.png", pan)
        panned_full, _ = shot("pan_full.png", pan + ["--redraw", "full"])
        if not (panned and panned_full):
            return 1
        m = re.search(r"canvas only in (\d+) of (\d+) frames", log)
        got, ref = Image(panned), Image(panned_full)
        if not m or int(m.group(1)) < PAN_FRAMES - 5 or got.px == Image(full).px:
            print("FAIL: the panning run did not move the view or redrew the whole UI (%s)" % (m and m.group(0)))
            return 1
        if got.px != ref.px:
            n = sum(1 for i in range(0, len(got.px), 3) if got.px[i:i + 3] != ref.px[i:i + 3])
            print("FAIL: after %d panned frames %d pixels differ from a full redraw" % (PAN_FRAMES, n))
            return 1
        print("ok   after %d panned frames (%s of %s canvas-only) the pixels equal a full redraw's" % ((PAN_FRAMES,) + m.groups()))
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            shutil.copy(out, os.path.join(a.out, "screenshot_triage.png"))
        if a.update:
            shutil.copy(out, a.golden)
            print("updated", a.golden)
            return 0
        got, want = Image(out), Image(a.golden)
        if (got.w, got.h) != (want.w, want.h):
            print("FAIL: size %dx%d, golden %dx%d" % (got.w, got.h, want.w, want.h))
            return 1
        bad = 0
        for y in range(got.h):
            for x in range(got.w):
                if y < 30 and x > 480:
                    continue  # the status text names this run's temporary files
                pa, pb = got.at(x, y), want.at(x, y)
                if max(abs(pa[k] - pb[k]) for k in range(3)) > TOL:
                    bad += 1
        frac = bad / float(got.w * got.h)
        print("%d pixels (%.3f%%) differ by more than %d" % (bad, 100 * frac, TOL))
        if frac > MAX_FRAC:
            diff = os.path.join(a.out or os.path.dirname(os.path.abspath(a.golden)), "screenshot_triage.diff.ppm")
            write_diff(got, want, diff, TOL)
            print("FAIL: more than %.1f%% of the pixels differ; diff image: %s" % (100 * MAX_FRAC, diff))
            return 1
        print("ok   headless screenshot matches the golden")
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

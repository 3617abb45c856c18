#!/usr/bin/env python3
"""The studio's window with hostile backends (tests/app/backends/), driven with xdotool under Xvfb.
For each of a backend that crashes half-way through its answer, one that hangs and one that
writes garbage, started with `--backend "python3 X.py" --backend-timeout S` (3 s; 6 s for the hanging one,
so a slow frame rate under Xvfb still leaves time to see a key taken while it is awaited):

1. the hello's name and variant show in the Live panel;
2. "Run on selected record" is clicked; while the answer is awaited the window still takes a
   key (number key 1 hides the scan: the canvas loses its points on a screenshot);
3. within the time limit the panel shows a message naming the backend and what went wrong, in
   the error colour on a screenshot, and the backend's process is gone;
4. "Restart backend" starts a new process that says hello, and a second run fails again with
   the same message (a later action works);
5. Ctrl+Q, even with an answer awaited from the hanging backend, closes the window at once with
   exit status 0 and leaves no backend process behind.

Exits 77 (CTest: skipped) without Xvfb, xdotool or ImageMagick.

usage: test_backend_gui.py --studio BIN --fixture BIN [--keep DIR]"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_test_util import (Image, free_display, make_fixture, ui_items, viridis_dark, wait_for,  # noqa: E402
                               wait_frames)

SKIP = 77
BACKENDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "backends")
# Each hostile backend, its --backend-timeout and what its message must say after
# "backend 'python3 .../NAME.py'".
CASES = [
    ("crash_backend", 3, "exited with status 3 in the middle of its reply to answer"),
    ("hang_backend", 6, "did not answer within 6 s (answer)"),
    ("garbage_backend", 3, "wrote a line that is not a valid reply to answer"),
]

FAILURES = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        FAILURES.append(what)
    return cond


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is gone for our purpose: it runs nothing any more.
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def pids(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [int(x) for x in f.read().split()]


def reddish(r, g, b):
    """The Live panel's error text colour (0.8, 0.2, 0.0), anti-aliased on white."""
    return r > 150 and g < 150 and b < 110 and r - g > 70


def run_case(a, fx, env, tmp, name, timeout_s, expect):
    print("--- %s" % name, flush=True)
    ui = os.path.join(tmp, name + "_ui.json")
    pidfile = os.path.join(tmp, name + "_pids")
    command = "python3 %s" % os.path.join(BACKENDS, name + ".py")
    env = dict(env, SL_FAKE_BACKEND_PIDS=pidfile)
    log = open(os.path.join(tmp, name + ".log"), "w")
    proc = subprocess.Popen([a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--layout", "live",
                             "--ui-map", ui, "--backend", command, "--backend-timeout", str(timeout_s)],
                            env=env, stdout=log, stderr=subprocess.STDOUT)

    def items():
        try:
            return ui_items(ui)
        except (OSError, ValueError):
            return {}

    def text(item):
        return items().get(item, {}).get("text")

    def click(item):
        it = items()[item]
        x, y = int(it["x"] + it["w"] / 2), int(it["y"] + it["h"] / 2)
        subprocess.run(["xdotool", "mousemove", "--sync", str(x), str(y)], env=env, check=True)
        wait_frames(ui, 2)  # the hover is seen before the press
        subprocess.run(["xdotool", "click", "1"], env=env, check=True)

    def key(k):
        subprocess.run(["xdotool", "key", k], env=env, check=True)

    def shot(file):
        path = os.path.join(tmp, "%s_%s" % (name, file))
        subprocess.run(["import", "-window", "root", path], env=env, check=True)
        return Image(path)

    try:
        hello = "%s (hostile), backend '%s'" % (name, command)
        wait_for(lambda: text("live_source") == hello or proc.poll() is not None, 90, "the backend's hello")
        check(proc.poll() is None and text("live_source") == hello, "the Live panel names the backend: %s" % hello)
        first = pids(pidfile)
        check(len(first) == 1 and alive(first[0]), "one backend process runs (%s)" % first)
        subprocess.run(["xdotool", "search", "--sync", "--name", "SpatialLiDAR Studio"], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=30)
        canvas = items()["canvas"]
        crect = (canvas["x"], canvas["y"], canvas["w"], canvas["h"])
        # The UI map names a frame before it is on screen: wait until the scan is.
        before = [0]

        def scan_drawn():
            before[0] = shot("0_ready.png").count(crect, viridis_dark, step=2)
            return before[0] > 100
        wait_for(scan_drawn, 30, "the scan on the canvas")
        points_before = before[0]

        # 2. Run; while the answer is awaited, the window takes a key.
        click("run_live")
        t0 = time.time()
        if name == "hang_backend":
            wait_for(lambda: (text("live_busy") or "").startswith("answering"), 5, "the answer in progress")
            key("1")
            wait_for(lambda: shot("1_points_off.png").count(crect, viridis_dark, step=2) < points_before * 0.1,
                     timeout_s - 2, "the scan to disappear after key 1")
            check(time.time() - t0 < timeout_s and text("live_busy") is not None,
                  "with the answer awaited (%s) key 1 hides the scan (%d dark px before)" % (text("live_busy"),
                                                                                          points_before))
            key("1")

        # 3. The message, in time, in the error colour; the process is gone.
        wait_for(lambda: text("live_error") is not None, timeout_s + 10, "the error message")
        took = time.time() - t0
        err = text("live_error")
        check(err.startswith("backend '%s' %s" % (command, expect)), "the panel says: %s" % err)
        check(took < timeout_s + 3, "within the time limit (%.1f s)" % took)
        # The UI map names the frame that holds the message; the screen may show it a frame
        # later on a loaded machine, so look again for a few seconds.
        red = [0]

        def message_drawn():
            it = items()["live_error"]
            red[0] = shot("2_error.png").count((it["x"], it["y"], it["w"], it["h"]), reddish)
            return red[0] > 30
        try:
            wait_for(message_drawn, 5, "the message in the error colour")
        except RuntimeError:
            pass  # reported by the check below
        check(red[0] > 30, "the message is drawn in the error colour (%d px)" % red[0])
        wait_for(lambda: not alive(first[0]), 5, "the backend process to end")
        check(not alive(first[0]), "the backend process %d is gone" % first[0])

        # 4. Restart: a new process says hello; a second run fails the same way.
        click("restart_backend")
        wait_for(lambda: len(pids(pidfile)) == 2 and text("live_error") is None and text("live_busy") is None
                 and text("live_source") == hello, 30, "the restarted backend's hello")
        second = pids(pidfile)[1]
        check(alive(second), "Restart backend starts a new process (%d) that says hello" % second)
        click("run_live")
        if name == "hang_backend":
            # 5 (hanging): quit while the answer is awaited.
            wait_for(lambda: (text("live_busy") or "").startswith("answering"), 5, "the second answer in progress")
        else:
            wait_for(lambda: text("live_error") is not None, timeout_s + 10, "the second error message")
            check((text("live_error") or "").startswith("backend '%s' %s" % (command, expect)),
                  "the second run gives the same message")
        # 5. Ctrl+Q closes the window at once, and no backend process is left.
        q0 = time.time()
        key("ctrl+q")
        try:
            rc = proc.wait(10)
        except subprocess.TimeoutExpired:
            rc = None
        quit_s = time.time() - q0
        check(rc == 0 and quit_s < 2.5, "Ctrl+Q closes the studio (exit %s after %.1f s)" % (rc, quit_s))
        left = [p for p in pids(pidfile) if alive(p)]
        check(not left, "no backend process is left (%s)" % left)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        log.close()
        with open(log.name) as f:
            print("  studio log: " + "\n  studio log: ".join(f.read().strip().splitlines()[-6:]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--fixture", required=True)
    ap.add_argument("--keep", help="copy screenshots and logs here")
    a = ap.parse_args()
    for tool in ("Xvfb", "xdotool", "import", "convert", "python3"):
        if not shutil.which(tool):
            print("skipped: missing %s (scripts/setup.sh installs xvfb, xdotool, imagemagick)" % tool)
            return SKIP
    tmp = tempfile.mkdtemp(prefix="sl_backend_gui_")
    fx = make_fixture(a.fixture, tmp)
    n = free_display()
    xvfb = subprocess.Popen(["Xvfb", ":%d" % n, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    env = dict(os.environ, DISPLAY=":%d" % n, XDG_CONFIG_HOME=os.path.join(tmp, "xdg"),
               XDG_CACHE_HOME=os.path.join(tmp, "cache"))
    try:
        wait_for(lambda: os.path.exists("/tmp/.X11-unix/X%d" % n), 20, "Xvfb :%d" % n)
        for name, timeout_s, expect in CASES:
            try:
                run_case(a, fx, env, tmp, name, timeout_s, expect)
            except RuntimeError as e:  # wait_for timed out: the case failed, go on with the next
                check(False, "%s: %s" % (name, e))
        print("%d check(s) failed" % len(FAILURES) if FAILURES else "all checks passed")
        return 1 if FAILURES else 0
    finally:
        xvfb.terminate()
        xvfb.wait()
        if a.keep:
            os.makedirs(a.keep, exist_ok=True)
            for f in os.listdir(tmp):
                if f.endswith((".png", ".log", ".json")):
                    shutil.copy(os.path.join(tmp, f), a.keep)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

"""Helpers shared by the studio's scripted tests: the fixture, images through ImageMagick, pixels,
and for the tests under Xvfb a free display, waiting and the --ui-map file."""
import json
import os
import subprocess
import time


def make_fixture(fixture_bin, out_dir, scenes=2, frames=2, seed=7):
    subprocess.run([fixture_bin, "--out", out_dir, "--scenes", str(scenes), "--frames", str(frames),
                    "--seed", str(seed)], check=True, stdout=subprocess.DEVNULL)
    return {"dataroot": os.path.join(out_dir, "data"), "qa": os.path.join(out_dir, "qa.jsonl"),
            "traces": os.path.join(out_dir, "traces.jsonl")}


class Image:
    """An RGB image read through ImageMagick's `convert` as binary PPM."""

    def __init__(self, path):
        data = subprocess.run(["convert", path, "-depth", "8", "ppm:-"], check=True,
                              stdout=subprocess.PIPE).stdout
        parts = data.split(maxsplit=4)  # P6 w h maxval pixels
        assert parts[0] == b"P6", path
        self.w, self.h = int(parts[1]), int(parts[2])
        self.px = parts[4][: self.w * self.h * 3]

    def at(self, x, y):
        i = (int(y) * self.w + int(x)) * 3
        return self.px[i], self.px[i + 1], self.px[i + 2]

    def count(self, rect, pred, step=1):
        x0, y0, w, h = (int(v) for v in rect)
        n = 0
        for y in range(max(0, y0), min(self.h, y0 + h), step):
            for x in range(max(0, x0), min(self.w, x0 + w), step):
                if pred(*self.at(x, y)):
                    n += 1
        return n


def live_fixture(fixture_bin, tmp):
    """A fixture dataroot for a headless live run: (fixture, its first localization record, an
    environment without DISPLAY and with its own config folder)."""
    fx = make_fixture(fixture_bin, tmp)
    with open(fx["qa"]) as f:
        recs = [json.loads(line) for line in f if line.strip()]
    rec = next(r for r in recs if r["task"] == "localization")
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(tmp, "xdg"), XDG_CACHE_HOME=os.path.join(tmp, "cache"))
    env.pop("DISPLAY", None)
    return fx, rec, env


def viridis_dark(r, g, b):
    """The low end of viridis (the ground returns coloured by height): dark purple-blue."""
    return 55 <= r <= 80 and g <= 75 and 80 <= b <= 145 and b > r + 20


def write_diff(a, b, path, tol):
    """Writes a PPM with differing pixels in red over a dimmed copy of `a`."""
    out = bytearray()
    for y in range(a.h):
        for x in range(a.w):
            pa, pb = a.at(x, y), b.at(x, y)
            if max(abs(pa[k] - pb[k]) for k in range(3)) > tol:
                out += bytes((255, 0, 0))
            else:
                out += bytes(v // 3 + 170 for v in pa)
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (a.w, a.h) + bytes(out))


def free_display():
    for n in range(99, 160):
        if not os.path.exists("/tmp/.X11-unix/X%d" % n) and not os.path.exists("/tmp/.X%d-lock" % n):
            return n
    raise RuntimeError("no free X display between :99 and :159")


def wait_for(pred, timeout, what):
    end = time.time() + timeout
    while time.time() < end:
        if pred():
            return
        time.sleep(0.1)
    raise RuntimeError("timed out waiting for " + what)


def ui_items(path):
    """The widgets of the studio's last --ui-map write (written through a rename: never half a file)."""
    with open(path) as f:
        return json.load(f)["items"]


def ui_frame(path):
    """The number of the frame the studio's last --ui-map write describes (-1 before the first)."""
    try:
        with open(path) as f:
            return json.load(f)["frame"]
    except (OSError, ValueError, KeyError):
        return -1


def wait_frames(path, n=3, timeout=60):
    """Waits until the studio has drawn `n` more frames. Input sent before the call is then seen:
    GLFW reads the X events at the start of a frame, and ImGui acts on them in that frame. On a
    loaded machine a frame can take a second; fixed sleeps lose clicks and drags there."""
    f0 = ui_frame(path)
    wait_for(lambda: ui_frame(path) >= f0 + n, timeout, "%d more frames of the studio" % n)

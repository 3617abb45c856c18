#!/usr/bin/env python3
"""The studio driven like a person under Xvfb: start the real program,
select a record, toggle a layer, mark it verified, undo, redo with xdotool; take screenshots with
`import -window root` and check the pictures (pixels of the canvas and the table) and the journal.
Then SIGKILL it in the middle of annotating and show that reopening restores every journaled change.

usage: test_gui.py --studio BIN --fixture BIN [--keep DIR]"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_test_util import (Image, free_display, make_fixture, ui_items, viridis_dark, wait_for,  # noqa: E402
                               wait_frames)

FAILURES = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        FAILURES.append(what)


class Studio:
    def __init__(self, binary, args, env, log):
        self.log = open(log, "w")
        self.proc = subprocess.Popen([binary] + args, env=env, stdout=self.log, stderr=subprocess.STDOUT)

    def alive(self):
        return self.proc.poll() is None


def journal(path):
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                out.append(json.loads(line))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--fixture", required=True)
    ap.add_argument("--keep", help="copy screenshots and logs here")
    a = ap.parse_args()
    for tool in ("Xvfb", "xdotool", "import", "convert"):
        if not shutil.which(tool):
            print("missing %s (scripts/setup.sh installs xvfb, xdotool, imagemagick)" % tool)
            return 1
    tmp = tempfile.mkdtemp(prefix="sl_gui_")
    fx = make_fixture(a.fixture, tmp)
    n = free_display()
    xvfb = subprocess.Popen(["Xvfb", ":%d" % n, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    env = dict(os.environ, DISPLAY=":%d" % n, XDG_CONFIG_HOME=os.path.join(tmp, "xdg"),
               XDG_CACHE_HOME=os.path.join(tmp, "cache"))
    studio = None
    try:
        wait_for(lambda: os.path.exists("/tmp/.X11-unix/X%d" % n), 20, "Xvfb :%d" % n)
        ui = os.path.join(tmp, "ui.json")
        args = ["--dataroot", fx["dataroot"], "--qa", fx["qa"], "--traces", fx["traces"], "--layout", "annotate",
                "--ui-map", ui]
        studio = Studio(a.studio, args, env, os.path.join(tmp, "studio1.log"))
        wait_for(lambda: os.path.exists(ui) or not studio.alive(), 90, "the studio's first frames")
        check(studio.alive(), "the studio runs in a window under Xvfb")
        subprocess.run(["xdotool", "search", "--sync", "--name", "SpatialLiDAR Studio"], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=30)

        def settle():
            wait_frames(ui)

        def click(name):
            it = ui_items(ui)[name]
            x, y = int(it["x"] + it["w"] / 2), int(it["y"] + it["h"] / 2)
            subprocess.run(["xdotool", "mousemove", "--sync", str(x), str(y)], env=env, check=True)
            settle()
            subprocess.run(["xdotool", "click", "1"], env=env, check=True)
            settle()
            return it

        def key(k):
            subprocess.run(["xdotool", "key", k], env=env, check=True)
            settle()

        def shot(name):
            path = os.path.join(tmp, name)
            subprocess.run(["import", "-window", "root", path], env=env, check=True)
            return Image(path)

        # 1. Select a record: the third row of the table.
        row = click("row2")
        selected_id = row["text"]
        img = shot("1_selected.png")
        items = ui_items(ui)
        r = items["row2"]
        light_blue = img.count((r["x"] + 2, r["y"] + 2, min(200, r["w"] - 4), r["h"] - 4),
                               lambda R, G, B: B > R + 25 and B > 200)
        check(light_blue > 50, "row 2 (%s) is highlighted as selected" % selected_id)
        canvas = items["canvas"]
        crect = (canvas["x"], canvas["y"], canvas["w"], canvas["h"])
        points_before = img.count(crect, viridis_dark, step=2)
        check(points_before > 100, "the canvas shows the scan coloured by height (%d dark viridis px)" % points_before)

        # 2. Toggle a layer off: "1 points".
        click("layer1")
        img = shot("2_points_off.png")
        points_after = img.count(crect, viridis_dark, step=2)
        check(points_after < points_before * 0.1,
              "toggling layer 1 hides the scan (%d -> %d dark px)" % (points_before, points_after))
        key("1")  # and the number key brings it back
        img = shot("3_points_on.png")
        check(img.count(crect, viridis_dark, step=2) > points_before * 0.5, "number key 1 shows the scan again")

        # 2a. Drag the left splitter: the canvas gets the space the table gives up, and back.
        def drag(name, dx):
            it = ui_items(ui)[name]
            x, y = int(it["x"] + it["w"] / 2), int(it["y"] + it["h"] / 2)
            subprocess.run(["xdotool", "mousemove", "--sync", str(x), str(y)], env=env, check=True)
            settle()
            subprocess.run(["xdotool", "mousedown", "1"], env=env, check=True)
            settle()  # ImGui sees the press on the splitter before the hand moves
            at = x
            for k in range(1, 5):  # in steps, as a hand drags; each seen in a frame of its own
                to = min(1279, max(0, x + dx * k // 4))  # the screen's edge stops the hand
                if to != at:  # --sync waits for a motion, and there is none to the same spot
                    subprocess.run(["xdotool", "mousemove", "--sync", str(to), str(y)], env=env, check=True)
                    at = to
                    settle()
            subprocess.run(["xdotool", "mouseup", "1"], env=env, check=True)
            settle()

        before = ui_items(ui)["canvas"]
        drag("splitter_left", -120)
        after = ui_items(ui)["canvas"]
        check(abs((before["x"] - after["x"]) - 120) <= 8 and abs((after["w"] - before["w"]) - 120) <= 8,
              "dragging the left splitter 120 px left widens the canvas by as much (x %d -> %d, w %d -> %d)"
              % (before["x"], after["x"], before["w"], after["w"]))
        drag("splitter_right", 2000)  # far past the window: the right panel keeps its minimum
        right = ui_items(ui)["canvas"]
        check(1280 - (right["x"] + right["w"]) >= 239, "the right panel never gets narrower than 240 px (%d)"
              % (1280 - (right["x"] + right["w"])))
        drag("splitter_left", 120)
        drag("splitter_right", -2000)  # and back: the canvas keeps at least 200 px
        back = ui_items(ui)["canvas"]
        check(back["w"] >= 199, "the canvas never gets narrower than 200 px (%d)" % back["w"])

        # 2b. Tooltips: hovering a layer toggle or a failure chip says what it is.
        def hover(name):
            it = ui_items(ui)[name]
            x, y = int(it["x"] + min(it["w"] / 2, 30)), int(it["y"] + it["h"] / 2)
            subprocess.run(["xdotool", "mousemove", "--sync", str(x), str(y)], env=env, check=True)
            time.sleep(1.5)  # ImGui shows a tooltip after the mouse rests a moment
            subprocess.run(["xdotool", "mousemove_relative", "--sync", "1", "0"], env=env, check=True)
            settle()
            return ui_items(ui).get("tooltip", {}).get("text", "")

        tip = hover("layer3")
        check("alpha_j" in tip, "hovering '3 proposals' shows what the layer draws: %r" % tip)
        tip = hover("failure_chip1")
        check("argmax j*" in tip, "hovering the retrieval-miss chip explains it: %r" % tip)

        # 3. Mark it verified, undo, redo.
        click("verified")
        jpath = fx["qa"] + ".journal"
        j = journal(jpath)
        edits = [e for e in j if e.get("op") == "edit"]
        check(len(edits) == 1 and edits[0]["kind"] == "set_label" and edits[0]["id"] == selected_id and
              edits[0]["after"]["label_status"] == "verified",
              "the journal holds set_label verified for %s" % selected_id)
        key("ctrl+z")
        j = journal(jpath)
        check(j[-1].get("op") == "undo" and j[-1].get("of") == edits[0]["seq"], "Ctrl+Z journals an undo of it")
        key("ctrl+shift+z")
        j = journal(jpath)
        check(j[-1].get("op") == "redo" and j[-1].get("of") == edits[0]["seq"], "Ctrl+Shift+Z journals a redo")
        img = shot("4_after_redo.png")
        check(img.w == 1280 and img.h == 800, "screenshot of the whole screen is 1280x800")

        # 4. Correct a target by clicking a box: a single_step record, another eligible box.
        items = ui_items(ui)
        row_ss = next(k for k, v in items.items() if k.startswith("row") and "/single_step/" in v["text"])
        click(row_ss)
        ss_id = ui_items(ui)[row_ss]["text"]
        with open(fx["qa"]) as f:
            rec = next(json.loads(l) for l in f if json.loads(l)["id"] == ss_id)
        old_token = rec["target"]["annotation_token"]
        items = ui_items(ui)
        boxes = [(k, v) for k, v in items.items() if k.startswith("box") and v["text"] != old_token and
                 v["text"] != rec["reference"]["annotation_token"]]
        click("pick_target")
        box_name, box = boxes[0]
        click(box_name)
        last = [e for e in journal(jpath) if e.get("op") == "edit"][-1]
        check(last["kind"] == "correct_target" and last["id"] == ss_id and
              last["after"]["record"]["target"]["annotation_token"] == box["text"],
              "clicking a box corrects the target of %s to %s" % (ss_id, box["text"]))
        img = shot("4b_target_corrected.png")
        key("ctrl+z")
        check(journal(jpath)[-1].get("op") == "undo", "and Ctrl+Z undoes the correction")

        # 4c. Export to a path the user types.
        out_path = os.path.join(tmp, "exported by hand.jsonl")
        click("export_path")
        # ImGui's own keys (select all in a field) are read as held or not at each frame: hold
        # them across frames, or a loaded machine sees neither the press nor the release.
        subprocess.run(["xdotool", "keydown", "ctrl+a"], env=env, check=True)
        settle()
        subprocess.run(["xdotool", "keyup", "ctrl+a"], env=env, check=True)
        settle()
        subprocess.run(["xdotool", "type", "--delay", "20", out_path], env=env, check=True)
        settle()
        check(ui_items(ui)["export_path"]["text"] == out_path, "the export path field holds the typed path")
        click("export")
        check(os.path.exists(out_path) and sum(1 for _ in open(out_path)) > 0,
              "Export corrected QA writes the typed path (%s)" % ui_items(ui)["export"]["text"])

        # 4d. Open a dataroot by browsing to it: Open..., Browse, up one folder, into data/, use it.
        click("open_files")
        click("browse_dataroot")
        check(ui_items(ui)["browse_folder"]["text"] == os.path.realpath(fx["dataroot"]),
              "Browse starts in the dataroot field's folder (%s)" % ui_items(ui)["browse_folder"]["text"])
        click("browse_up")
        shot("4d_browser.png")
        check("browse_entry_data" in ui_items(ui) and "browse_entry_qa.jsonl" not in ui_items(ui),
              "one folder up it lists the folder data/ and, for a dataroot, no files")
        click("browse_entry_data")
        click("browse_use_folder")
        click("open_dataroot")
        status = ui_items(ui)["status"]["text"]
        check(status.startswith("opened " + os.path.realpath(fx["dataroot"])) and "keyframes" in status,
              "the browsed dataroot opens: %s" % status)
        click("open_files")  # closed again

        # 5. SIGKILL in the middle of annotating; reopening restores every journaled change.
        click("row4")
        killed_id = ui_items(ui)["row4"]["text"]
        click("wrong")
        entries = len([e for e in journal(jpath) if e.get("op") != "header"])
        os.kill(studio.proc.pid, signal.SIGKILL)
        studio.proc.wait()
        check(entries == 6, "6 changes journaled before the kill (got %d)" % entries)
        out = os.path.join(tmp, "5_reopened.png")
        res = subprocess.run([a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--traces", fx["traces"],
                              "--layout", "annotate", "--select", killed_id, "--screenshot", out],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
        check(res.returncode == 0 and "restored %d journaled changes" % entries in res.stdout,
              "reopening after SIGKILL restores the %d changes: %s" % (entries, res.stdout.strip().splitlines()[:1]))
        return 1 if FAILURES else 0
    finally:
        if studio and studio.alive():
            studio.proc.terminate()
            try:
                studio.proc.wait(10)
            except subprocess.TimeoutExpired:
                studio.proc.kill()
        xvfb.terminate()
        xvfb.wait()
        if a.keep:
            os.makedirs(a.keep, exist_ok=True)
            for f in os.listdir(tmp):
                if f.endswith((".png", ".log", ".json", ".journal")):
                    shutil.copy(os.path.join(tmp, f), a.keep)
            shutil.copy(fx["qa"] + ".journal", a.keep) if os.path.exists(fx["qa"] + ".journal") else None
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

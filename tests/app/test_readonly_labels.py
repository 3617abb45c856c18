#!/usr/bin/env python3
"""A QA file whose labels cannot be edited opens read-only instead of failing: with its journal
held by another process (an flock, as a second studio holds it), with a journal that cannot be
opened (a folder in its place) and in a folder nobody may write (chattr +i, which holds for root).
The studio exits 0, shows every record, names the reason in the status line and in a banner of the
window (--ui-map after a headless frame), and writes nothing: the QA file and the journal keep
their bytes.

usage: test_readonly_labels.py --studio BIN --fixture BIN"""
import argparse
import fcntl
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

from studio_test_util import make_fixture


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--fixture", required=True)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sl_readonly_")
    failures = []
    try:
        fx = make_fixture(a.fixture, tmp)
        with open(fx["qa"]) as f:
            n_records = sum(1 for line in f if line.strip())
        env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(tmp, "xdg"), XDG_CACHE_HOME=os.path.join(tmp, "cache"))
        env.pop("DISPLAY", None)
        journal = fx["qa"] + ".journal"

        def run(name, want_reason):
            ui_map = os.path.join(tmp, name + ".json")
            res = subprocess.run([a.studio, "--dataroot", fx["dataroot"], "--qa", fx["qa"], "--layout", "annotate",
                                  "--screenshot", os.path.join(tmp, name + ".png"), "--ui-map", ui_map],
                                 env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=180)
            out = res.stdout
            print(out.strip())
            if res.returncode != 0:
                failures.append("%s: exit %d" % (name, res.returncode))
                return
            if "%d records; labels read-only:" % n_records not in out or want_reason not in out:
                failures.append("%s: the status line does not say read-only with '%s'" % (name, want_reason))
            with open(ui_map) as f:
                items = json.load(f)["items"]
            banner = items.get("labels_readonly", {}).get("text", "")
            if want_reason not in banner or "nothing is written" not in banner:
                failures.append("%s: no read-only banner naming '%s' in the window (got %r)" % (name, want_reason, banner))

        # A journal exists (an earlier session) and another process holds its lock.
        subprocess.run([a.studio, "--qa", fx["qa"], "--screenshot", os.path.join(tmp, "first.png")], env=env,
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        before = (digest(fx["qa"]), digest(journal))
        with open(journal, "rb") as held:
            fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
            run("locked", "the journal is open in another process")
        if (digest(fx["qa"]), digest(journal)) != before:
            failures.append("locked: the QA file or the journal changed")

        # The journal cannot be opened at all.
        os.remove(journal)
        os.mkdir(journal)
        qa_before = digest(fx["qa"])
        run("unopenable", journal)
        if digest(fx["qa"]) != qa_before or os.listdir(journal):
            failures.append("unopenable: something was written")

        # A read-only folder. Root writes anywhere, so the folder is made immutable (chattr +i),
        # which stops root too; where chattr is not available that part is skipped.
        ro = os.path.join(tmp, "read-only")
        os.mkdir(ro)
        shutil.copy(fx["qa"], os.path.join(ro, "qa.jsonl"))
        if subprocess.run(["chattr", "+i", ro], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            try:
                fx["qa"] = os.path.join(ro, "qa.jsonl")
                journal = fx["qa"] + ".journal"
                run("read_only_folder", "cannot create the journal")
                if os.listdir(ro) != ["qa.jsonl"]:
                    failures.append("read_only_folder: something was written into the folder")
            finally:
                subprocess.run(["chattr", "-i", ro])
        else:
            print("skipped: chattr +i is not available here, the read-only folder case is not run")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

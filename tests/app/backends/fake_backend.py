"""A fake backend for the studio's tests (docs/backend.md, protocol 1): it answers hello and
encode like a real one and hands each answer request to the script that imports it, which
misbehaves. When $SL_FAKE_BACKEND_PIDS names a file, the process appends its pid to it, so a
test can check that the client stopped it."""
import json
import os
import sys


def reply(obj):
    sys.stdout.write(json.dumps(obj, separators=(",", ":")) + "\n")
    sys.stdout.flush()


def serve(name, on_answer):
    pids = os.environ.get("SL_FAKE_BACKEND_PIDS")
    if pids:
        with open(pids, "a") as f:
            f.write("%d\n" % os.getpid())
    for line in sys.stdin:
        if not line.strip():
            continue
        req = json.loads(line)
        op = req.get("op")
        if op == "hello":
            reply({"id": req.get("id"), "ok": True, "name": name, "variant": "hostile", "protocol": 1})
        elif op == "encode":
            reply({"id": req.get("id"), "ok": True})
        else:
            on_answer(req)

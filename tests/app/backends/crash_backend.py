#!/usr/bin/env python3
"""A backend that dies in the middle of its answer: half a reply line, a word on stderr, exit 3."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fake_backend import serve  # noqa: E402


def answer(req):
    sys.stdout.write('{"id":%s,"ok":true,"trace":{"format":2,"qa_id":' % json.dumps(req.get("id")))
    sys.stdout.flush()
    sys.stderr.write("crash_backend: giving up half-way through the answer\n")
    sys.stderr.flush()
    os._exit(3)


serve("crash_backend", answer)

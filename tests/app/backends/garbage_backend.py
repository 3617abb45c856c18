#!/usr/bin/env python3
"""A backend that answers with a line that is not a reply (and goes on running)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fake_backend import serve  # noqa: E402


def answer(req):
    sys.stdout.write("<html><body>502 Bad Gateway</body></html>\n")
    sys.stdout.flush()


serve("garbage_backend", answer)

#!/usr/bin/env python3
"""A backend that never answers: on the first answer request it sleeps forever."""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fake_backend import serve  # noqa: E402


def answer(req):
    while True:
        time.sleep(3600)


serve("hang_backend", answer)

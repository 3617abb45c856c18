#!/usr/bin/env python3
"""Parses an SVG figure with xml.etree and checks what it must hold: the svg root with the
figure's size, at least MIN of each drawing element, and each expected string as the text of a
<text> element (text stays text).

usage: svg_check.py FILE --size W H [--min ELEMENT=N ...] [--text STRING ...]"""
import argparse
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--size", nargs=2, type=float, required=True)
    ap.add_argument("--min", action="append", default=[], help="ELEMENT=N")
    ap.add_argument("--text", action="append", default=[])
    a = ap.parse_args()
    try:
        root = ET.parse(a.file).getroot()
    except ET.ParseError as e:
        print("FAIL: %s is not well-formed XML: %s" % (a.file, e))
        return 1
    if root.tag != NS + "svg":
        print("FAIL: root element is %s, not svg" % root.tag)
        return 1
    if (float(root.get("width")), float(root.get("height"))) != tuple(a.size):
        print("FAIL: size %sx%s, expected %gx%g" % (root.get("width"), root.get("height"), *a.size))
        return 1
    counts = {}
    for el in root.iter():
        counts[el.tag[len(NS):]] = counts.get(el.tag[len(NS):], 0) + 1
    for spec in a.min:
        name, n = spec.split("=")
        if counts.get(name, 0) < int(n):
            print("FAIL: %d <%s> elements, expected at least %s" % (counts.get(name, 0), name, n))
            return 1
    texts = [el.text or "" for el in root.iter(NS + "text")]
    for want in a.text:
        if not any(want in t for t in texts):
            print("FAIL: no <text> holds %r (%d text elements)" % (want, len(texts)))
            return 1
    print("ok   %s: %s" % (a.file, ", ".join("%d %s" % (counts[k], k) for k in sorted(counts))))
    return 0


if __name__ == "__main__":
    sys.exit(main())

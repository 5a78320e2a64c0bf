#!/usr/bin/python3
"""Fails when a document outgrows its bar: the README is the newcomer's
page (its two commands and a map of the rest), docs/performance.md the
method, the current figures and the levers (dated tables by host go to
results/bench/).

  /usr/bin/python3 tests/docs_check/check_document_sizes.py [ROOT]"""
import os
import sys

LIMITS = (("README.md", "lines", 220), ("docs/performance.md", "bytes", 12000))


def size(path, unit):
    if unit == "lines":
        with open(path, encoding="utf-8") as f:
            return sum(1 for _ in f)
    return os.path.getsize(path)


def main(root):
    failed = False
    for name, unit, limit in LIMITS:
        n = size(os.path.join(root, name), unit)
        if n > limit:
            print("%s: %d %s, more than its %d" % (name, n, unit, limit))
            failed = True
        else:
            print("%s: %d %s (at most %d)" % (name, n, unit, limit))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")))

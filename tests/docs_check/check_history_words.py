#!/usr/bin/python3
"""Fails on words about how the work was organised (rounds, issue numbers,
build hashes, sessions) in the documents and the code's comments: they
describe the software as it is; history lives in git. The patterns are in
history_words.txt beside this file.

  /usr/bin/python3 tests/docs_check/check_history_words.py [ROOT]"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DOCUMENTS = ("README.md", "ARCHITECTURE.md", "docs", "log_format/FORMAT.md")
CODE = ("engine", "log_format", "reanalysis", "campaign", "tests", "examples", "bench", "python", "scripts",
        "docs/scripts", "CMakeLists.txt", "cmake", ".ci")
CODE_SUFFIXES = (".h", ".cpp", ".py", ".sh", ".txt", ".cmake", ".ini", ".in")
SKIP = (os.path.join("tests", "docs_check"), os.path.join("tests", "lammps_reference"))


def patterns():
    out = []
    for line in open(os.path.join(HERE, "history_words.txt")):
        line = line.rstrip("\n")
        if line and not line.startswith("#"):
            out.append(re.compile(line, re.IGNORECASE))
    return out


def files(root, entries, suffixes):
    for entry in entries:
        path = os.path.join(root, entry)
        if os.path.isfile(path):
            yield path
        for base, dirs, names in os.walk(path):
            dirs[:] = [d for d in dirs if d not in ("__pycache__", "figures")]
            if any(os.path.relpath(base, root).startswith(s) for s in SKIP):
                continue
            for name in names:
                if name.endswith(suffixes) or (suffixes == (".md",) and name.endswith(".md")):
                    yield os.path.join(base, name)


def comment(path, line):
    """The part of a code line that is prose: its comment (the whole line in a document)."""
    if path.endswith(".md"):
        return line
    marker = "//" if path.endswith((".h", ".cpp")) else "#"
    at = line.find(marker)
    return line[at:] if at >= 0 else ""


# Phrases the patterns must catch, and prose they must leave alone: the
# check's own test, run before the documents are read.
CAUGHT = ("a third round of tuning", "as in issue 6's campaigns", "since stop 15", "with build 3002aef",
          "the build of commit 4c0f23f", "an earlier build gave", "scratch experiments, builds not kept",
          "on this project's VM", "this session", "see SPEC.md", "collapse is not done here")
LEFT_ALONE = ("round-off after one step", "a value rounded to nearest", "measured 2026-12-17 on one core",
              "the MultiscaleSession of a log", "0xffffffff", "round(hy / W) boxes along y")


def selfTest(checks):
    for phrase in CAUGHT:
        if not any(p.search(phrase) for p in checks):
            raise SystemExit("history_words.txt misses: %r" % phrase)
    for phrase in LEFT_ALONE:
        if any(p.search(phrase) for p in checks):
            raise SystemExit("history_words.txt flags plain prose: %r" % phrase)


def main(root):
    checks = patterns()
    selfTest(checks)
    found = []
    seen = set()
    for path in list(files(root, DOCUMENTS, (".md",))) + list(files(root, CODE, CODE_SUFFIXES)):
        if path in seen:
            continue
        seen.add(path)
        with open(path, errors="replace") as f:
            for number, line in enumerate(f, 1):
                prose = comment(path, line)
                for p in checks:
                    m = p.search(prose)
                    if m:
                        found.append("%s:%d: '%s' (%s)" % (os.path.relpath(path, root), number, m.group(0), p.pattern))
    for f in found:
        print(f)
    if found:
        print("%d lines speak of the work's history, not of the software (tests/docs_check/history_words.txt)"
              % len(found))
        return 1
    print("no history words in the documents and comments")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..")))

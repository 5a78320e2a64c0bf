#!/usr/bin/python3
"""Which builds made the committed run summaries: for each folder of
summaries under RESULTS, how many came from a build of a committed tree and
how many from one of an uncommitted tree ("-dirty"), for the engine that ran
the run and for the summarizer, then every summary with either build dirty.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/summary_provenance.py [RESULTS=results]

Prints markdown (the tables of results/README.md, "Provenance")."""
import collections
import glob
import os
import sys

import h5py


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def summaries(results):
    for path in sorted(glob.glob(os.path.join(results, "**", "*.h5"), recursive=True)):
        with h5py.File(path, "r") as f:
            if text(f.attrs.get("format", "")) != "grainlog-summary":
                continue
            yield path, text(f.attrs["log_program_version"]), text(f.attrs["program_version"])


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else "results"
    rows = list(summaries(results))
    by_folder = collections.OrderedDict()
    for path, engine, summarizer in rows:
        counts = by_folder.setdefault(os.path.dirname(path), collections.Counter())
        counts["all"] += 1
        counts["engine"] += engine.endswith("-dirty")
        counts["summarizer"] += summarizer.endswith("-dirty")
        counts["either"] += engine.endswith("-dirty") or summarizer.endswith("-dirty")
    print("| folder | summaries | run by a dirty engine | summarized by a dirty build | either |")
    print("|---|---|---|---|---|")
    for folder, c in by_folder.items():
        print(f"| {folder} | {c['all']} | {c['engine']} | {c['summarizer']} | {c['either']} |")
    total = sum(c["all"] for c in by_folder.values())
    either = sum(c["either"] for c in by_folder.values())
    print(f"\n{either} of {total} summaries involve a dirty build:\n")
    print("| summary | engine | summarizer |")
    print("|---|---|---|")
    for path, engine, summarizer in rows:
        if engine.endswith("-dirty") or summarizer.endswith("-dirty"):
            print(f"| {os.path.relpath(path, results)} | {engine} | {summarizer} |")


if __name__ == "__main__":
    main()

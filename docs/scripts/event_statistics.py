#!/usr/bin/env python3
"""Statistics of a run's slip onsets behind the stream's encoding (docs/log.md).

Reads the events CSV of `grainlog-reanalyze events LOG` and prints: distinct
contact pairs and onsets per pair; the median j - i (grain ids follow
strips of the initial gas); and, within windows of --window steps (the stream's blocks
end every 100 sqrt(N) steps), the fraction of onsets that repeat a pair
already seen in the window, and the median and 90th percentile of that
pair's rank among the window's recent pairs (most recent 0).

  build/bin/grainlog-reanalyze events LOG > events.csv
  /usr/bin/python3 docs/scripts/event_statistics.py events.csv --window 5000
"""
import argparse

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("events_csv")
    ap.add_argument("--window", type=int, default=5000)
    args = ap.parse_args()
    d = np.loadtxt(args.events_csv, delimiter=",", skiprows=1, ndmin=2)
    step, i, j = d[:, 0].astype(np.int64), d[:, 1].astype(np.int64), d[:, 2].astype(np.int64)
    pairs = i * (1 << 32) + j
    distinct = len(np.unique(pairs))
    print(f"onsets {len(step)}, distinct pairs {distinct}, onsets per pair {len(step) / distinct:.1f}")
    print(f"j - i: median {np.median(j - i):.0f}, 90th percentile {np.percentile(j - i, 90):.0f}")
    repeats, ranks = 0, []
    window = step // args.window
    start = 0
    while start < len(step):
        end = start
        while end < len(step) and window[end] == window[start]:
            end += 1
        recent = []
        for k in range(start, end):
            p = pairs[k]
            if p in recent:
                r = recent.index(p)
                ranks.append(r)
                repeats += 1
                recent.pop(r)
            recent.insert(0, p)
        start = end
    ranks = np.array(ranks)
    print(f"windows of {args.window} steps: {repeats / len(step):.2f} of the onsets repeat a pair of their window; "
          f"its rank: median {np.median(ranks):.0f}, 90th percentile {np.percentile(ranks, 90):.0f}")


if __name__ == "__main__":
    main()

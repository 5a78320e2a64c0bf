#!/usr/bin/python3
"""docs/tradeoffs.md, "Arithmetic precision": how many of a run's slip onsets
are a contact's return to sliding soon after its previous onset (within
WITHIN steps), up to eps1 = EPS1 -- the flicker of contacts on the Coulomb
cone -- for runs given as log directories.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/onset_repeats.py [--within STEPS] [--eps1 E] LOG..."""
import argparse
import os
import sys

import numpy as np

import grainlog


def repeats(directory, within, eps1):
    log = grainlog.open_log(directory)
    m = log.macro()
    biaxial = m[m["phase"] == "biaxial"]
    start, end = int(biaxial["step"][0]), int(biaxial["step"][biaxial["eps1"] <= eps1][-1])
    ev = log.events(start, end)
    key = (ev["i"].astype(np.int64) << 32) | ev["j"].astype(np.int64)
    order = np.lexsort((ev["step"], key))
    k, step = key[order], ev["step"][order]
    again = (k[1:] == k[:-1]) & (step[1:] - step[:-1] <= within)
    return len(ev["step"]), int(again.sum())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--within", type=int, default=100)
    p.add_argument("--eps1", type=float, default=0.003)
    p.add_argument("logs", nargs="+")
    a = p.parse_args()
    print("| log | onsets up to eps1 = %g | of them within %d steps of the contact's previous onset |" % (a.eps1, a.within))
    print("|---|---|---|")
    for d in a.logs:
        n, r = repeats(d, a.within, a.eps1)
        print("| %s | %d | %d (%.1f%%) |" % (d, n, r, 100.0 * r / max(n, 1)))


if __name__ == "__main__":
    main()

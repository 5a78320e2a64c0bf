#!/usr/bin/python3
"""docs/reproduction.md, "The loading rate": tau_c and the median inertial
number before it at each loading rate, over the run summaries of the
groups given (mean +- standard error over samples), and the difference of
the two rates' tau_c with its error.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/rate_table.py SLOW_GROUP_DIR FAST_GROUP_DIR"""
import glob
import math
import os
import sys

from group_comparison import grainlog, mean_and_error, mean_err, stress_controlled


def group(folder):
    runs = sorted(glob.glob(os.path.join(folder, "seed_*.h5")))
    rows = [stress_controlled(grainlog.open_summary(p)) for p in runs]
    rate = grainlog.open_summary(runs[0]).config["biaxial.dsigma1"] if runs else "-"
    return rate, rows


def main(slow_folder, fast_folder):
    print("| dsigma1 | samples | tau_c | tau_c of each sample | median I before tau_c |")
    print("|---|---|---|---|---|")
    groups = [group(slow_folder), group(fast_folder)]
    for rate, rows in groups:
        print("| %s | %d | %s | %s | %s |" % (rate, len(rows), mean_err([r["tau_c"] for r in rows]),
                                             ", ".join("%.2f" % r["tau_c"] for r in rows),
                                             mean_err([r["median_I"] for r in rows])))
    (slow_m, slow_e), (fast_m, fast_e) = (mean_and_error([r["tau_c"] for r in rows]) for _, rows in groups)
    print("\ntau_c(%s) - tau_c(%s) = %.2f +- %.2f" % (groups[1][0], groups[0][0], fast_m - slow_m,
                                                   math.hypot(slow_e, fast_e)))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

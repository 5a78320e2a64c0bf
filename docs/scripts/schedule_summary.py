#!/usr/bin/python3
"""docs/tradeoffs.md, "The loading schedule": what a faster start
(biaxial.early_dsigma1 up to biaxial.early_until_tau, then the paper's
dsigma1) moves, paired on the same packings: the groups n2500 / n10000 of
examples/campaign_fast_prepare.ini (the paper's constant rate) against
n2500_schedule / n10000_schedule (the schedule, prepared_by the former).
Per sample: tau_c and l* of both studies at each Delta state, the paired
difference (mean +- standard error over pairs); per ensemble: chi4's beta
from grainlog-reanalyze chi4 on each group's summaries.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/schedule_summary.py [RESULTS=results/fast_prepare] [REANALYZE=build/bin/grainlog-reanalyze]"""
import csv
import glob
import os
import subprocess
import sys
import tempfile

import numpy as np

from group_comparison import grainlog, mean_and_error

PAIRS = (("n2500", "n2500_schedule"), ("n10000", "n10000_schedule"))
DELTAS = (0.42, 0.2, 0.1, 0.05, 0.02)


def l_star(s, study, delta):
    c = s.crossovers
    pick = (c["study"] == study) & np.isclose(c["state"], delta)
    if not pick.any():
        return float("nan"), 0
    k = int(np.flatnonzero(pick)[0])
    return float(c["l_star"][k]), int(c["bound"][k] != 0)


def quantities(path):
    s = grainlog.open_summary(path)
    q = {"tau_c": s.tau_c, "test_steps": float(s.macro["step"][-1] - s.macro["step"][0]), "bounds": 0}
    for study, name in (("stress_rate", "tau"), ("strain", "gamma")):
        for d in DELTAS:
            q["l_%s_%g" % (name, d)], bound = l_star(s, study, d)
            q["bounds"] += bound
    return q


def by_seed(folder):
    return {os.path.basename(p): quantities(p) for p in sorted(glob.glob(os.path.join(folder, "seed_*.h5")))}


def paired_text(values):
    v = [x for x in values if x == x]
    if len(v) < 2:
        return "-"
    return "%.4g +- %.2g" % mean_and_error(v)


def mean_text(values):
    v = [x for x in values if x == x]
    if len(v) < 2:
        return "-"
    return "%.4g +- %.2g" % mean_and_error(v)


def chi4_betas(reanalyze, paths):
    """network -> (beta by Delta, error, beta pooled, error) of these summaries."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([reanalyze, "chi4"] + paths + ["--out", out], check=True, stdout=subprocess.DEVNULL)
        found = glob.glob(os.path.join(out, "grains_*", "chi4_summary.csv")) + glob.glob(os.path.join(out, "chi4_summary.csv"))
        with open(found[0]) as f:
            return {r["network"]: (float(r["beta_by_delta"]), float(r["beta_by_delta_err"]),
                                   float(r["beta"]), float(r["beta_err"])) for r in csv.DictReader(f)}


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/fast_prepare"
    reanalyze = sys.argv[2] if len(sys.argv) > 2 else "build/bin/grainlog-reanalyze"
    for constant_name, schedule_name in PAIRS:
        scheduled = by_seed(os.path.join(root, schedule_name))
        if not scheduled:
            continue
        constant = by_seed(os.path.join(root, constant_name))
        seeds = [s for s in scheduled if s in constant]
        print("**%s**: %d pairs (%s)." % (constant_name, len(seeds), ", ".join(s[5:9] for s in seeds)))
        print()
        print("| quantity | constant rate | schedule | schedule - constant, paired |")
        print("|---|---|---|---|")
        keys = [("test_steps", "steps of the test"), ("tau_c", "tau_c / sigma3")]
        keys += [("l_tau_%g" % d, "l*_tau, Delta = %g" % d) for d in DELTAS]
        keys += [("l_gamma_%g" % d, "l*_gamma, Delta = %g" % d) for d in DELTAS]
        for key, label in keys:
            a = [constant[s][key] for s in seeds]
            b = [scheduled[s][key] for s in seeds]
            print("| %s | %s | %s | %s |" % (label, mean_text(a), mean_text(b),
                                              paired_text([y - x for x, y in zip(a, b)])))
        print()
        print("Lower bounds among these l*: %d constant, %d schedule." % (
            sum(constant[s]["bounds"] for s in seeds), sum(scheduled[s]["bounds"] for s in seeds)))
        betas = [chi4_betas(reanalyze, [os.path.join(root, g, s) for s in seeds]) for g in (constant_name, schedule_name)]
        print()
        print("| chi4's beta (bootstrap error) | constant rate | schedule |")
        print("|---|---|---|")
        for network in ("all", "major", "minor"):
            for k, way in ((0, "by Delta"), (2, "pooled")):
                print("| %s, %s | %.3g +- %.2g | %.3g +- %.2g |" % (
                    network, way, betas[0][network][k], betas[0][network][k + 1],
                    betas[1][network][k], betas[1][network][k + 1]))
        print()


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""docs/tradeoffs.md, "The fast preparation": the packings that the fast
preparation (prepare.fire_alpha) makes against the damped preparation's,
and what the biaxial test then measures, over the run summaries of
examples/campaign_fast_prepare.ini and of the committed ensembles of the
same sizes and loading rate (mean +- standard error over samples; the seeds
are shared, so the differences are also paired by seed).

  PYTHONPATH=python /usr/bin/python3 docs/scripts/preparation_summary.py [FAST=results/fast_prepare]

The last columns say how far apart the two means are, in standard errors of
their difference, and the paired difference; a quantity more than 2 of
them apart is marked."""
import glob
import math
import os
import sys

import numpy as np

from group_comparison import grainlog, mean_and_error

DAMPED = {"n2500": "results/small/n2500", "n10000": "results/n10000/n10000"}
DELTAS = (0.42, 0.2, 0.1)  # the l*_tau states compared


def l_star_tau(s, delta):
    """The stress-rate study's l* at the Delta state `delta` (Dmax), and
    whether it is a bound."""
    c = s.crossovers
    pick = (c["study"] == "stress_rate") & np.isclose(c["state"], delta)
    if not pick.any():
        return float("nan"), False
    k = int(np.flatnonzero(pick)[0])
    return float(c["l_star"][k]), bool(c["bound"][k])


def quantities(path):
    s = grainlog.open_summary(path)
    o = s.outcome
    q = {"seed": int(s.config["grains.seed"]),
         "prepare_steps": float(s.macro["step"][0]),
         "phi": float(o["prepared_phi"]),
         "z_star": float(o["prepared_z_star"]),
         "rattlers": float(o["prepared_rattler_fraction"]),
         "tau_c": s.tau_c}
    for d in DELTAS:
        q["l_star_%g" % d], q["bound_%g" % d] = l_star_tau(s, d)
    return q


def read_group(folder):
    rows = [quantities(p) for p in sorted(glob.glob(os.path.join(folder, "seed_*.h5")))]
    return {r["seed"]: r for r in rows}


def cell(values):
    v = [x for x in values if x == x]
    if len(v) < 2:
        return "-", float("nan"), float("nan")
    m, e = mean_and_error(v)
    return "%.5g +- %.2g" % (m, e), m, e


ROWS = [("prepare_steps", "steps to the preparation's equilibrium"),
        ("phi", "phi_i"),
        ("z_star", "z*_i"),
        ("rattlers", "rattler fraction x_0"),
        ("tau_c", "tau_c / sigma3")] + [("l_star_%g" % d, "l*_tau at Delta = %g (Dmax)" % d) for d in DELTAS]


def table(name, damped, fast):
    seeds = sorted(set(damped) & set(fast))
    out = ["**N = %s**: damped n = %d, fast n = %d, %d seeds in both." % (name[1:], len(damped), len(fast), len(seeds)),
           "",
           "| quantity | damped | fast | (fast - damped) / s.e. | fast - damped, paired |",
           "|---|---|---|---|---|"]
    for key, label in ROWS:
        a_text, a, ea = cell([r[key] for r in damped.values()])
        b_text, b, eb = cell([r[key] for r in fast.values()])
        apart = (b - a) / math.hypot(ea, eb) if ea == ea and eb == eb and (ea or eb) else float("nan")
        pairs = [fast[s][key] - damped[s][key] for s in seeds]
        p_text, _, _ = cell(pairs)
        mark = " **(> 2)**" if abs(apart) > 2 else ""
        out.append("| %s | %s | %s | %.2f%s | %s |" % (label, a_text, b_text, apart, mark, p_text))
    if key.startswith("l_star"):
        bounds = ", ".join("Delta = %g: %d of %d damped, %d of %d fast" % (
            d, sum(r["bound_%g" % d] for r in damped.values()), len(damped),
            sum(r["bound_%g" % d] for r in fast.values()), len(fast)) for d in DELTAS)
        out += ["", "Lower bounds among the l*_tau (the crossover at the last rung): " + bounds + "."]
    steps = [r["prepare_steps"] for r in fast.values()]
    if steps:
        out += ["", "Fast preparation steps: median %.3g, largest %.3g." % (np.median(steps), max(steps))]
    return "\n".join(out)


def main():
    fast_root = sys.argv[1] if len(sys.argv) > 1 else "results/fast_prepare"
    for name, damped_folder in DAMPED.items():
        fast = read_group(os.path.join(fast_root, name))
        if not fast:
            continue
        print(table(name, read_group(damped_folder), fast))
        print()


if __name__ == "__main__":
    main()

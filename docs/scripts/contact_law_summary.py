#!/usr/bin/python3
"""docs/tradeoffs.md, "Contact law and cell control": what the lever arm
and the cell's control change, over the run summaries of
examples/campaign_contact_law.ini (mean +- standard error over samples;
the same seeds in every group, so differences are also paired by seed).

  /usr/bin/python3 docs/scripts/contact_law_summary.py [RESULTS=results/contact_law]"""
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import grainlog  # noqa: E402

GROUPS = (("contact_point", "lever arm at the contact point, spring rotated; stress control"),
          ("radius", "lever arm at the radius, spring projected (LAMMPS); stress control"),
          ("strain_control", "contact point, rotated; strain control at d eps1/dt = 5e-6"))
EPS1_FIXED = 0.003  # slip onsets counted up to here: quasi-static in every group
PLATEAU = (0.005, 0.008)  # strain control: the plateau of tau


def quantities(path):
    s = grainlog.open_summary(path)
    m, ev = s.macro, s.slip_events
    strain = s.config.get("biaxial.control", "stress") == "strain"
    q = {"seed": int(s.config["grains.seed"])}
    if strain:
        q["tau_c"] = float(m["tau"].max())
        plateau = (m["eps1"] >= PLATEAU[0]) & (m["eps1"] <= PLATEAU[1])
        q["tau_plateau"] = float(m["tau"][plateau].mean()) if plateau.any() else float("nan")
        before = np.ones(len(m), dtype=bool)
    else:
        q["tau_c"] = s.tau_c
        q["tau_plateau"] = float("nan")
        before = m["tau"] < s.tau_c
    q["mu_macro"] = q["tau_c"] / (q["tau_c"] + 2.0)
    q["median_I"] = float(np.median(m["inertial_number"][1:][before[1:]]))
    loading = (m["tau"] > 1.0) & (m["tau"] < 1.8)
    q["sliding"] = float(m["sliding_fraction"][loading].mean())
    q["onsets_to_eps1"] = int(ev[m["eps1"] <= EPS1_FIXED].sum())
    q["onsets_to_tau_c"] = int(ev[before].sum()) if not strain else float("nan")
    q["eps1_at_tau_c"] = float(m["eps1"][np.argmax(m["tau"])]) if strain else float(m["eps1"][before][-1])
    return q


def mean_err(values):
    v = [x for x in values if x == x]
    if not v:
        return "-"
    m = sum(v) / len(v)
    if len(v) < 2:
        return "%.4g (n = 1)" % m
    e = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))
    return "%.4g +- %.2g" % (m, e)


def main(results):
    data = {}
    for group, _ in GROUPS:
        runs = sorted(glob.glob(os.path.join(results, group, "seed_*.h5")))
        data[group] = {q["seed"]: q for q in map(quantities, runs)}
    rows = (("tau_c / sigma3 (strain control: the peak of tau)", "tau_c"),
            ("tau on the plateau, eps1 in [0.005, 0.008]", "tau_plateau"),
            ("mu_macro = tau_c / (tau_c + 2)", "mu_macro"),
            ("eps1 at tau_c", "eps1_at_tau_c"),
            ("median I before tau_c", "median_I"),
            ("sliding fraction, tau in 1..1.8", "sliding"),
            ("slip onsets up to eps1 = %g" % EPS1_FIXED, "onsets_to_eps1"),
            ("slip onsets up to tau_c", "onsets_to_tau_c"))
    print("| quantity | " + " | ".join("%s (n = %d)" % (g, len(data[g])) for g, _ in GROUPS) + " | radius - contact_point, paired |")
    print("|---|" + "---|" * (len(GROUPS) + 1))
    for label, key in rows:
        cells = [mean_err([q[key] for q in data[g].values()]) for g, _ in GROUPS]
        seeds = sorted(set(data["radius"]) & set(data["contact_point"]))
        paired = mean_err([data["radius"][k][key] - data["contact_point"][k][key] for k in seeds]) if seeds else "-"
        print("| %s | %s | %s |" % (label, " | ".join(cells), paired))
    print()
    for g, text in GROUPS:
        print("- %s: %s; seeds %s" % (g, text, " ".join(str(k) for k in sorted(data[g]))))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/contact_law")

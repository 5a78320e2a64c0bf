#!/usr/bin/python3
"""docs/tradeoffs.md, "Contact law and cell control": what the lever arm
and the cell's control change, over the run summaries of
examples/campaign_contact_law.ini (mean +- standard error over samples;
the same seeds in every group, so differences are also paired by seed).

  PYTHONPATH=python /usr/bin/python3 docs/scripts/contact_law_summary.py [RESULTS=results/contact_law]"""
import glob
import os
import sys

import numpy as np

from group_comparison import EPS1_FIXED, grainlog, mean_err, stress_controlled

GROUPS = (("contact_point", "lever arm at the contact point, spring rotated; stress control"),
          ("radius", "lever arm at the radius, spring projected (LAMMPS); stress control"),
          ("strain_control", "contact point, rotated; strain control at d eps1/dt = 5e-6"))
PLATEAU = (0.005, 0.008)  # strain control: the plateau of tau


def quantities(path):
    s = grainlog.open_summary(path)
    if s.config.get("biaxial.control", "stress") != "strain":
        q = stress_controlled(s)
        q["tau_plateau"] = float("nan")
        return q
    m, ev = s.macro, s.slip_events
    q = {"seed": int(s.config["grains.seed"]), "tau_c": float(m["tau"].max())}
    plateau = (m["eps1"] >= PLATEAU[0]) & (m["eps1"] <= PLATEAU[1])
    q["tau_plateau"] = float(m["tau"][plateau].mean()) if plateau.any() else float("nan")
    q["mu_macro"] = q["tau_c"] / (q["tau_c"] + 2.0)
    q["median_I"] = float(np.median(m["inertial_number"][1:]))
    loading = (m["tau"] > 1.0) & (m["tau"] < 1.8)
    q["sliding"] = float(m["sliding_fraction"][loading].mean())
    q["onsets_to_eps1"] = int(ev[m["eps1"] <= EPS1_FIXED].sum())
    q["onsets_to_tau_c"] = float("nan")
    q["eps1_at_tau_c"] = float(m["eps1"][np.argmax(m["tau"])])
    return q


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

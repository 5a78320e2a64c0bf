#!/usr/bin/python3
"""docs/tradeoffs.md, "Arithmetic precision": what numerics.precision = mixed
changes in the answers, over the run summaries of
examples/campaign_precision.ini (mean +- standard error over samples, and
mixed - double paired by seed).

  PYTHONPATH=python /usr/bin/python3 docs/scripts/precision_summary.py [RESULTS=results/precision]"""
import glob
import os
import sys

from group_comparison import EPS1_FIXED, grainlog, mean_err, stress_controlled

GROUPS = ("double", "mixed")


def smallest_delta_l_star(s, study):
    """l* of `study` at the smallest Delta the summary holds (NaN: none)."""
    c = s.crossovers
    rows = c["study"] == study
    if not rows.any():
        return float("nan")
    states = c["state"][rows]
    return float(c["l_star"][rows][states == states.min()][0])


def quantities(path):
    s = grainlog.open_summary(path)
    q = stress_controlled(s)
    q["precision"] = s.config.get("numerics.precision", "double")
    q["l_star_stress_rate"] = smallest_delta_l_star(s, "stress_rate")
    q["l_star_strain"] = smallest_delta_l_star(s, "strain")
    return q


def main(results):
    data = {}
    for group in GROUPS:
        runs = sorted(glob.glob(os.path.join(results, group, "seed_*.h5")))
        data[group] = {q["seed"]: q for q in map(quantities, runs)}
        wrong = [k for k, q in data[group].items() if q["precision"] != group]
        if wrong:
            sys.exit("%s/%s: seeds %s were run in another precision" % (results, group, wrong))
    rows = (("tau_c / sigma3", "tau_c"),
            ("mu_macro = tau_c / (tau_c + 2)", "mu_macro"),
            ("eps1 at tau_c", "eps1_at_tau_c"),
            ("sliding fraction, tau in 1..1.8", "sliding"),
            ("slip onsets up to eps1 = %g" % EPS1_FIXED, "onsets_to_eps1"),
            ("slip onsets up to tau_c", "onsets_to_tau_c"),
            ("l* of the stress rate at the smallest Delta (Dmax)", "l_star_stress_rate"),
            ("l* of the strain at the smallest Delta (Dmax)", "l_star_strain"))
    seeds = sorted(set(data["double"]) & set(data["mixed"]))
    print("| quantity | double (n = %d) | mixed (n = %d) | mixed - double, paired (n = %d) |"
          % (len(data["double"]), len(data["mixed"]), len(seeds)))
    print("|---|---|---|---|")
    for label, key in rows:
        cells = [mean_err([q[key] for q in data[g].values()]) for g in GROUPS]
        paired = mean_err([data["mixed"][k][key] - data["double"][k][key] for k in seeds]) if seeds else "-"
        print("| %s | %s | %s | %s |" % (label, cells[0], cells[1], paired))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/precision")

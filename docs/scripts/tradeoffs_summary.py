#!/usr/bin/python3
"""Tables of docs/tradeoffs.md from docs/scripts/tradeoffs.sh's runs.csv and
energy.csv: per knob, cost (particle-steps/s, log MB) beside the answers
(tau_c, I before tau_c, the macro curve's deviation from the finest variant
of the knob, l*_tau and l*_gamma at Delta = 0.05 with the strain window used,
<d gamma>/d eps_p, and the
energy error with zeta = 0 where the knob enters the equations of motion).

  PYTHONPATH=python /usr/bin/python3 docs/scripts/tradeoffs_summary.py runs.csv energy.csv"""
import csv
import os
import sys

import numpy as np

from grainlog.plots.macro_series import biaxial_part, read_macro, read_result, summary

# The finest (reference) value of each knob.
REFERENCE = {"time.step_factor": "0.01", "neighbor.skin": "1.0", "cell.mass_ratio": "1e-3",
             "output.profile": "full", "output.event_force_bits": "23", "biaxial.dsigma1": "1e-6",
             "output.strain_snapshot_precision": "float64", "output.snapshot_every_eps1": "5e-6"}
# Knobs that never enter the equations of motion: their runs move the grains
# exactly as the reference does (checked: the same macro.csv bytes).
OUTPUT_KNOBS = {"output.profile", "output.event_force_bits", "output.strain_snapshot_precision",
                "output.snapshot_every_eps1"}


def safe_summary(run):
    """summary(), or {} for a run too short or too fast for it (no quasi-static part)."""
    try:
        return summary(run)
    except (ValueError, KeyError, SystemExit):
        return {}


def eps1_deviation(run, reference, tau_limit):
    """max |eps1(tau) - eps1_ref(tau)| / eps1_ref(tau_limit) over tau < tau_limit."""
    a, b = biaxial_part(read_macro(os.path.join(run, "macro.csv"))), biaxial_part(read_macro(os.path.join(reference, "macro.csv")))
    grid = np.linspace(0.05, tau_limit, 200)
    ea = np.interp(grid, np.maximum.accumulate(a["tau"]), a["eps1"])
    eb = np.interp(grid, np.maximum.accumulate(b["tau"]), b["eps1"])
    return float(np.max(np.abs(ea - eb)) / eb[-1])


def energy_column(knob, value, energies, run_dir, ref_dir):
    """The energy error of an undamped gas (zeta = 0) at this knob value, or why there is none."""
    if (knob, value) in energies:
        return "%.1e" % energies[(knob, value)]
    if knob in OUTPUT_KNOBS:
        same = open(os.path.join(run_dir, "macro.csv"), "rb").read() == open(os.path.join(ref_dir, "macro.csv"), "rb").read()
        return "same trajectory" if same else "DIFFERENT trajectory"
    return "n/a (acts on the cell)"


def crossover(row, value_key, bound_key):
    """l* as printed: a bound (the curve still decays at the last rung below the cell) as >= x."""
    value = number(row[value_key])
    bound = row.get(bound_key) or "value"
    return {"lower": ">= %.3g" % value, "upper": "<= %.3g" % value}.get(bound, "%.3g" % value)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def main(path, energy_path):
    energies = {(r["knob"], r["value"]): number(r["energy_error"]) for r in csv.DictReader(open(energy_path))}
    rows = list(csv.DictReader(open(path)))
    knobs = []
    for r in rows:
        if r["knob"] not in knobs:
            knobs.append(r["knob"])
    for knob in knobs:
        mine = [r for r in rows if r["knob"] == knob]
        ref = next((r for r in mine if r["value"] == REFERENCE.get(knob)), mine[-1])
        ref_summary = safe_summary(ref["dir"])
        print("\n**%s** (reference: %s)\n" % (knob, ref["value"]))
        print("| value | particle-steps/s | steps | log MB | tau_c | max I, tau < 0.9 tau_c | eps1(tau) deviation "
              "| l*_tau(0.05) Dmax | strain window used | l*_gamma(0.05) Dmax | <d gamma>/d eps_p "
              "| energy error, zeta = 0 |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in mine:
            if not os.path.exists(os.path.join(r["dir"], "result.ini")):
                print("| %s | failed: see %s.log | | | | | | | | | | |" % (r["value"], r["dir"]))
                continue
            s = safe_summary(r["dir"])
            tau_c = s.get("tau_c") or float("nan")
            ref_tau_c = ref_summary.get("tau_c") or float("nan")
            limit = 0.9 * min(tau_c, ref_tau_c)
            dev = eps1_deviation(r["dir"], ref["dir"], limit) if limit == limit else float("nan")
            steps = read_result(r["dir"]).get("final_step", "nan")
            print("| %s | %.3g | %s | %.1f | %.3f | %.2e | %.1e | %s | %.2g | %s | %.3g | %s |" % (
                r["value"], number(r["particle_steps_per_s"]), steps, int(r["log_bytes"]) / 1e6, tau_c,
                s.get("max_I_below_0.9tau_c") or float("nan"), dev,
                crossover(r, "l_star_delta_0.05", "l_star_bound"), number(r["strain_window_used"]),
                crossover(r, "l_star_gamma_delta_0.05", "l_star_gamma_bound"), number(r["dgamma_per_deps_p"]),
                energy_column(knob, r["value"], energies, r["dir"], ref["dir"])))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

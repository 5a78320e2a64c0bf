#!/usr/bin/python3
"""Markdown tables of the multi-scale validation (docs/reanalysis.md) from
the tables that `grainlog-reanalyze figures LOG --out DIR` writes.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/reanalysis_summary.py NAME=DIR [NAME=DIR ...]

Per log and field: for each Delta, l* (q = 1) of the field and of its null
model, their ratio, the decay exponent rho of the field (least-squares slope
of log <x> against log L, the whole cell excluded) and rho' of the
fluctuation field beside its null's; then l* across the windows at the last
Delta. A crossover that is only a bound (l_star_bound lower or upper: the
curve still decays at the last rung below the cell, or is flat from the
second rung) is marked >= or <=.
"""
import csv
import os
import sys
from collections import OrderedDict

from grainlog.plots.multiscale_figures import decay_exponent  (the figures' fit of rho and rho')


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def curves(path):
    out = OrderedDict()
    for r in rows(path):
        if r["q"] != "1":
            continue
        key = (r["field"].endswith("-null"), r["state_step"], r["window_requested"])
        c = out.setdefault(key, {"delta": float(r["delta"]), "tau": float(r["tau"]), "used": r["window_used"],
                                 "L": [], "m": []})
        c["L"].append(float(r["L"]))
        c["m"].append(float(r["moment"]))
    return out


def crossover(path):
    out = {}
    for r in rows(path):
        if r["q"] == "1":
            out[(r["field"].endswith("-null"), r["state_step"], r["window_used"])] = (
                float(r["l_star"]), float(r["l_star_err"]), r.get("l_star_bound", "value"))
    return out


def shown(l, e, bound):
    """l* with its error, or the bound it is."""
    return {"lower": ">= %.1f" % l, "upper": "<= %.1f" % l}.get(bound, "%.1f +- %.1f" % (l, e))


def ratio(l, b, ln, bn):
    """l* / l*_null: bounded below when l* is, or l*_null bounded above; both kinds at once say nothing."""
    lower = b == "lower" or bn == "upper"
    upper = b == "upper" or bn == "lower"
    if lower and upper:
        return "-"
    return (">= %.2f" if lower else "<= %.2f" if upper else "%.2f") % (l / ln)


def field_tables(name, directory, prefix, symbol):
    data = curves("%s/%s_states.csv" % (directory, prefix))
    fluct = curves("%s/%s_fluctuation_states.csv" % (directory, prefix))
    lstar = crossover("%s/%s_states_crossover.csv" % (directory, prefix))
    first = next(iter(data.values()))
    tau_c = first["tau"] / (1 - first["delta"])
    L_max = first["L"][-1]
    print("\n%s, %s (tau_c = %.3f, cell L = %.1f Dmax)\n" % (name, symbol, tau_c, L_max))
    print("| Delta | l* / Dmax | l*_null | l* / l*_null | rho | rho' fluctuation | rho' null |")
    print("|---|---|---|---|---|---|---|")
    for (null, step, window), c in data.items():
        if null:
            continue
        l, e, b = lstar[(False, step, c["used"])]
        ln, en, bn = lstar[(True, step, c["used"])]
        f = fluct[(False, step, window)]
        fn = fluct[(True, step, window)]
        print("| %.3f | %s | %s | %s | %.2f | %.2f | %.2f |" % (
            c["delta"], shown(l, e, b), shown(ln, en, bn), ratio(l, b, ln, bn), decay_exponent(c["L"], c["m"]),
            decay_exponent(f["L"], f["m"]), decay_exponent(fn["L"], fn["m"])))
    windows = curves("%s/%s_windows.csv" % (directory, prefix))
    wstar = crossover("%s/%s_windows_crossover.csv" % (directory, prefix))
    print("\nwindows at Delta = %.3f:\n" % next(iter(windows.values()))["delta"])
    print("| window | used | l* / Dmax | l*_null | rho |")
    print("|---|---|---|---|---|")
    for (null, step, window), c in windows.items():
        if null:
            continue
        l, e, b = wstar[(False, step, c["used"])]
        ln, en, bn = wstar[(True, step, c["used"])]
        print("| %s | %s | %s | %s | %.2f |" % (window, c["used"], shown(l, e, b), shown(ln, en, bn),
                                                decay_exponent(c["L"], c["m"])))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for arg in sys.argv[1:]:
        name, directory = arg.split("=", 1)
        field_tables(name, directory, "fig4_stress_rate", "stress rate tau-dot, window T")
        field_tables(name, directory, "fig5_strain", "strain d gamma, window d eps_p")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Where a collapse fit's's lowest residual lies, sign constraints off.

An independent probe of `grainlog-reanalyze collapse` (docs/reanalysis.md,
"Over ensembles of logs"): the same ensemble means per (N, Delta), the same
censored residuals on log l* (a lower bound costs nothing while the model
lies above it, an upper bound the other way round), the same model
l* = L^d / (Delta^nu L^d + C), fitted with scipy's least_squares from a grid
of starts, once with C of either sign and once with C > 0 (as log C), d of
either sign both times. grainlog's fit keeps only minima with positive nu,
C and d ("valid"); this shows what lies below them.

    /usr/bin/python3 results/n45000/collapse_probe.py OUT/collapse/collapse_points.csv [strain]

Where grainlog's valid minimum is the lowest (the strain field), the probe
finds it too: a check of the probe.
"""
import sys

import numpy as np
import pandas as pd
from scipy.optimize import least_squares


def ensemble_means(points_csv, field):
    df = pd.read_csv(points_csv)
    df = df[df.fit == field].copy()
    df["size"] = df.groupby("grains").L.transform("mean")
    rows = []
    for (_, delta), g in df.groupby(["grains", "control"]):
        lower = (g.l_star_bound == "lower").any()
        upper = (g.l_star_bound == "upper").any()
        if lower and upper:
            continue  # a mean over both kinds of bound says nothing
        rows.append((g["size"].iloc[0], delta, g.measure.mean(), "lower" if lower else "upper" if upper else "value"))
    return map(np.array, zip(*rows))


def main(points_csv, field):
    size, delta, l_star, bound = ensemble_means(points_csv, field)

    def residuals(p, c_positive):
        nu, c, d = p
        c = np.exp(c) if c_positive else c
        with np.errstate(over="ignore"):
            denominator = delta**nu * size**d + c
        model = np.where(denominator > 0, d * np.log(size) - np.log(np.abs(denominator) + 1e-300), -50.0)
        r = model - np.log(l_star)
        r = np.where((bound == "lower") & (r > 0), 0.0, r)
        return np.where((bound == "upper") & (r < 0), 0.0, r)

    print(f"{len(size)} points, {(bound != 'value').sum()} bounds")
    for c_positive, c_starts in ((False, (-5.0, -1.0, 0.1, 1.0, 10.0)), (True, (np.log(0.1), 0.0, np.log(10.0)))):
        best = None
        for nu0 in (0.5, 1.0, 1.5, 2.5):
            for c0 in c_starts:
                for d0 in (0.5, 1.0, 1.5):
                    fit = least_squares(residuals, [nu0, c0, d0], args=(c_positive,))
                    if best is None or fit.cost < best.cost:
                        best = fit
        nu, c, d = best.x
        c = np.exp(c) if c_positive else c
        label = "C > 0" if c_positive else "C of either sign"
        print(f"lowest residual, {label}: nu = {nu:.3g}, C = {c:.3g}, d = {d:.3g}, "
              f"rms log residual = {np.sqrt(2 * best.cost / len(size)):.3g}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "stress_rate")

"""The collapses of grainlog-reanalyze collapse: top, l* against Delta (or
xi) for each size with the fitted model; bottom, the data collapse
l*/L^d against x L^(d/e), on which every size falls on 1/(y^e + C).
Usage: collapse_figure.py DIR MEASURE   (reads DIR/collapse_points.csv and
DIR/collapse_fit.csv, writes DIR/collapse.png)"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .figure_file import save_figure  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def finite_power(base, exponent):
    """Whether base ** exponent is a finite double."""
    try:
        return math.isfinite(base ** exponent)
    except OverflowError:
        return False


def main(folder, measure):
    points = rows(os.path.join(folder, "collapse_points.csv"))
    fits = {}
    for r in rows(os.path.join(folder, "collapse_fit.csv")):
        fits.setdefault(r["fit"], {})[r["parameter"]] = (float(r["value"]), float(r["error"]))
    panels = (("stress_rate", r"$\Delta$", "nu"), ("strain", r"$\Delta$", "nu"), ("strain_window", r"$\xi$", "alpha"))
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    label = "l*" if measure == "raw" else "l*/l*_null"
    for col, (fit_name, control_label, exponent) in enumerate(panels):
        top, bottom = axes[0][col], axes[1][col]
        sel = [p for p in points if p["fit"] == fit_name and float(p["measure"]) > 0]
        groups = sorted({int(p["grains"]) for p in sel})
        fit = fits.get(fit_name, {})
        e = fit.get(exponent, (float("nan"), 0))[0]
        c = fit.get("C", (float("nan"), 0))[0]
        d = fit.get("d", fit.get("d_fixed", (float("nan"), 0)))[0]
        # A degenerate fit (d / nu of hundreds) makes L^(d/nu) overflow a double.
        drawable = e == e and all(finite_power(float(p["L"]), d / e) and finite_power(float(p["L"]), d) for p in sel)
        for k, grains in enumerate(groups):
            colour = plt.cm.viridis(k / max(1, len(groups) - 1))
            mine = [p for p in sel if int(p["grains"]) == grains]
            size = sum(float(p["L"]) for p in mine) / len(mine)  # the size the fit used
            by_control = {}
            for p in mine:
                by_control.setdefault(float(p["control"]), []).append(float(p["measure"]))
            xs = sorted(by_control)
            means = [sum(by_control[x]) / len(by_control[x]) for x in xs]
            # Each log's point; a bound is drawn as a triangle pointing where the value lies.
            for bound, marker in (("value", "."), ("lower", "^"), ("upper", "v")):
                these = [p for p in mine if p.get("l_star_bound", "value") == bound]
                top.loglog([float(p["control"]) for p in these], [float(p["measure"]) for p in these], marker,
                           color=colour, alpha=0.25)
            top.loglog(xs, means, "o", color=colour, label="N = %d, L = %.0f Dmax (%d logs)" % (grains, size, len({p["log"] for p in mine})))
            if drawable and xs:
                grid = [xs[0] * (xs[-1] / xs[0]) ** (i / 60) for i in range(61)]
                top.loglog(grid, [size ** d / (x ** e * size ** d + c) for x in grid], "-", color=colour, linewidth=0.8)
                bottom.loglog([x * size ** (d / e) for x in xs], [m / size ** d for m in means], "o", color=colour)
        if e == e and not drawable:
            bottom.text(0.5, 0.5, "fit not drawable: L^d/%s overflows (d = %.3g)" % (exponent, d), ha="center",
                        transform=bottom.transAxes)
        elif e == e:
            ys = [p for p in sel]
            if ys:
                lo = min(float(p["control"]) * float(p["L"]) ** (d / e) for p in ys)
                hi = max(float(p["control"]) * float(p["L"]) ** (d / e) for p in ys)
                grid = [lo * (hi / lo) ** (i / 60) for i in range(61)]
                bottom.loglog(grid, [1.0 / (y ** e + c) for y in grid], "k-", linewidth=0.8)
        else:
            bottom.text(0.5, 0.5, "no valid fit", ha="center", transform=bottom.transAxes)
        err = fit.get(exponent, (0, float("nan")))[1]
        if e == e:
            top.set_title("%s: %s = %.3g +- %.2g, C = %.3g, d = %.3g" % (fit_name, exponent, e, err, c, d), fontsize=9)
        else:
            top.set_title("%s: no valid fit" % fit_name, fontsize=9)
        top.set_xlabel(control_label)
        top.set_ylabel(label + " (Dmax)")
        top.legend(fontsize=7)
        bottom.set_xlabel(control_label + r" $L^{d/%s}$" % ("\\nu" if exponent == "nu" else "\\alpha"))
        bottom.set_ylabel(label + r" / $L^d$")
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, "collapse.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

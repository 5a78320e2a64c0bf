#!/usr/bin/python3
"""Draws the paper's Figures 3, 4 and 5 from the tables of
`grainlog-reanalyze figures LOG --out DIR` (which runs this script itself).

  python3 -m grainlog.plots.multiscale_figures DIR

fig4_stress_rate.png and fig5_strain.png, six panels each:
 (a) <x>(L) normalised by the micro-scale value, for decreasing Delta at the
     window T (stress rate) or d eps_p (strain); dashed: the null model;
 (b) the same for the fluctuation field (the cell's mean removed);
 (c) the window sweep at the last Delta: the loss of scaling;
 (d) the crossover scale l* against Delta, for the field and its null;
 (e) l* / l*_null; (f) the decay exponent of the fluctuation field, beside
     its null's (an uncorrelated field decays as 1/L).
fig3_tessellation.png: the radical Voronoi cells and the Delaunay mesh of
the backbone in a corner of the cell.
"""
import csv
import math
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection, PolyCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from .figure_file import save_figure  # noqa: E402


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def curves(rows, q="1"):
    """(field, state_step, window_requested) -> (delta, window_used, [L], [normalised moment])"""
    out = OrderedDict()
    for r in rows:
        if r["q"] != q:
            continue
        key = (r["field"], r["state_step"], r["window_requested"])
        entry = out.setdefault(key, (float(r["delta"]), float(r["window_used"]), [], []))
        entry[2].append(float(r["L"]))
        entry[3].append(float(r["moment_normalized"]))
    return out


def plot_curves(ax, rows, label_of, cmap, title, ylabel):
    data = curves(rows)
    keys = [k for k in data if not k[0].endswith("-null")]
    for i, key in enumerate(keys):
        color = cmap(i / max(1, len(keys) - 1))
        delta, used, L, m = data[key]
        keep = [(x, y) for x, y in zip(L, m) if y > 0]
        ax.loglog([x for x, _ in keep], [y for _, y in keep], "o-", ms=3, color=color, label=label_of(delta, used, key))
        null = data.get((key[0] + "-null",) + key[1:])
        if null:
            keep = [(x, y) for x, y in zip(null[2], null[3]) if y > 0]
            ax.loglog([x for x, _ in keep], [y for _, y in keep], "--", color=color, alpha=0.6, lw=1)
    ax.set_xlabel("L / Dmax")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    if keys:
        ax.legend(fontsize=6, loc="lower left")


def delta_axis(ax, ylabel, title):
    """The x axis of the panels against Delta, log-scaled."""
    ax.set_xscale("log")
    ax.set_xlabel("Delta = (tau_c - tau) / tau_c")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)


def plot_crossover(ax, path):
    rows = [r for r in read_rows(path) if r["q"] == "1" and r["l_star"] != "nan"]
    for null, style, name in ((False, "o-", "field"), (True, "s:", "null model")):
        sel = [r for r in rows if r["field"].endswith("-null") == null]
        if sel:
            ax.errorbar([float(r["delta"]) for r in sel], [float(r["l_star"]) for r in sel],
                        yerr=[float(r["l_star_err"]) for r in sel], fmt=style, ms=4, capsize=2, label=name)
    delta_axis(ax, "l* / Dmax", "(d) crossover scale l*, q = 1")
    ax.set_yscale("log")
    ax.legend(fontsize=7)


def decay_exponent(L, m):
    """Least-squares slope of log m against log L, whole cell excluded."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(L[:-1], m[:-1]) if y > 0]
    if len(pts) < 3:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return -sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def plot_fluctuation_exponent(ax, rows):
    data = curves(rows)
    for null, style, name in ((False, "o-", "field"), (True, "s:", "null model")):
        sel = [(v[0], decay_exponent(v[2], v[3])) for k, v in data.items() if k[0].endswith("-null") == null]
        if sel:
            ax.plot([d for d, _ in sel], [r for _, r in sel], style, ms=4, label=name)
    ax.axhline(1.0, color="0.6", lw=0.8)
    delta_axis(ax, "rho' (fluctuation ~ L^-rho')", "(f) decay exponent of the fluctuation field (1: uncorrelated)")
    ax.legend(fontsize=7)


def plot_crossover_ratio(ax, path):
    rows = [r for r in read_rows(path) if r["q"] == "1" and r["l_star"] != "nan"]
    data = {(r["state_step"], r["window_used"]): float(r["l_star"]) for r in rows if not r["field"].endswith("-null")}
    null = {(r["state_step"], r["window_used"]): float(r["l_star"]) for r in rows if r["field"].endswith("-null")}
    delta = {(r["state_step"], r["window_used"]): float(r["delta"]) for r in rows}
    keys = [k for k in data if k in null and null[k] > 0]
    ax.plot([delta[k] for k in keys], [data[k] / null[k] for k in keys], "o-", ms=4)
    ax.axhline(1.0, color="0.6", lw=0.8)
    delta_axis(ax, "l* / l*_null", "(e) what exceeds the null")


def field_figure(directory, prefix, symbol, window_unit, out):
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    states = read_rows(os.path.join(directory, prefix + "_states.csv"))
    fluct = read_rows(os.path.join(directory, prefix + "_fluctuation_states.csv"))
    windows = read_rows(os.path.join(directory, prefix + "_windows.csv"))
    by_delta = lambda delta, used, key: "Delta = %.3g" % delta  # noqa: E731
    by_window = lambda delta, used, key: "%s (%s = %.3g)" % (key[2], window_unit, used)  # noqa: E731
    plot_curves(axes[0, 0], states, by_delta, plt.cm.viridis, "(a) <%s>(L), decreasing Delta (dashed: null)" % symbol,
                "<%s> / <%s>_micro" % (symbol, symbol))
    plot_curves(axes[0, 1], fluct, by_delta, plt.cm.viridis, "(b) fluctuation field (cell mean removed)",
                "<%s'> / <%s'>_micro" % (symbol, symbol))
    plot_curves(axes[0, 2], windows, by_window, plt.cm.plasma, "(c) increasing windows at the last Delta",
                "<%s> / <%s>_micro" % (symbol, symbol))
    crossover = os.path.join(directory, prefix + "_states_crossover.csv")
    plot_crossover(axes[1, 0], crossover)
    plot_crossover_ratio(axes[1, 1], crossover)
    plot_fluctuation_exponent(axes[1, 2], fluct)
    fig.tight_layout()
    save_figure(fig, out, dpi=110)
    plt.close(fig)


def tessellation_figure(directory, out):
    disks = read_rows(os.path.join(directory, "fig3_disks.csv"))
    if not disks:
        return
    cells = OrderedDict()
    for r in read_rows(os.path.join(directory, "fig3_voronoi.csv")):
        cells.setdefault(r["grain"], []).append((float(r["x"]), float(r["y"])))
    triangles = [[(float(r["x1"]), float(r["y1"])), (float(r["x2"]), float(r["y2"])), (float(r["x3"]), float(r["y3"]))]
                 for r in read_rows(os.path.join(directory, "fig3_delaunay.csv"))]
    fig, (ax_d, ax_v) = plt.subplots(1, 2, figsize=(10, 5.6))
    for ax in (ax_d, ax_v):
        ax.add_collection(PatchCollection(
            [Circle((float(d["x"]), float(d["y"])), float(d["radius"])) for d in disks],
            facecolors=["0.85" if d["rattler"] == "1" else "0.6" for d in disks], edgecolors="0.3", linewidths=0.4))
        xs = [float(d["x"]) for d in disks]
        ys = [float(d["y"]) for d in disks]
        ax.set_xlim(min(xs), max(xs))
        ax.set_ylim(min(ys), max(ys))
        ax.set_aspect("equal")
        ax.set_xlabel("x / Dmax")
    ax_d.add_collection(PolyCollection(triangles, facecolors="none", edgecolors="tab:blue", linewidths=0.6))
    ax_d.set_title("Delaunay mesh of the non-rattler centres (light: rattlers)", fontsize=9)
    segments = []
    for poly in cells.values():
        segments.extend([poly[i], poly[(i + 1) % len(poly)]] for i in range(len(poly)))
    ax_v.add_collection(LineCollection(segments, colors="tab:red", linewidths=0.6))
    ax_v.set_title("radical (modified) Voronoi cells", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out, dpi=90)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    field_figure(directory, "fig4_stress_rate", "tau-dot", "steps", os.path.join(directory, "fig4_stress_rate.png"))
    field_figure(directory, "fig5_strain", "d gamma", "d eps1", os.path.join(directory, "fig5_strain.png"))
    tessellation_figure(directory, os.path.join(directory, "fig3_tessellation.png"))


if __name__ == "__main__":
    main()

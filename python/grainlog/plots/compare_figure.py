"""grainlog-reanalyze compare: I and eps1 against tau/sigma3 (Figure 2) and
l*_tau against Delta, one colour per log, labelled by what differs.
Usage: compare_figure.py DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .figure_file import save_figure  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(folder):
    macro = rows(os.path.join(folder, "compare_macro.csv"))
    summary = rows(os.path.join(folder, "compare_summary.csv"))
    curves = rows(os.path.join(folder, "compare_multiscale.csv"))
    fig, (ax_i, ax_e, ax_l) = plt.subplots(1, 3, figsize=(15, 4.5))
    for k, s in enumerate(summary):
        colour = plt.cm.tab10(k % 10)
        mine = [r for r in macro if r["log"] == s["log"]]
        tau = [float(r["tau"]) for r in mine]
        ax_i.semilogy(tau, [max(float(r["inertial_number"]), 1e-9) for r in mine], color=colour, linewidth=0.7,
                      label=s["label"] + ("" if s["tau_c"] == "" else " (tau_c = %s)" % s["tau_c"]))
        ax_e.plot(tau, [float(r["eps1"]) for r in mine], color=colour, linewidth=0.8)
        if s["tau_c"]:
            for ax in (ax_i, ax_e):
                ax.axvline(float(s["tau_c"]), color=colour, linestyle="--", linewidth=0.6)
        lc = [r for r in curves if r["log"] == s["log"]]
        if lc:
            ax_l.loglog([float(r["delta"]) for r in lc], [float(r["l_star"]) for r in lc], "o-", color=colour)
            ax_l.loglog([float(r["delta"]) for r in lc], [float(r["l_star_null"]) for r in lc], "x:", color=colour)
    ax_i.axhline(1e-4, color="grey", linestyle=":", linewidth=0.8)
    ax_i.set_xlabel(r"$\tau/\sigma_3$")
    ax_i.set_ylabel("I")
    ax_i.legend(fontsize=7)
    ax_e.set_xlabel(r"$\tau/\sigma_3$")
    ax_e.set_ylabel(r"$\epsilon_1$")
    ax_l.set_xlabel(r"$\Delta$")
    ax_l.set_ylabel(r"$l^*_\tau$ (Dmax); x: null model")
    ax_l.invert_xaxis()
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, "compare.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])

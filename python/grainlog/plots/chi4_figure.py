"""Figure 6 of the paper: <Q> and chi4 against d eps1 for the major (red)
and minor (black) contact networks, d eps_p dashed: chi4 from
sample-to-sample fluctuations at each Delta, averaged over the Deltas (the
paper's; solid), beside the variance pooled over every initial snapshot
(faint).
Usage: chi4_figure.py chi4.csv chi4_by_delta.csv chi4_summary.csv out.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .figure_file import save_figure
from ..tables import number
from ..tables import read_rows as rows


def main(table_path, by_delta_path, summary_path, out_path):
    pooled, summary = rows(table_path), {r["network"]: r for r in rows(summary_path)}
    by_delta = [r for r in rows(by_delta_path) if r["delta"] == "mean"]
    fig, (ax_q, ax_chi) = plt.subplots(1, 2, figsize=(10, 4))
    for network, colour in (("major", "tab:red"), ("minor", "black")):
        for table, suffix, style, alpha, label in ((by_delta, "_by_delta", "o-", 1.0, "by Delta"),
                                                    (pooled, "", "s--", 0.35, "pooled")):
            sel = [r for r in table if r["network"] == network and number(r["chi4"]) == number(r["chi4"])]
            d = [float(r["d_eps1"]) for r in sel]
            ax_q.semilogx(d, [float(r["Q_mean"]) for r in sel], style, color=colour, alpha=alpha,
                          label="%s, %s" % (network, label))
            positive = [r for r in sel if float(r["chi4"]) > 0]  # no sample slid yet: nothing to draw in log
            ax_chi.loglog([float(r["d_eps1"]) for r in positive], [float(r["chi4"]) for r in positive], style,
                          color=colour, alpha=alpha,
                          label="%s, %s (beta = %s)" % (network, label, summary[network]["beta" + suffix]))
        d_p = number(summary[network]["d_eps_p_by_delta"])
        if d_p == d_p:
            ax_chi.axvline(d_p, color=colour, linestyle="--", linewidth=0.8)
    ax_q.set_xlabel(r"$\delta\epsilon_1$")
    ax_q.set_ylabel(r"$\langle Q \rangle$")
    ax_chi.set_xlabel(r"$\delta\epsilon_1$")
    ax_chi.set_ylabel(r"$\chi_4$")
    for ax in (ax_q, ax_chi):
        ax.axvline(1e-5, color="grey", linestyle=":", linewidth=0.8)
        ax.legend(fontsize=7)
    fig.suptitle(r"self-overlap and four-point susceptibility of the contacts (%s logs, %s samples; dashed: "
                 r"$\delta\epsilon_p$ by Delta; dotted: the paper's)" % (summary["all"]["n_logs"],
                                                                       summary["all"]["n_samples"]), fontsize=9)
    fig.tight_layout()
    save_figure(fig, out_path, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:5])

"""Figure 6 of the paper: <Q> and chi4 against d eps1 for the major (red)
and minor (black) contact networks, d eps_p dashed.
Usage: chi4_figure.py chi4.csv chi4_summary.csv out.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(table_path, summary_path, out_path):
    table, summary = rows(table_path), {r["network"]: r for r in rows(summary_path)}
    fig, (ax_q, ax_chi) = plt.subplots(1, 2, figsize=(10, 4))
    for network, colour in (("major", "tab:red"), ("minor", "black")):
        sel = [r for r in table if r["network"] == network]
        d = [float(r["d_eps1"]) for r in sel]
        ax_q.semilogx(d, [float(r["Q_mean"]) for r in sel], "o-", color=colour, label=network)
        ax_chi.loglog(d, [max(float(r["chi4"]), 1e-12) for r in sel], "o-", color=colour,
                      label="%s (beta = %s)" % (network, summary[network]["beta"]))
        d_p = float(summary[network]["d_eps_p"])
        if d_p == d_p:
            ax_chi.axvline(d_p, color=colour, linestyle="--", linewidth=0.8)
    ax_q.set_xlabel(r"$\delta\epsilon_1$")
    ax_q.set_ylabel(r"$\langle Q \rangle$")
    ax_chi.set_xlabel(r"$\delta\epsilon_1$")
    ax_chi.set_ylabel(r"$\chi_4$")
    for ax in (ax_q, ax_chi):
        ax.axvline(1e-5, color="grey", linestyle=":", linewidth=0.8)
        ax.legend(fontsize=8)
    n = summary["all"]["n_samples"]
    fig.suptitle(r"self-overlap and four-point susceptibility of the contacts (%s samples; dotted: paper's $\delta\epsilon_p$)" % n,
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out_path, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:4])

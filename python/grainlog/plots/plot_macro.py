#!/usr/bin/python3
"""Redraws the paper's Figure 2 from one or more runs' macro.csv.

  python3 -m grainlog.plots.plot_macro RUN_DIR [RUN_DIR ...] --out FIG.png

(a) the inertial number I against tau/sigma3, with the quasi-static bound
1e-4 and the detected tau_c; (b) eps1 and the surface change dS/S0 against
tau/sigma3.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .figure_file import save_figure
from .macro_series import QUASI_STATIC_LIMIT, biaxial_part, critical_tau, read_macro


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run directories (output.dir of grainlog-sim)")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()

    fig, (ax_i, ax_e) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax_s = ax_e.twinx()
    for k, run in enumerate(args.runs):
        b = biaxial_part(read_macro(os.path.join(run, "macro.csv")))
        color = f"C{k}"
        label = os.path.basename(os.path.normpath(run))
        tau, inertial = b["tau"][1:], b["inertial_number"][1:]
        ax_i.semilogy(tau, inertial, ".", ms=2, color=color, label=label)
        tau_c = critical_tau(b)
        if tau_c is not None:
            ax_i.axvline(tau_c, color=color, ls="--", lw=0.8)
            ax_e.axvline(tau_c, color=color, ls="--", lw=0.8)
        ax_e.plot(b["tau"], b["eps1"], "-", color=color, label=f"eps1 {label}")
        ax_s.plot(b["tau"], b["dS_S0"], ":", color=color, label=f"dS/S0 {label}")
    ax_i.axhline(QUASI_STATIC_LIMIT, color="k", lw=0.6)
    ax_i.set_xlabel("tau / sigma3")
    ax_i.set_ylabel("inertial number I")
    ax_i.set_title("(a) I vs deviator (dashed: tau_c)")
    ax_i.legend(fontsize=7, markerscale=4)
    ax_e.set_xlabel("tau / sigma3")
    ax_e.set_ylabel("eps1 (solid)")
    ax_s.set_ylabel("dS/S0 (dotted)")
    ax_e.set_title("(b) axial strain and surface change")
    fig.tight_layout()
    save_figure(fig, args.out, dpi=130)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

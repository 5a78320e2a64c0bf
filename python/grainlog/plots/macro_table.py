#!/usr/bin/python3
"""Prints the paper's macroscopic numbers for runs, side by side with it.

  python3 -m grainlog.plots.macro_table RUN [RUN ...] [--markdown] [--mean]

A RUN is a run's folder or its summary file (grainlog-reanalyze summarize).
With --mean, one column per group of runs (the folder holding them, e.g.
results/small/n2500): the mean +- standard error over its runs (for yes/no
rows, the fraction of runs with yes).
"""
import argparse
import math
import os
import sys

from .macro_series import summary

ROWS = [
    ("phi_i", "packing fraction after preparation", "~0.85", "{:.4f}"),
    ("z_star_i", "backbone coordination after preparation", "4", "{:.3f}"),
    ("x0_i", "rattler fraction after preparation", "-", "{:.3f}"),
    ("tau_c", "tau_c / sigma3 (I leaves < 1e-4 for good)", "~2", "{:.3f}"),
    ("mu_macro", "tau_c / (tau_c + 2 sigma3)", "~0.5", "{:.3f}"),
    ("max_I_below_0.9tau_c", "max I for tau < 0.9 tau_c", "< 1e-4", "{:.2e}"),
    ("max_I_window_below_0.9tau_c", "same, I over 10 macro intervals", "< 1e-4", "{:.2e}"),
    ("frac_I_above_limit_below_0.9tau_c", "fraction of samples with I >= 1e-4, tau < 0.9 tau_c", "0", "{:.4f}"),
    ("median_I_above_tau_c", "median I for tau > tau_c", "1e-3..1e-2", "{:.2e}"),
    ("tau_dense", "tau / sigma3 from which I >= 1e-3 for good", "-", "{:.3f}"),
    ("max_I", "largest I reached", "1e-3..1e-2", "{:.2e}"),
    ("min_dS_S0", "peak contraction dS/S0", "< 0", "{:.2e}"),
    ("dS_S0_at_tau_c", "dS/S0 at tau_c", "< 0", "{:.2e}"),
    ("contracts_then_dilates", "contraction then dilation", "yes", "{}"),
    ("contracted_at_tau_c", "still contracted at tau_c (dS/S0 < 0)", "yes", "{}"),
    ("sliding_fraction_loading", "sliding fraction of the contacts, tau in 1..1.8", "-", "{:.3f}"),
    ("max_dev_sigma_xx", "max abs(sigma_xx - sigma3), tau < 0.9 tau_c", "-", "{:.2e}"),
    ("max_dev_sigma_yy", "max abs(sigma_yy - sigma1), tau < 0.9 tau_c", "-", "{:.2e}"),
]


def fmt(fmt_string, value):
    if value is None:
        return "n/a"
    return fmt_string.format(value)


def mean_column(stats, key, f):
    values = [s.get(key) for s in stats]
    values = [v for v in values if v is not None]
    if not values:
        return "n/a"
    if isinstance(values[0], bool):
        return "%d of %d" % (sum(values), len(values))
    m = sum(values) / len(values)
    if len(values) < 2:
        return fmt(f, m) + " (n = 1)"
    se = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1) / len(values))
    return "%s +- %s (n = %d)" % (fmt(f, m), fmt(f, se), len(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--markdown", action="store_true", help="print a markdown table")
    parser.add_argument("--mean", action="store_true", help="one column per folder of runs: mean +- standard error")
    args = parser.parse_args()
    stats = [summary(r) for r in args.runs]
    names = [os.path.basename(os.path.normpath(r)) for r in args.runs]
    if args.mean:
        groups = {}
        for r, s in zip(args.runs, stats):
            groups.setdefault(os.path.basename(os.path.dirname(os.path.normpath(r))), []).append(s)
        print("| quantity | paper | " + " | ".join(groups) + " |")
        print("|---|---|" + "---|" * len(groups))
        for key, text, paper, f in ROWS:
            print(f"| {text} | {paper} | " + " | ".join(mean_column(g, key, f) for g in groups.values()) + " |")
        return
    if args.markdown:
        print("| quantity | paper | " + " | ".join(names) + " |")
        print("|---|---|" + "---|" * len(names))
        for key, text, paper, f in ROWS:
            print(f"| {text} | {paper} | " + " | ".join(fmt(f, s.get(key)) for s in stats) + " |")
    else:
        width = max(len(t) for _, t, _, _ in ROWS)
        print(f"{'quantity':<{width}}  {'paper':>10}  " + "  ".join(f"{n:>14}" for n in names))
        for key, text, paper, f in ROWS:
            print(f"{text:<{width}}  {paper:>10}  " + "  ".join(f"{fmt(f, s.get(key)):>14}" for s in stats))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The table of docs/reproduction.md: the paper's numbers beside ours over
the run summaries in RESULTS (mean +- standard error over samples), and
the measured cost of a run with the extrapolation to the paper's campaign,
with logs and with summaries.

  /usr/bin/python3 docs/scripts/reproduction_summary.py RESULTS OUT_DIR
(OUT_DIR as written by docs/scripts/reproduction.sh; RESULTS/run_costs.csv
from docs/scripts/run_costs.py)"""
import csv
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reanalysis", "plots"))
from macro_series import summary  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def mean_err(values):
    values = [v for v in values if v == v]
    if not values:
        return float("nan"), float("nan"), 0
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, float("nan"), 1
    var = sum((v - m) ** 2 for v in values) / (len(values) - 1)
    return m, math.sqrt(var / len(values)), len(values)


def fmt(m, e, n, digits=3):
    if m != m:
        return "n/a"
    if e != e:
        return "%.*g (n = %d)" % (digits, m, n)
    return "%.*g +- %.2g (n = %d)" % (digits, m, e, n)


SIZES = (("n1000", "small/n1000"), ("n2500", "small/n2500"), ("n10000", "n10000/n10000"))


def summaries(results, group):
    return sorted(glob.glob(os.path.join(results, group, "seed_*.h5")))


def main(results, out):
    print("| quantity | paper | ours | command |")
    print("|---|---|---|---|")
    macro_cmd = "`reanalysis/plots/macro_table.py RUNS`"
    for group, folder in SIZES:
        runs = summaries(results, folder)
        if not runs:
            continue
        s = [summary(r) for r in runs]
        for key, paper, label in (("phi_i", "~0.85", "phi_i"), ("z_star_i", "~4", "z*_i"),
                                  ("tau_c", "~2", "tau_c/sigma3"), ("mu_macro", "~0.5", "mu_macro")):
            print("| %s, N = %s | %s | %s | %s |" % (label, group[1:], paper, fmt(*mean_err([float(x[key]) for x in s]), digits=4), macro_cmd))
    fits = {}
    for measure, folder in (("l*", "collapse"), ("l*/l*_null", "collapse_ratio")):
        path = os.path.join(out, folder, "collapse_fit.csv")
        if not os.path.exists(path):
            continue
        for r in rows(path):
            fits[(measure, r["fit"], r["parameter"])] = r
    paper = {("stress_rate", "nu"): "1.3 +- 0.1", ("strain", "nu"): "1.3 +- 0.1", ("stress_rate", "C"): "0.5",
             ("stress_rate", "d"): "1", ("strain", "d"): "1", ("strain_window", "alpha"): "0.4", ("rho_tau", "rho"): "0.38",
             ("rho_tau", "rho_q2"): "- (multifractal: 2 rho(1) if monofractal)"}
    names = {("stress_rate", "nu"): "nu_tau", ("strain", "nu"): "nu_gamma", ("stress_rate", "C"): "C (stress)",
             ("stress_rate", "d"): "d (stress)", ("strain", "d"): "d (strain)", ("strain_window", "alpha"): "alpha_gamma",
             ("rho_tau", "rho"): "rho_tau", ("rho_tau", "rho_q2"): "rho_tau(q = 2)"}
    for (fit, parameter), name in names.items():
        for measure, folder in (("l*", "collapse"), ("l*/l*_null", "collapse_ratio")):
            r = fits.get((measure, fit, parameter))
            if r is None:
                continue
            if r["value"] == "nan":
                value = "n/a (no valid fit)"
            elif fit == "rho_tau":
                value = "%s +- %s (%s logs)" % (r["value"], r["error"], r["n_logs"])
            else:
                value = "%s +- %s (%s logs, %s sizes, %s resamples, %s of the points bounds)" % (
                    r["value"], r["error"], r["n_logs"], r["n_sizes"], r["resamples"], r.get("n_bounds", "0"))
            print("| %s, fitting %s | %s | %s | `grainlog-reanalyze collapse LOGS%s` |" % (
                name, measure, paper[(fit, parameter)], value, "" if measure == "l*" else " --measure ratio"))
            if fit == "rho_tau":
                break
    chi4_tables = sorted(glob.glob(os.path.join(out, "chi4", "grains_*", "chi4_summary.csv")),
                         key=lambda p: int(p.split("grains_")[1].split(os.sep)[0]))
    if not chi4_tables and os.path.exists(os.path.join(out, "chi4", "chi4_summary.csv")):
        chi4_tables = [os.path.join(out, "chi4", "chi4_summary.csv")]
    for chi4 in chi4_tables:
        size = chi4.split("grains_")[1].split(os.sep)[0] if "grains_" in chi4 else "?"
        by = {r["network"]: r for r in rows(chi4)}
        for key, label, paper_major, paper_minor in (
                ("beta", "beta (chi4 ~ d eps1^beta)", "1.8", "1.8"),
                ("d_eps_p", "d eps_p (chi4 saturates)", "1e-5", "1e-5"),
                ("never_slid_by_tau_c", "never slid, eps1_init to tau_c", "0.55", "0.35"),
                ("slid_by_d_eps_p", "slid by d eps_p", "0.03", "0.04")):
            for network, paper_value in (("major", paper_major), ("minor", paper_minor)):
                value = by[network][key]
                if key == "d_eps_p" and by[network].get("d_eps_p_bound") == "lower":
                    value = ">= " + value  # chi4 still grows at the last window below the largest
                print("| %s, %s, N = %s | %s | %s (%s samples) | `grainlog-reanalyze chi4 SUMMARIES` |" % (
                    label, network, size, paper_value, value, by[network]["n_samples"]))
    for compare in (os.path.join(out, "compare", "compare_summary.csv"),
                    os.path.join(out, "compare_10000", "compare_summary.csv")):
        if not os.path.exists(compare):
            continue
        for r in rows(compare):
            print("| critical point, N = %s, %s | %s | %s | `grainlog-reanalyze compare SUMMARIES` |" % (
                r["grains"], r["label"], "none at 5e-6" if "5e-06" in r["label"] else "yes at 1e-6",
                ("tau_c = " + r["tau_c"]) if r["tau_c"] else r["critical_point"]))
    print()
    costs(results)


def costs(results):
    """The measured cost per group, and the paper's campaign with logs and with summaries."""
    path = os.path.join(results, "run_costs.csv")
    if not os.path.exists(path):
        return
    by_group = {}
    for r in rows(path):
        by_group.setdefault((r["campaign"], r["group"]), []).append(r)
    summary_bytes = {}
    for grains_folder in glob.glob(os.path.join(results, "*", "*", "seed_*.h5")):
        group = os.path.basename(os.path.dirname(grains_folder))
        summary_bytes.setdefault(group, []).append(os.path.getsize(grains_folder))
    print("| campaign, group | runs | steps per run | wall s per run (1 core) | ns per particle-step | log GB per run | summary kB per run |")
    print("|---|---|---|---|---|---|---|")
    cost = {}
    for (campaign, group), runs in sorted(by_group.items()):
        grains = int(runs[0]["grains"])
        steps = sum(float(r["steps"]) for r in runs) / len(runs)
        seconds = sum(float(r["seconds"]) for r in runs) / len(runs)
        size = sum(float(r["log_bytes"]) for r in runs) / len(runs)
        kb = summary_bytes.get(group, [])
        cost[(campaign, group)] = (grains, steps, seconds, size, sum(kb) / len(kb) if kb else float("nan"))
        print("| %s, %s | %d | %.3g | %.0f | %.1f | %.2f | %s |" % (
            campaign, group, len(runs), steps, seconds, seconds / (steps * grains) * 1e9, size / 1e9,
            "%.0f" % (sum(kb) / len(kb) / 1e3) if kb else "-"))
    slow = {k: v for k, v in cost.items() if "fast" not in k[1] and k[0] in ("small", "n10000")}
    if not slow:
        return
    ns = sum(v[2] for v in slow.values()) / sum(v[1] * v[0] for v in slow.values()) * 1e9
    log_bytes = sum(v[3] for v in slow.values()) / sum(v[1] * v[0] for v in slow.values())
    summary_kb = [v[4] for v in slow.values() if v[4] == v[4]]  # about one size for any N: the macro series
    steps = max(v[1] for v in slow.values())
    paper = [(320, 2500), (80, 10000), (20, 45000)]
    particle_steps = sum(n * g * steps for n, g in paper)
    print()
    print("Paper campaign (320 x 2500, 80 x 10000, 20 x 45000 at 1e-6; %.3g steps each as measured here):" % steps)
    runs = sum(n for n, _ in paper)
    print("%.2g particle-steps, %.0f core-hours at %.1f ns per particle-step; %.1f TB of full logs at the default "
          "cadence, or %.0f MB of summaries (%d runs, at most %.0f kB each) once each log is summarized where it ran" % (
              particle_steps, particle_steps * ns * 1e-9 / 3600, ns, particle_steps * log_bytes / 1e12,
              runs * max(summary_kb) / 1e6, runs, max(summary_kb) / 1e3))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/python3
"""The table of docs/reproduction.md: the paper's numbers beside ours over
a campaign (mean +- standard error over samples), and the measured cost of
a run with the extrapolation to the paper's campaign.

  /usr/bin/python3 docs/scripts/reproduction_summary.py CAMPAIGN_DIR OUT_DIR
(OUT_DIR as written by docs/scripts/reproduction.sh)"""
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


def finished(campaign, group):
    return sorted(d for d in glob.glob(os.path.join(campaign, group, "seed_*")) if os.path.exists(os.path.join(d, "result.ini")))


def run_cost(run_dir):
    """(steps, grains, seconds, bytes) of a finished run from its console and folder."""
    text = open(run_dir + ".out").read()
    found = re.findall(r"(\d+) steps of (\d+) grains in ([0-9.]+) s", text)
    steps = sum(int(f[0]) for f in found)
    seconds = sum(float(f[2]) for f in found)
    size = 0
    for base, _, files in os.walk(run_dir):
        size += sum(os.path.getsize(os.path.join(base, f)) for f in files)
    return steps, int(found[-1][1]), seconds, size


def main(campaign, out):
    print("| quantity | paper | ours | command |")
    print("|---|---|---|---|")
    macro_cmd = "`reanalysis/plots/macro_table.py RUNS`"
    for group in ("n1000", "n2500"):
        runs = finished(campaign, group)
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
    chi4 = os.path.join(out, "chi4", "chi4_summary.csv")
    if os.path.exists(chi4):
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
                print("| %s, %s | %s | %s (%s samples) | `grainlog-reanalyze chi4 LOGS` |" % (
                    label, network, paper_value, value, by[network]["n_samples"]))
    compare = os.path.join(out, "compare", "compare_summary.csv")
    if os.path.exists(compare):
        for r in rows(compare):
            print("| critical point, %s | %s | %s | `grainlog-reanalyze compare LOGS` |" % (
                r["label"], "none at 5e-6" if "5e-06" in r["label"] else "yes at 1e-6",
                ("tau_c = " + r["tau_c"]) if r["tau_c"] else r["critical_point"]))
    print()
    print("| group | runs done | steps per run | wall s per run (1 core) | ns per particle-step | GB per run |")
    print("|---|---|---|---|---|---|")
    cost = {}
    for group in sorted(os.listdir(campaign)):
        runs = finished(campaign, group) if os.path.isdir(os.path.join(campaign, group)) else []
        if not runs:
            continue
        c = [run_cost(r) for r in runs]
        steps, grains = sum(x[0] for x in c) / len(c), c[0][1]
        seconds, size = sum(x[2] for x in c) / len(c), sum(x[3] for x in c) / len(c)
        cost[group] = (grains, steps, seconds, size)
        print("| %s | %d | %.3g | %.0f | %.1f | %.2f |" % (group, len(runs), steps, seconds, seconds / (steps * grains) * 1e9, size / 1e9))
    if cost:
        ns = sum(v[2] for v in cost.values()) / sum(v[1] * v[0] for v in cost.values()) * 1e9
        bytes_per_grain_step = sum(v[3] for v in cost.values()) / sum(v[1] * v[0] for v in cost.values())
        steps = max(v[1] for k, v in cost.items() if "fast" not in k)
        paper = [(320, 2500), (80, 10000), (20, 45000)]
        particle_steps = sum(n * g * steps for n, g in paper)
        print()
        print("Paper campaign (320 x 2500, 80 x 10000, 20 x 45000 at 1e-6; %.3g steps each as measured here):" % steps)
        print("%.2g particle-steps, %.0f core-hours at %.1f ns per particle-step, %.1f TB of logs at the default cadence" % (
            particle_steps, particle_steps * ns * 1e-9 / 3600, ns, particle_steps * bytes_per_grain_step / 1e12))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

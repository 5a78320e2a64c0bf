#!/usr/bin/python3
"""The tables of docs/reproduction.md: the paper's numbers beside ours over
the run summaries in RESULTS, each row with its distance to the paper's
value in standard errors and the reading that distance gives
(report_rules.py), the bounds of the collapse per size and Delta, l*_tau
at both loading rates, and the measured cost of a run with the
extrapolation to the paper's campaign.

  PYTHONPATH=python /usr/bin/python3 docs/scripts/reproduction_summary.py RESULTS OUT_DIR [--headlines]
(--headlines: the one-screen summary at the page's top only)
(OUT_DIR as written by docs/scripts/reproduction.sh; RESULTS/run_costs.csv
from docs/scripts/run_costs.py)"""
import glob
import math
import os
import sys

from grainlog.plots.macro_series import summary
from grainlog.tables import number
from grainlog.tables import read_rows as rows
import report_rules as rules

SIZES = (("1000", "small/n1000"), ("2500", "small/n2500"), ("10000", "n10000/n10000"), ("45000", "n45000/n45000"))
FAST = (("1000", "small/n1000_fast"), ("10000", "n10000/n10000_fast"), ("45000", "n45000/n45000_fast"))
COLLAPSE_CMD = "`grainlog-reanalyze collapse SUMMARIES%s`"
CHI4_CMD = "`grainlog-reanalyze chi4 SUMMARIES`"
MACRO_CMD = "`python3 -m grainlog.plots.macro_table RUNS`"


def summaries(results, group):
    return sorted(glob.glob(os.path.join(results, group, "seed_*.h5")))


class Table:
    """The numbers table: quantity | paper | ours | distance | reading | command;
    with `keep`, only the rows whose quantity it keeps."""

    def __init__(self, keep=None):
        self.keep = keep
        print("| quantity | paper | ours | distance (s.e.) | reading | command |")
        print("|---|---|---|---|---|---|")

    def row(self, quantity, paper, value, error, ours_text, command, fit_points=None, reading=None, partner=None):
        if self.keep is not None and not self.keep(quantity):
            return
        free = fit_points and (partner is not None or rules.unconstrained(value, error))
        z = None if free else rules.distance(value, error, paper)
        print("| %s | %s | %s | %s | %s | %s |" % (
            quantity, paper, ours_text, "-" if z is None else rules.sig3(z),
            reading or rules.reading(value, error, paper, fit_points, partner), command))


def macro_rows(table, results):
    for size, folder in SIZES:
        runs = summaries(results, folder)
        if not runs:
            continue
        s = [summary(r) for r in runs]
        for key, paper, label in (("phi_i", "~0.85", "phi_i"), ("z_star_i", "~4", "z*_i"),
                                  ("tau_c", "~2", "tau_c/sigma3"), ("mu_macro", "~0.5", "mu_macro")):
            m, e, n = rules.mean_and_error([float(x[key]) if x.get(key) is not None else None for x in s])
            table.row("%s, N = %s" % (label, size), paper, m, e, "%s (n = %d)" % (rules.value_with_error(m, e), n),
                      MACRO_CMD)


FITS = ((("stress_rate", "nu"), "nu_tau", "1.3 +- 0.1"), (("strain", "nu"), "nu_gamma", "1.3 +- 0.1"),
        (("stress_rate", "C"), "C (stress)", "0.5"), (("stress_rate", "d"), "d (stress)", "1"),
        (("strain", "C"), "C (strain)", "0.5"), (("strain", "d"), "d (strain)", "1"),
        (("strain_window", "alpha"), "alpha_gamma", "0.4"))


def fit_points(folder):
    """Per fit, (points, bounds): the ensemble means it fitted (one per size
    and Delta or xi) and how many of them are bounds, from the fit table."""
    points = {}
    path = os.path.join(folder, "collapse_points.csv")
    if os.path.exists(path):
        for r in rows(path):
            points.setdefault(r["fit"], set()).add((r["grains"], r["control"]))
    return {fit: len(p) for fit, p in points.items()}


def sizes_of(folder):
    path = os.path.join(folder, "collapse_points.csv")
    return sorted({int(r["grains"]) for r in rows(path)}) if os.path.exists(path) else []


def collapse_rows(table, out, name, label):
    for measure, suffix in (("l*", ""), ("l*/l*_null", "_ratio")):
        folder = os.path.join(out, name + suffix)
        path = os.path.join(folder, "collapse_fit.csv")
        if not os.path.exists(path):
            continue
        fits = {(r["fit"], r["parameter"]): r for r in rows(path)}
        partners = {}
        for fit in {f for f, _ in fits}:
            partners[fit] = rules.unconstrained_partners(
                {p: (number(r["value"]), number(r["error"])) for (f, p), r in fits.items() if f == fit})
        points = fit_points(folder)
        sizes = ", ".join(str(s) for s in sizes_of(folder))
        for key, quantity, paper in FITS:
            r = fits.get(key)
            if r is None:
                continue
            value, error = number(r["value"]), number(r["error"])
            n_points, n_bounds = points.get(key[0], 0), int(r.get("n_bounds") or 0)
            partner = partners[key[0]].get(key[1])
            text = rules.fit_text(value, error, n_points, n_bounds, partner) + " (%s logs, %s resamples)" % (
                r["n_logs"], r["resamples"])
            table.row("%s, fitting %s, %s (N = %s)" % (quantity, measure, label, sizes), paper, value, error, text,
                      COLLAPSE_CMD % ("" if measure == "l*" else " --measure ratio"), (n_points, n_bounds),
                      partner=partner)
        if measure == "l*":
            for parameter, quantity, paper in (("rho", "rho_tau", "0.38"), ("rho_q2", "rho_tau(q = 2)", "-")):
                r = fits.get(("rho_tau", parameter))
                if r is None:
                    continue
                value, error = number(r["value"]), number(r["error"])
                table.row("%s, %s (N = %s)" % (quantity, label, sizes), paper, value, error,
                          "%s (%s logs)" % (rules.value_with_error(value, error), r["n_logs"]), COLLAPSE_CMD % "")


def chi4_tables(out):
    tables = sorted(glob.glob(os.path.join(out, "chi4", "grains_*", "chi4_summary.csv")),
                    key=lambda p: int(p.split("grains_")[1].split(os.sep)[0]))
    if not tables and os.path.exists(os.path.join(out, "chi4", "chi4_summary.csv")):
        tables = [os.path.join(out, "chi4", "chi4_summary.csv")]
    return tables


CHI4_READINGS = (
    # column, whether it has an error column, label, paper (major, minor)
    ("beta", True, "beta (chi4 ~ d eps1^beta)", "1.8", "1.8"),
    ("d_eps_p", True, "d eps_p (chi4 saturates)", "1e-5", "1e-5"),
    ("never_slid_to_end", True, "never slid, eps1_init to the end of the test", "0.55", "0.35"),
    ("never_slid_by_tau_c", True, "never slid, eps1_init to tau_c", "0.55", "0.35"),
    ("slid_by_d_eps_p", False, "slid by d eps_p", "0.03", "0.04"))


# The chi4 columns that are fits (of chi4 against the window): unconstrained
# where their error exceeds them, as the collapse's parameters are.
CHI4_FITS = ("beta", "d_eps_p")


def chi4_rows(table, out):
    for path in chi4_tables(out):
        size = path.split("grains_")[1].split(os.sep)[0] if "grains_" in path else "?"
        by = {r["network"]: r for r in rows(path)}
        for method, suffix in (("by Delta (the paper's)", "_by_delta"), ("pooled", "")):
            for key, has_error, label, paper_major, paper_minor in CHI4_READINGS:
                for network, paper in (("major", paper_major), ("minor", paper_minor)):
                    r = by[network]
                    value = number(r.get(key + suffix))
                    error = number(r.get(key + suffix + "_err")) if has_error else float("nan")
                    bound = r.get("d_eps_p" + suffix + "_bound") if key == "d_eps_p" else None
                    reading = None
                    if key == "d_eps_p" and bound == "lower":
                        # chi4 still grows at the last window below the largest: a bound, no distance.
                        text, error = ">= %s (a bound)" % rules.sig3(value), float("nan")
                        reading = "differs: a lower bound %s times the paper's value" % rules.sig3(
                            value / rules.paper_number(paper)[0])
                    else:
                        text = rules.value_with_error(value, error)
                    logs = r.get("n_logs_to_end") if key == "never_slid_to_end" else r.get("n_logs")
                    fitted = "%s logs" % logs if key in CHI4_FITS else None
                    if fitted and reading is None and rules.unconstrained(value, error):
                        text = "unconstrained"
                    text += " (%s logs)" % logs
                    table.row("%s, %s, %s, N = %s" % (label, network, method, size), paper, value, error, text,
                              CHI4_CMD, fit_points=fitted, reading=reading)


def critical_point_rows(table, out):
    for name in ("compare", "compare_10000", "compare_45000"):
        path = os.path.join(out, name, "compare_summary.csv")
        if not os.path.exists(path):
            continue
        by_rate = {}
        for r in rows(path):
            rate = "5e-6" if "5e-06" in r["label"] else "1e-6"
            by_rate.setdefault((r["grains"], rate), []).append(r["critical_point"] == "yes")
        for (grains, rate), found in sorted(by_rate.items()):
            expected = rate == "1e-6"  # the paper: a critical point at 1e-6, none at 5e-6
            n, k = len(found), sum(found)
            if expected and k < n:
                reading = "differs: %d of %d samples have none" % (n - k, n)
            elif not expected and k > 0:
                reading = "differs: %d of %d samples have one" % (k, n)
            else:
                reading = "as the paper's"
            print("| critical point, N = %s, dsigma1 = %s | %s | %d of %d samples | - | %s | %s |" % (
                grains, rate, "yes" if expected else "none", k, n, reading, "`grainlog-reanalyze compare SUMMARIES`"))


def bounds_table(out):
    """Per fit, size and Delta: how many logs' l* are bounds."""
    for name, label in (("collapse_all", "1e-6"), ("collapse_fast", "5e-6")):
        path = os.path.join(out, name, "collapse_points.csv")
        if not os.path.exists(path):
            continue
        counts = {}
        for r in rows(path):
            if r["fit"] not in ("stress_rate", "strain"):
                continue
            k = counts.setdefault((r["fit"], int(r["grains"]), float(r["control"])), [0, 0])
            k[0] += r["l_star_bound"] != "value"
            k[1] += 1
        deltas = sorted({d for _, _, d in counts}, reverse=True)
        print("\nBounds among each size's l* at dsigma1 = %s (logs whose crossover reached an end of its curve, "
              "of the logs):\n" % label)
        print("| field | N | " + " | ".join("Delta = %g" % d for d in deltas) + " |")
        print("|---|---|" + "---|" * len(deltas))
        for fit in ("stress_rate", "strain"):
            for grains in sorted({g for f, g, _ in counts if f == fit}):
                cells = ["%d of %d" % tuple(counts[(fit, grains, d)]) if (fit, grains, d) in counts else "-"
                         for d in deltas]
                print("| %s | %d | %s |" % (fit, grains, " | ".join(cells)))


READINGS = (("censored", "(a) censored: bounds fitted as bounds"), ("values", "(b) bounds taken as values"),
            ("d_fixed_1", "(c) d held at 1, censored"))


def readings_table(out, name="collapse", label="the paper's sizes"):
    """Eq. 2 read three ways and the power law alone at each size
    (collapse_readings.csv), each field's reading below its table."""
    path = os.path.join(out, name, "collapse_readings.csv")
    if not os.path.exists(path):
        return
    table = rows(path)
    grains_of = {}  # the pooled L of each N, as the fit pools them
    for r in rows(os.path.join(out, name, "collapse_points.csv")):
        grains_of.setdefault(int(r["grains"]), []).append(float(r["L"]))
    grains_of = {n: sum(ls) / len(ls) for n, ls in grains_of.items()}

    def grains(size):
        return min(grains_of, key=lambda n: abs(grains_of[n] - size))

    for field in ("stress_rate", "strain"):
        mine = [r for r in table if r["fit"] == field]
        if not mine:
            continue
        print("\nEq. 2 read three ways, and the power law alone, for the %s's l* over %s (N = %s):\n" % (
            field.replace("_", " "), label, ", ".join(str(n) for n in sorted(grains_of))))
        print("| reading | nu | C | d | rms log residual | fitted | resamples |")
        print("|---|---|---|---|---|---|---|")
        readings = {}
        for key, text in READINGS:
            fit = {r["parameter"]: (number(r["value"]), number(r["error"])) for r in mine if r["reading"] == key}
            readings[key] = fit
            some = next(r for r in mine if r["reading"] == key)
            d_name = "d" if "d" in fit else "d_fixed"
            cells = [rules.value_with_error(*fit[p]) if fit[p][0] == fit[p][0] else "no valid fit"
                     for p in ("nu", "C", d_name)]
            if d_name == "d_fixed":
                cells[2] = "1 (held)"
            print("| %s | %s | %s | %s | %s | %s points, %s bounds%s | %s |" % (
                text, cells[0], cells[1], cells[2], rules.sig3(fit["rms_log_residual"][0]),
                points_of(out, name, field), some["n_bounds"], " read as values" if key == "values" else "",
                some["resamples"]))
        laws = []
        for size in sorted({float(r["L"]) for r in mine if r["reading"] == "power_law"}):
            at = {r["parameter"]: r for r in mine if r["reading"] == "power_law" and float(r["L"]) == size}
            fit = {p: (number(r["value"]), number(r["error"])) for p, r in at.items()}
            n = grains(size)
            laws.append((n, fit))
            nu = rules.value_with_error(*fit["nu"]) if fit["nu"][0] == fit["nu"][0] else "no fit (under 2 Delta)"
            print("| (d) power law, N = %d | %s | - | - | %s | %s Delta, %s left out (bounds) | %s |" % (
                n, nu, rules.sig3(fit["rms_log_residual"][0]), int(fit["n_delta"][0]), at["nu"]["n_bounds"],
                at["nu"]["resamples"]))
        readings["power_law"] = laws
        print("\n%s" % rules.eq2_reading(readings)[0].upper() + rules.eq2_reading(readings)[1:])


def points_of(out, name, field):
    """How many ensemble means (size, Delta) a fit of `field` had."""
    return fit_points(os.path.join(out, name)).get(field, 0)


def l_star_by_log(path, fit="stress_rate"):
    """{(grains, Delta): {run folder name: (l*, bound)}} of a collapse_points.csv (the folder name is
    seed_SEED, the same in every group of a campaign)."""
    values = {}
    for r in rows(path):
        if r["fit"] == fit:
            values.setdefault((int(r["grains"]), float(r["control"])), {})[os.path.basename(r["log"])] = (
                float(r["l_star"]), r["l_star_bound"] != "value")
    return values


def ensemble_l_star(by_log):
    """(mean l*, standard error, logs, bounds) of one (grains, Delta) of l_star_by_log."""
    m, e, n = rules.mean_and_error([x for x, _ in by_log.values()])
    return m, e, n, sum(b for _, b in by_log.values())


def difference_cell(diff, err, pairs=None):
    """The difference and its distance from 0 in standard errors (and the pairs it is over)."""
    distance = rules.sig3(diff / err) if err == err and err > 0 else "-"
    return "%s (%s%s)" % (rules.signed(diff), distance, "" if pairs is None else ", %d pairs" % pairs)


def rate_l_star_table(out):
    """l*_tau(Delta) at 5e-6 beside 1e-6, for the sizes both rates have: the ensembles' difference,
    and the difference seed by seed on the same packings."""
    slow_path = os.path.join(out, "collapse_all", "collapse_points.csv")
    fast_path = os.path.join(out, "collapse_fast", "collapse_points.csv")
    if not (os.path.exists(slow_path) and os.path.exists(fast_path)):
        return
    slow, fast = l_star_by_log(slow_path), l_star_by_log(fast_path)
    sizes = sorted({g for g, _ in fast} & {g for g, _ in slow})
    deltas = sorted({d for _, d in slow}, reverse=True)
    print("\nl*_tau (window T, Dmax; ensemble mean +- s.e., bounds of the logs) at both loading rates; the last "
          "column pairs each 5e-6 run with the 1e-6 run of its seed, which loads the same packing:\n")
    print("| N | Delta | dsigma1 = 1e-6 | dsigma1 = 5e-6 | 5e-6 minus 1e-6 (s.e.) | the same, paired (s.e.) |")
    print("|---|---|---|---|---|---|")
    for grains in sizes:
        for d in deltas:
            if (grains, d) not in slow or (grains, d) not in fast:
                continue
            a, b = ensemble_l_star(slow[(grains, d)]), ensemble_l_star(fast[(grains, d)])
            err = math.hypot(a[1], b[1]) if a[1] == a[1] and b[1] == b[1] else float("nan")
            pm, pe, pn = rules.paired_difference(slow[(grains, d)], fast[(grains, d)])
            paired = "-" if pn == 0 else difference_cell(pm, pe, pn)
            print("| %d | %g | %s (%d logs, %d bounds) | %s (%d logs, %d bounds) | %s | %s |" % (
                grains, d, rules.value_with_error(a[0], a[1]), a[2], a[3], rules.value_with_error(b[0], b[1]), b[2],
                b[3], difference_cell(b[0] - a[0], err), paired))


def headline_filter(results, out):
    """The one-screen summary's rows: the macroscopic numbers and chi4 (by
    Delta, the paper's way) at the largest size, the collapse of l* over the
    paper's sizes."""
    largest = max((int(n) for n, folder in SIZES if summaries(results, folder)), default=0)
    chi4_sizes = [int(p.split("grains_")[1].split(os.sep)[0]) for p in chi4_tables(out) if "grains_" in p]
    chi4_largest = max(chi4_sizes, default=0)

    def keep(quantity):
        if quantity.startswith(("phi_i", "z*_i", "tau_c/sigma3", "mu_macro")):
            return quantity.endswith(", N = %d" % largest)
        if quantity.startswith(("nu_tau, fitting l*,", "nu_gamma, fitting l*,", "rho_tau, the paper's")):
            return "the paper's sizes" in quantity
        return "by Delta" in quantity and quantity.endswith(", N = %d" % chi4_largest)
    return keep


def headlines(results, out):
    table = Table(headline_filter(results, out))
    macro_rows(table, results)
    collapse_rows(table, out, "collapse", "the paper's sizes")
    chi4_rows(table, out)


def main(results, out):
    table = Table()
    macro_rows(table, results)
    collapse_rows(table, out, "collapse", "the paper's sizes")
    collapse_rows(table, out, "collapse_all", "with N = 1000")
    collapse_rows(table, out, "collapse_fast", "dsigma1 = 5e-6")
    chi4_rows(table, out)
    critical_point_rows(table, out)
    readings_table(out)
    bounds_table(out)
    rate_l_star_table(out)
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
    has_memory = any(r.get("max_rss_kb") for runs in by_group.values() for r in runs)
    print("| campaign, group | runs | steps per run | core-s per run | core-ns per particle-step | log GB per run | "
          "summary kB per run |" + (" peak memory MB per run |" if has_memory else ""))
    print("|---|---|---|---|---|---|---|" + ("---|" if has_memory else ""))
    cost = {}
    for (campaign, group), runs in sorted(by_group.items()):
        grains = int(runs[0]["grains"])
        steps = sum(float(r["steps"]) for r in runs) / len(runs)
        # core-seconds: wall seconds times the run's threads
        seconds = sum(float(r["seconds"]) * int(r.get("threads") or 1) for r in runs) / len(runs)
        size = sum(float(r["log_bytes"]) for r in runs) / len(runs)
        kb = summary_bytes.get(group, [])
        rss = [float(r["max_rss_kb"]) for r in runs if r.get("max_rss_kb")]
        cost[(campaign, group)] = (grains, steps, seconds, size, sum(kb) / len(kb) if kb else float("nan"))
        print("| %s, %s | %d | %.3g | %.0f | %.1f | %.2f | %s |%s" % (
            campaign, group, len(runs), steps, seconds, seconds / (steps * grains) * 1e9, size / 1e9,
            "%.0f" % (sum(kb) / len(kb) / 1e3) if kb else "-",
            (" %.0f |" % (max(rss) / 1e3) if rss else " - |") if has_memory else ""))
    slow = {k: v for k, v in cost.items() if "fast" not in k[1] and k[0] in ("small", "n10000", "n45000")}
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
    if len(sys.argv) > 3 and sys.argv[3] == "--headlines":
        headlines(sys.argv[1], sys.argv[2])
    else:
        main(sys.argv[1], sys.argv[2])

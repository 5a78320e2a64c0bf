"""The tables of docs/reproduction.md's "Why tau_c differs", from the runs of
docs/scripts/why_tau_c.sh and why_tau_c_groups.sh: per packing, LAMMPS's
Berendsen deck (`lammps`), grainlog-sim with examples/lammps_biaxial.ini
(`scene`) and each group of one-factor runs, the same measures by the same
rule (grainlog.plots.macro_series.critical_tau, the reanalysis's I rule),
and paired differences over the packings.

    PYTHONPATH=python python3 docs/scripts/why_tau_c_table.py WORK [--ours WORK_OURS] [--csv OUT]

WORK holds LAMMPS's packings (seed_S/), WORK_OURS grainlog's own
(why_tau_c.sh with PACKINGS=..., where `defaults` is the campaign's run).
A run's series: tau = sigma_yy - sigma_xx (sigma3 = 1), eps1 from the
cell's height, I = |d eps1/dt| sqrt(m_mean / sigma3) over each sample
interval (1000 steps in both codes unless a group says otherwise).
Prints markdown tables; --csv writes every run's measures.
"""
import argparse
import glob
import gzip
import math
import os

import numpy as np

import grainlog
from grainlog.plots.macro_series import critical_tau

QUASI_STATIC = 1e-4
STRENGTH = "strength_"  # the groups under strain control: the packing's strength, no tau_c
# LAMMPS's runs (their thermo rows): its Berendsen cell, its inertial
# barostat as a user writes it, and that barostat as grainlog's cell.
LAMMPS_RUNS = ("lammps", "lammps_nph", "lammps_nph_cell")
SINGLE_FACTORS = ("inertial", "ratio", "clamped", "lever_spring")
# The inertial cell with the contacts blind to its motion: LAMMPS's fix nph's scene.
CELL_UNSEEN = "inertial_excluded"
MEASURES = ("tau_c", "first_tau_above", "max_i_below_09", "eps1_at_tau_c", "mu_at_tau_c", "onsets_per_eps1")
HEADINGS = ("tau_c", "first tau with I > 1e-4", "largest I before 0.9 tau_c", "eps1 at tau_c", "mu at tau_c",
            "slip onsets per unit eps1 to tau_c")


def mean_mass(packing):
    """Mean disk mass of a LAMMPS data file (atom_style sphere: id type diameter density x y z)."""
    masses = []
    with open(packing) as f:
        in_atoms = False
        for line in f:
            if line.startswith("Atoms"):
                in_atoms = True
                continue
            if in_atoms and line.strip() and line[0].isalpha():
                break
            fields = line.split()
            if in_atoms and len(fields) >= 7:
                radius = float(fields[2]) / 2.0
                masses.append(float(fields[3]) * 4.0 / 3.0 * math.pi * radius ** 3)
    return float(np.mean(masses))


ARCHIVED = ("step", "time", "sigma_xx", "sigma_yy", "ly", "onsets")


def series(step, time, sigma_xx, sigma_yy, ly, m_mean, every=None, onsets=None):
    """The macro series, sampled every `every` steps when given (a coarser
    interval of the same run); `onsets`: slip onsets since the first row,
    at each row (grainlog runs)."""
    onsets = np.full(len(step), -1.0) if onsets is None else onsets
    keep = np.ones(len(step), bool) if every is None else (step.astype(np.int64) - int(step[0])) % every == 0
    raw = {"step": step[keep], "time": time[keep], "sigma_xx": sigma_xx[keep], "sigma_yy": sigma_yy[keep],
           "ly": ly[keep], "onsets": onsets[keep]}
    eps1 = (raw["ly"][0] - raw["ly"]) / raw["ly"][0]
    rate = np.zeros_like(eps1)
    rate[1:] = np.abs(np.diff(eps1) / np.diff(raw["time"]))
    tau = raw["sigma_yy"] - raw["sigma_xx"]
    return dict(raw, tau=tau, eps1=eps1, mu=tau / (raw["sigma_yy"] + raw["sigma_xx"]),
                inertial_number=rate * math.sqrt(m_mean), m_mean=m_mean)


def lammps_series(seed_dir, m_mean, every=None, thermo="lammps.thermo"):
    rows = np.loadtxt(os.path.join(seed_dir, thermo), ndmin=2)
    with open(os.path.join(seed_dir, "dt.txt")) as f:
        dt = float(f.read())
    step = rows[:, 0]
    return series(step, step * dt, rows[:, 1], rows[:, 2], rows[:, 4], m_mean, every)


def grainlog_series(run_dir, m_mean, every=None):
    data = np.genfromtxt(os.path.join(run_dir, "macro.csv"), delimiter=",", names=True, dtype=None, encoding="utf-8")
    biaxial = data[data["phase"] == "biaxial"]
    step = biaxial["step"].astype(np.int64)
    with grainlog.open_log(run_dir) as log:
        events = np.sort(log.events(from_step=int(step[0]) + 1)["step"])
    onsets = np.searchsorted(events, step, side="right").astype(float)
    # The cell's height from eps1 (the macro series' own reference).
    return series(step.astype(float), biaxial["time"], biaxial["sigma_xx"], biaxial["sigma_yy"],
                  1.0 - biaxial["eps1"], m_mean, every, onsets - onsets[0])


def archived_series(path, m_mean):
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    c = {name: rows[:, k] for k, name in enumerate(ARCHIVED)}
    return series(c["step"], c["time"], c["sigma_xx"], c["sigma_yy"], c["ly"], m_mean, None, c["onsets"])


def critical_sample(s, limit=QUASI_STATIC):
    """Index (in the rows after the first) of the sample critical_tau takes."""
    return np.nonzero(s["inertial_number"][1:] < limit)[0][-1] + 1


def measures(s):
    """tau_c by the I rule, with where it is (eps1, mu there); the first tau
    with I above 1e-4; the largest I before tau first reaches 0.9 tau_c;
    for a grainlog run, the slip onsets of the biaxial test up to tau_c per
    unit eps1."""
    out = dict.fromkeys(MEASURES)
    out["tau_c"] = critical_tau(s)
    inertial, tau = s["inertial_number"][1:], s["tau"][1:]  # the first row has no interval
    above = np.nonzero(inertial > QUASI_STATIC)[0]
    if len(above):
        out["first_tau_above"] = float(tau[above[0]])
    if out["tau_c"] is None:
        return out
    critical = critical_sample(s)
    out["eps1_at_tau_c"] = float(s["eps1"][1:][critical])
    out["mu_at_tau_c"] = float(s["mu"][1:][critical])
    reached = np.nonzero(tau >= 0.9 * out["tau_c"])[0]
    before = inertial[: reached[0]] if len(reached) else inertial
    out["max_i_below_09"] = float(np.max(before)) if len(before) else None
    onsets = s["onsets"][1:][critical]
    if onsets >= 0:
        out["onsets_per_eps1"] = float(onsets) / out["eps1_at_tau_c"]
    return out


def strength_measures(s):
    """A strain-controlled run: the peak of tau (the packing's strength under
    this law) and eps1 there."""
    peak = int(np.argmax(s["tau"]))
    return {"peak_tau": float(s["tau"][peak]), "eps1_at_peak": float(s["eps1"][peak])}


def run_measures(name, s):
    """The measures of one run: a strength group's, or the I rule's at the
    1000-step interval (a finer-sampled run subsampled to it)."""
    if name.startswith(STRENGTH):
        return strength_measures(s)
    return measures(resampled(s, 1000) if name.startswith("scene_macro") else s)


def runs_of(seed_dir):
    """{run name: (series, measures)} of one packing's folder (the runs'
    outputs, or their archive: meta.txt and RUN.csv.gz), at the runs' own
    1000-step interval."""
    meta = os.path.join(seed_dir, "meta.txt")
    out = {}
    if os.path.exists(meta):
        with open(meta) as f:
            m_mean = float(f.read().split("=")[1])
        for path in sorted(glob.glob(os.path.join(seed_dir, "*.csv.gz"))):
            name = os.path.basename(path)[: -len(".csv.gz")]
            s = archived_series(path, m_mean)
            out[name] = (s, run_measures(name, s))
        return out
    m_mean = mean_mass(os.path.join(seed_dir, "packing.data"))
    for name in LAMMPS_RUNS:
        if os.path.exists(os.path.join(seed_dir, name + ".thermo")):
            s = lammps_series(seed_dir, m_mean, thermo=name + ".thermo")
            out[name] = (s, run_measures(name, s))
    for entry in sorted(os.listdir(seed_dir)):
        run_dir = os.path.join(seed_dir, entry)
        if not os.path.exists(os.path.join(run_dir, "result.ini")):
            continue
        name = "scene" if entry == "grainlog" else entry
        s = grainlog_series(run_dir, m_mean)
        out[name] = (s, run_measures(name, s))
    return out


def archive(packings, out_dir):
    """Each run's series (biaxial test, every sample) as RUN.csv.gz and the
    packing's mean mass as meta.txt: what this script reads back."""
    for seed, (seed_dir, runs) in packings.items():
        target = os.path.join(out_dir, seed)
        os.makedirs(target, exist_ok=True)
        with open(os.path.join(target, "meta.txt"), "w") as f:
            f.write("mean_mass = %r\n" % mean_mass(os.path.join(seed_dir, "packing.data")))
        for name, (s, _) in runs.items():
            lines = [",".join(ARCHIVED) + "\n"] + ["%d,%.12g,%.12g,%.12g,%.12g,%d\n" % row
                                                  for row in zip(*(s[c] for c in ARCHIVED))]
            # No time stamp or name in the gzip header: the same series, the same bytes.
            with open(os.path.join(target, name + ".csv.gz"), "wb") as raw, \
                    gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as f:
                f.write("".join(lines).encode())


def collect(work):
    packings = {}
    for seed_dir in sorted(glob.glob(os.path.join(work, "seed_*")), key=lambda d: int(d.rsplit("_", 1)[1])):
        if os.path.exists(os.path.join(seed_dir, "packing.data")) or os.path.exists(os.path.join(seed_dir, "meta.txt")):
            packings[os.path.basename(seed_dir)] = (seed_dir, runs_of(seed_dir))
    return packings


def mean_se(values):
    v = np.array([x for x in values if x is not None], dtype=float)
    if len(v) == 0:
        return None, None, 0
    return float(v.mean()), (float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else None), len(v)


def show(value, se=None, digits=3):
    if value is None:
        return "-"
    text = "%.*g" % (digits, value)
    return text if se is None else "%s +- %.2g" % (text, se)


def paired(packings, a, b, key="tau_c", value=None, key_b=None):
    """b - a per packing that has both (value(series) instead of a measure
    when given; b's measure key_b when given, a's and b's key otherwise)."""
    diffs = []
    for _, runs in packings.values():
        if a in runs and b in runs:
            va = value(runs[a][0]) if value else runs[a][1][key]
            vb = value(runs[b][0]) if value else runs[b][1][key_b or key]
            if va is not None and vb is not None:
                diffs.append(vb - va)
    return diffs


def shift_row(label, diffs):
    m, se, n = mean_se(diffs)
    ratio = "-" if se in (None, 0.0) else "%.1f" % (m / se)
    return "| %s | %d | %s | %s |" % (label, n, show(m, se), ratio)


def run_names(packings, strength=False):
    """The stress-controlled runs' names (or, with strength, the strain-controlled ones')."""
    names = []
    for _, runs in packings.values():
        names += [n for n in runs if n not in names and n.startswith(STRENGTH) == strength]
    order = list(LAMMPS_RUNS) + ["scene", SINGLE_FACTORS[0], CELL_UNSEEN] + list(SINGLE_FACTORS[1:]) + ["defaults"]
    return [n for n in order if n in names] + sorted(n for n in names if n not in order)


def measures_table(title, packings):
    print("\n%s\n" % title)
    print("| run | n | " + " | ".join(HEADINGS) + " |")
    print("|---|---|" + "---|" * len(HEADINGS))
    for name in run_names(packings):
        cells = []
        n = 0
        for key in MEASURES:
            m, se, count = mean_se([runs[name][1][key] for _, runs in packings.values() if name in runs])
            n = max(n, count)
            cells.append(show(m, se))
        print("| %s | %d | %s |" % (name, n, " | ".join(cells)))


def shifts_table(packings):
    print("\nPaired shifts of tau_c (b - a on the same packings; mean +- s.e., and in s.e.)\n")
    print("| step | n | shift | shift / s.e. |")
    print("|---|---|---|---|")
    print(shift_row("LAMMPS -> grainlog-sim, LAMMPS's scene", paired(packings, "lammps", "scene")))
    singles = {g: paired(packings, "scene", g) for g in SINGLE_FACTORS}
    for g in SINGLE_FACTORS:
        print(shift_row("scene -> %s (one part to grainlog's default)" % g, singles[g]))
    print(shift_row("scene -> defaults (all four)", paired(packings, "scene", "defaults")))
    # How well the single steps add up: defaults - scene - sum of singles, per packing.
    interaction = []
    for _, runs in packings.values():
        names = ("scene", "defaults") + SINGLE_FACTORS
        if all(n in runs and runs[n][1]["tau_c"] is not None for n in names):
            t = {n: runs[n][1]["tau_c"] for n in names}
            interaction.append(t["defaults"] - t["scene"] - sum(t[g] - t["scene"] for g in SINGLE_FACTORS))
    print(shift_row("defaults - scene - (sum of the four single steps)", interaction))
    print(shift_row("LAMMPS -> grainlog-sim, defaults", paired(packings, "lammps", "defaults")))
    names = run_names(packings)
    if "lammps_nph" in names:
        print(shift_row("LAMMPS: Berendsen -> nph/sphere as a user writes it (ptemp 1, a chain on its barostat)",
                        paired(packings, "lammps", "lammps_nph")))
    if "lammps_nph_cell" in names:
        print(shift_row("LAMMPS: Berendsen -> nph/sphere as grainlog's cell (its mass, no chain)",
                        paired(packings, "lammps", "lammps_nph_cell")))
    if CELL_UNSEEN in names:
        print(shift_row("scene -> %s (the inertial cell, no contact sees its motion)" % CELL_UNSEEN,
                        paired(packings, "scene", CELL_UNSEEN)))
        print(shift_row("%s -> inertial (the contacts see the cell's motion)" % CELL_UNSEEN,
                        paired(packings, CELL_UNSEEN, "inertial")))
        if "lammps_nph_cell" in names:
            print(shift_row("LAMMPS nph/sphere as grainlog's cell -> grainlog-sim %s (the same scene)" % CELL_UNSEEN,
                            paired(packings, "lammps_nph_cell", CELL_UNSEEN)))
    for name in names:
        if name not in LAMMPS_RUNS + ("scene", "defaults", CELL_UNSEEN) + SINGLE_FACTORS and \
                not name.startswith("scene_macro"):
            print(shift_row("defaults -> %s" % name, paired(packings, "defaults", name)))


def rule_tables(packings):
    print("\nThe I rule's threshold, on the same runs (tau_c; paired against 1e-4)\n")
    print("| run | I < 5e-5 | I < 1e-4 | I < 2e-4 | shift at 5e-5 | shift at 2e-4 |")
    print("|---|---|---|---|---|---|")
    for name in [n for n in ("lammps", "scene", "defaults") if n in run_names(packings)]:
        cells, values = [], {}
        for factor in (0.5, 1.0, 2.0):
            values[factor] = [critical_tau(runs[name][0], factor * QUASI_STATIC) if name in runs else None
                              for _, runs in packings.values()]
            m, se, _ = mean_se(values[factor])
            cells.append(show(m, se))
        for factor in (0.5, 2.0):
            m, se, _ = mean_se([b - a for a, b in zip(values[1.0], values[factor]) if a is not None and b is not None])
            cells.append(show(m, se))
        print("| %s | %s |" % (name, " | ".join(cells)))
    fine = [n for n in run_names(packings) if n.startswith("scene_macro")]
    for name in fine:
        every = int(name[len("scene_macro"):])
        print("\nThe macro interval (%s: LAMMPS's scene sampled every %d steps, subsampled)\n" % (name, every))
        print("| interval (steps) | n | tau_c | shift against 1000 |")
        print("|---|---|---|---|")
        for interval in (200, 1000, 2500):
            values, shifts = [], []
            for _, runs in packings.values():
                if name not in runs:
                    continue
                full = runs[name][0]
                at = critical_tau(resampled(full, interval))
                ref = critical_tau(resampled(full, 1000))
                values.append(at)
                if at is not None and ref is not None:
                    shifts.append(at - ref)
            m, se, n = mean_se(values)
            sm, sse, _ = mean_se(shifts)
            print("| %d | %d | %s | %s |" % (interval, n, show(m, se), show(sm, sse)))


def strength_table(packings):
    """The packing's strength (the peak of tau under strain control) per law,
    beside and paired with the stress-controlled tau_c of that law and cell."""
    groups = run_names(packings, strength=True)
    if not groups:
        return
    print("\nThe packing's strength: the peak of tau under strain control (the lateral side held at sigma3 by "
          "the cell's equation of motion), against tau_c under stress control on the same packings\n")
    print("| run | n | peak tau | eps1 at the peak | stress-controlled run | its tau_c - peak tau (paired) |")
    print("|---|---|---|---|---|---|")
    against = {"strength_scene": "inertial", "strength_defaults": "defaults"}
    for name in groups:
        peak = mean_se([runs[name][1]["peak_tau"] for _, runs in packings.values() if name in runs])
        at = mean_se([runs[name][1]["eps1_at_peak"] for _, runs in packings.values() if name in runs])
        ref = against.get(name)
        d = mean_se([-x for x in paired(packings, ref, name, "tau_c", key_b="peak_tau")] if ref else [])
        print("| %s | %d | %s | %s | %s | %s (n = %d) |" % (name, peak[2], show(peak[0], peak[1]), show(at[0], at[1]),
                                                           ref or "-", show(d[0], d[1]), d[2]))
    if "strength_scene" in groups and "strength_defaults" in groups:
        m, se, n = mean_se(paired(packings, "strength_scene", "strength_defaults", "peak_tau"))
        print("\nThe law's part of the strength (strength_defaults - strength_scene, paired): %s (n = %d)"
              % (show(m, se), n))


def resampled(s, every):
    """A series at a coarser interval: the rows every `every` steps, I over them."""
    return series(s["step"], s["time"], s["sigma_xx"], s["sigma_yy"], s["ly"], s["m_mean"], every, s["onsets"])


def bursts_table(packings):
    print("\nThe bursts: runs that keep I below 1e-4 up to 0.9 tau_c\n")
    print("| run | below 1e-4 up to 0.9 tau_c | largest I before 0.9 tau_c | tau_c |")
    print("|---|---|---|---|")
    for name in run_names(packings):
        peaks = [runs[name][1]["max_i_below_09"] for _, runs in packings.values() if name in runs]
        peaks = [p for p in peaks if p is not None]
        m, se, _ = mean_se(peaks)
        tm, tse, _ = mean_se([runs[name][1]["tau_c"] for _, runs in packings.values() if name in runs])
        print("| %s | %d of %d | %s | %s |" % (name, sum(p < QUASI_STATIC for p in peaks), len(peaks), show(m, se),
                                               show(tm, tse)))


def origin_table(theirs, ours):
    print("\nThe preparation: LAMMPS's packings against grainlog's (different packings: difference of means)\n")
    print("| run | LAMMPS's packings | grainlog's packings | grainlog's - LAMMPS's |")
    print("|---|---|---|---|")
    for name in ("lammps", "scene", "defaults"):
        a = mean_se([runs[name][1]["tau_c"] for _, runs in theirs.values() if name in runs])
        b = mean_se([runs[name][1]["tau_c"] for _, runs in ours.values() if name in runs])
        diff = "-"
        if a[0] is not None and b[0] is not None and a[1] is not None and b[1] is not None:
            diff = show(b[0] - a[0], math.hypot(a[1], b[1]))
        print("| %s | %s (n = %d) | %s (n = %d) | %s |" % (name, show(a[0], a[1]), a[2], show(b[0], b[1]), b[2], diff))


def ensemble_table(theirs, summaries):
    """The preparation, unpaired: grainlog's defaults on LAMMPS's packings
    against its ensemble on its own (the summaries' tau_c, the same I rule
    in the reanalysis)."""
    ours = [grainlog.open_summary(path).tau_c for path in summaries]
    a = mean_se([runs["defaults"][1]["tau_c"] for _, runs in theirs.values() if "defaults" in runs])
    b = mean_se([t for t in ours if not math.isnan(t)])
    print("\nThe preparation: grainlog's defaults on LAMMPS's packings and on its own (different packings)\n")
    print("| packings | n | tau_c |")
    print("|---|---|---|")
    print("| LAMMPS's (`defaults` above) | %d | %s |" % (a[2], show(a[0], a[1])))
    print("| grainlog's (its ensemble's summaries) | %d | %s |" % (b[2], show(b[0], b[1])))
    if a[1] is not None and b[1] is not None:
        diff, se = b[0] - a[0], math.hypot(a[1], b[1])
        print("| grainlog's - LAMMPS's | | %s (%.1f s.e.) |" % (show(diff, se), diff / se))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("work")
    parser.add_argument("--ours", help="the runs on grainlog's own packings")
    parser.add_argument("--csv", help="write the per-run measures here")
    parser.add_argument("--archive", help="write every run's series here (this script reads them back as WORK)")
    parser.add_argument("--ensemble", nargs="*", default=[],
                        help="run summaries of grainlog's defaults on its own packings (results/small/n2500/*.h5)")
    args = parser.parse_args()
    theirs = collect(args.work)
    ours = collect(args.ours) if args.ours else {}
    measures_table("On LAMMPS's packings (mean +- s.e. over packings)", theirs)
    shifts_table(theirs)
    rule_tables(theirs)
    bursts_table(theirs)
    strength_table(theirs)
    if args.ensemble:
        ensemble_table(theirs, args.ensemble)
    if ours:
        measures_table("On grainlog's packings (mean +- s.e. over packings)", ours)
        print("\nPaired shifts on grainlog's packings\n")
        print("| step | n | shift | shift / s.e. |")
        print("|---|---|---|---|")
        print(shift_row("LAMMPS -> grainlog-sim, LAMMPS's scene", paired(ours, "lammps", "scene")))
        print(shift_row("scene -> defaults", paired(ours, "scene", "defaults")))
        print(shift_row("LAMMPS -> grainlog-sim, defaults", paired(ours, "lammps", "defaults")))
        origin_table(theirs, ours)
    if args.archive:
        archive(theirs, os.path.join(args.archive, "lammps_packings"))
        if ours:
            archive(ours, os.path.join(args.archive, "grainlog_packings"))
    if args.csv:
        with open(args.csv, "w") as out:
            columns = MEASURES + ("peak_tau", "eps1_at_peak")
            out.write("origin,packing,run," + ",".join(columns) + "\n")
            for origin, packings in (("lammps", theirs), ("grainlog", ours)):
                for seed, (_, runs) in packings.items():
                    for name, (_, m) in runs.items():
                        out.write("%s,%s,%s,%s\n" % (origin, seed, name, ",".join(
                            "" if m.get(k) is None else repr(m[k]) for k in columns)))


if __name__ == "__main__":
    main()

"""The table of docs/reproduction.md's "Why tau_c differs", from the runs of
docs/scripts/why_tau_c.sh: per packing, LAMMPS's Berendsen deck and
grainlog-sim with examples/lammps_biaxial.ini, the same measures by the same
rule (grainlog.plots.macro_series.critical_tau, the reanalysis's I rule), and
the paired difference over the packings.

    PYTHONPATH=python python3 docs/scripts/why_tau_c_table.py WORK [--csv OUT]

A run's series: tau = sigma_yy - sigma_xx (sigma3 = 1), eps1 from the cell's
height, I = |d eps1/dt| sqrt(m_mean / sigma3) over each sample interval
(1000 steps in both codes).
"""
import argparse
import glob
import math
import os

import numpy as np

from grainlog.plots.macro_series import critical_tau

QUASI_STATIC = 1e-4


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


def series(step, time, sigma_xx, sigma_yy, ly, m_mean):
    eps1 = (ly[0] - ly) / ly[0]
    rate = np.zeros_like(eps1)
    rate[1:] = np.abs(np.diff(eps1) / np.diff(time))
    return {"step": step, "tau": sigma_yy - sigma_xx, "eps1": eps1,
            "mu": (sigma_yy - sigma_xx) / (sigma_yy + sigma_xx),
            "inertial_number": rate * math.sqrt(m_mean)}


def lammps_series(seed_dir, m_mean):
    rows = np.loadtxt(os.path.join(seed_dir, "lammps.thermo"), ndmin=2)
    dt = float(open(os.path.join(seed_dir, "dt.txt")).read())
    step = rows[:, 0]
    return series(step, step * dt, rows[:, 1], rows[:, 2], rows[:, 4], m_mean)


def grainlog_series(seed_dir, m_mean):
    data = np.genfromtxt(os.path.join(seed_dir, "grainlog", "macro.csv"), delimiter=",", names=True, dtype=None,
                         encoding="utf-8")
    biaxial = data[data["phase"] == "biaxial"]
    step = biaxial["step"].astype(float)
    # The cell's height from eps1 (the macro series' own reference).
    ly = 1.0 - biaxial["eps1"]
    return series(step, biaxial["time"], biaxial["sigma_xx"], biaxial["sigma_yy"], ly, m_mean)


def measures(s):
    """tau_c by the I rule, with where it is (eps1, mu there); the first tau
    with I above 1e-4; the largest I before tau first reaches 0.9 tau_c."""
    out = {"tau_c": critical_tau(s), "first_tau_above": None, "max_i_below_09": None, "eps1_at_tau_c": None,
           "mu_at_tau_c": None}
    inertial, tau = s["inertial_number"][1:], s["tau"][1:]  # the first row has no interval
    above = np.nonzero(inertial > QUASI_STATIC)[0]
    if len(above):
        out["first_tau_above"] = float(tau[above[0]])
    if out["tau_c"] is not None:
        critical = np.nonzero(inertial < QUASI_STATIC)[0][-1] + 1  # the sample critical_tau takes
        out["eps1_at_tau_c"] = float(s["eps1"][1:][critical])
        out["mu_at_tau_c"] = float(s["mu"][1:][critical])
        reached = np.nonzero(tau >= 0.9 * out["tau_c"])[0]
        before = inertial[: reached[0]] if len(reached) else inertial
        out["max_i_below_09"] = float(np.max(before)) if len(before) else None
    return out


def mean_se(values):
    v = np.array([x for x in values if x is not None], dtype=float)
    if len(v) == 0:
        return "-"
    if len(v) == 1:
        return "%.4g (n = 1)" % v[0]
    return "%.4g +- %.2g (n = %d)" % (v.mean(), v.std(ddof=1) / math.sqrt(len(v)), len(v))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("work")
    parser.add_argument("--csv", help="write the per-run measures here")
    args = parser.parse_args()
    runs = []
    for seed_dir in sorted(glob.glob(os.path.join(args.work, "seed_*"))):
        if not (os.path.exists(os.path.join(seed_dir, "lammps.thermo")) and
                os.path.exists(os.path.join(seed_dir, "grainlog", "result.ini"))):
            continue
        m_mean = mean_mass(os.path.join(seed_dir, "packing.data"))
        seed = os.path.basename(seed_dir)
        theirs, ours = lammps_series(seed_dir, m_mean), grainlog_series(seed_dir, m_mean)
        runs.append((seed, measures(theirs), measures(ours), theirs, ours))
    keys = ("tau_c", "first_tau_above", "max_i_below_09", "eps1_at_tau_c", "mu_at_tau_c")
    print("%-10s %-8s %s" % ("packing", "code", "  ".join("%-16s" % k for k in keys)))
    for seed, lmp, ours, _, _ in runs:
        for code, m in (("LAMMPS", lmp), ("grainlog", ours)):
            print("%-10s %-8s %s" % (seed, code, "  ".join("%-16s" % ("-" if m[k] is None else "%.4g" % m[k])
                                                           for k in keys)))
    for k in keys:
        lmp = [r[1][k] for r in runs]
        ours = [r[2][k] for r in runs]
        paired = [b - a for a, b in zip(lmp, ours) if a is not None and b is not None]
        print("%-16s LAMMPS %s; grainlog %s; grainlog - LAMMPS %s" % (k, mean_se(lmp), mean_se(ours), mean_se(paired)))
    # What the rule itself does: tau_c at half and twice its threshold.
    print("tau_c by the I rule's threshold (same runs):")
    for factor in (0.5, 1.0, 2.0):
        lmp = [critical_tau(r[3], factor * QUASI_STATIC) for r in runs]
        ours = [critical_tau(r[4], factor * QUASI_STATIC) for r in runs]
        paired = [b - a for a, b in zip(lmp, ours) if a is not None and b is not None]
        print("  I < %.1e: LAMMPS %s; grainlog %s; grainlog - LAMMPS %s" %
              (factor * QUASI_STATIC, mean_se(lmp), mean_se(ours), mean_se(paired)))
    if args.csv:
        with open(args.csv, "w") as out:
            out.write("packing,code," + ",".join(keys) + "\n")
            for seed, lmp, ours, _, _ in runs:
                for code, m in (("lammps", lmp), ("grainlog", ours)):
                    out.write("%s,%s,%s\n" % (seed, code, ",".join("" if m[k] is None else repr(m[k]) for k in keys)))


if __name__ == "__main__":
    main()

"""Reading macro.csv files and the quantities the paper reads off them.

Shared by the plotting and summary scripts. Plain numpy.
"""
import csv
import os

import numpy as np

QUASI_STATIC_LIMIT = 1e-4  # the usual upper bound of I for quasi-static flow


def read_macro(path):
    """Columns of macro.csv as numpy arrays (phase as an array of str)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    out = {}
    for key in rows[0]:
        values = [r[key] for r in rows]
        out[key] = np.array(values) if key == "phase" else np.array(values, dtype=float)
    return out


def biaxial_part(m):
    keep = m["phase"] == "biaxial"
    return {k: v[keep] for k, v in m.items()}


def read_result(run_dir):
    """result.ini of a run as a dict of strings."""
    values = {}
    path = os.path.join(run_dir, "result.ini")
    if os.path.exists(path):
        for line in open(path):
            if "=" in line and not line.startswith("#"):
                k, v = line.split("=", 1)
                values[k.strip()] = v.strip()
    return values


def critical_tau(b, limit=QUASI_STATIC_LIMIT):
    """tau_c: where I leaves the quasi-static range for good.

    The last macro sample with I below `limit`; tau_c is the tau of the
    sample after it. Returns None if the run never left (or never was in)
    the quasi-static range. With limit = 1e-3 it gives where dense flow
    (I >= 1e-3) sets in for good.
    """
    inertial = b["inertial_number"][1:]  # the first row has no interval
    tau = b["tau"][1:]
    below = np.nonzero(inertial < limit)[0]
    if len(below) == 0 or below[-1] + 1 >= len(tau):
        return None
    return float(tau[below[-1] + 1])


def inertial_over(b, samples, mean_mass):
    """I from the strain change over `samples` macro intervals (a longer window
    than the engine's column), with the tau at each window's end."""
    e, t = b["eps1"], b["time"]
    rate = np.abs(e[samples:] - e[:-samples]) / (t[samples:] - t[:-samples])
    return rate * np.sqrt(mean_mass), b["tau"][samples:]


def read_summary_file(path):
    """(macro columns of the biaxial test, result.ini dict) of a run summary (grainlog-reanalyze summarize)."""
    from ..summary import RunSummary
    s = RunSummary(path)
    outcome = {k: str(v) for k, v in (s.outcome or {}).items()}  # as result.ini's text, like read_result
    return {name: s.macro[name] for name in s.macro.dtype.names}, outcome


def summary(run):
    """The paper's macroscopic numbers for one run (see docs/validation.md): `run` is a run's
    folder or its summary file."""
    if os.path.isfile(run):
        m, res = read_summary_file(run)
    else:
        m, res = read_macro(os.path.join(run, "macro.csv")), read_result(run)
    b = biaxial_part(m)
    s = {"run": run}
    s["phi_i"] = float(res.get("prepared_phi", b["phi"][0]))
    s["z_star_i"] = float(res.get("prepared_z_star", "nan"))
    s["x0_i"] = float(res.get("prepared_rattler_fraction", "nan"))
    tau_c = critical_tau(b)
    s["tau_c"] = tau_c
    if tau_c is None:
        return s
    s["mu_macro"] = tau_c / (tau_c + 2.0)  # (sigma1 - sigma3) / (sigma1 + sigma3)
    inertial, tau = b["inertial_number"][1:], b["tau"][1:]
    early = tau < 0.9 * tau_c
    s["max_I_below_0.9tau_c"] = float(inertial[early].max())
    windowed, tau_w = inertial_over(b, 10, float(res["mean_grain_mass"]))
    s["window_steps"] = int(10 * (b["step"][1] - b["step"][0]))
    s["max_I_window_below_0.9tau_c"] = float(windowed[tau_w < 0.9 * tau_c].max())
    s["frac_I_above_limit_below_0.9tau_c"] = float(np.mean(inertial[early] >= QUASI_STATIC_LIMIT))
    s["median_I_above_tau_c"] = float(np.median(inertial[tau > tau_c]))
    s["tau_dense"] = critical_tau(b, limit=1e-3)
    s["max_I"] = float(inertial.max())
    qs = b["tau"] < 0.9 * tau_c
    s["max_dev_sigma_xx"] = float(np.abs(b["sigma_xx"][qs] - 1.0).max())
    s["max_dev_sigma_yy"] = float(np.abs(b["sigma_yy"][qs] - (1.0 + b["tau"][qs])).max())
    ds = b["dS_S0"]
    k_min = int(np.argmin(ds))
    s["min_dS_S0"] = float(ds[k_min])
    s["tau_at_min_dS_S0"] = float(b["tau"][k_min])
    at_c = np.argmin(np.abs(b["tau"] - tau_c))
    s["dS_S0_at_tau_c"] = float(ds[at_c])
    s["eps1_at_tau_c"] = float(b["eps1"][at_c])
    s["contracts_then_dilates"] = bool(ds[k_min] < 0 and ds[-1] > ds[k_min] and k_min > 0)
    s["contracted_at_tau_c"] = bool(ds[at_c] < 0)
    if "sliding_fraction" in b:
        loading = (b["tau"] > 1.0) & (b["tau"] < 1.8)
        s["sliding_fraction_loading"] = float(np.mean(b["sliding_fraction"][loading]))
    return s

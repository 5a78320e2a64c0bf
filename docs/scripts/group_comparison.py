"""What the group-comparison tables of docs/tradeoffs.md share
(contact_law_summary.py, precision_summary.py): the quantities read from
one run summary of a stress-controlled biaxial run, and mean +- standard
error over samples."""
import math
import os
import sys

import numpy as np

import grainlog

EPS1_FIXED = 0.003  # slip onsets counted up to here: quasi-static in every sample
LOADING = (1.0, 1.8)  # the tau range of the sliding fraction's mean


def stress_controlled(s):
    """tau_c, mu_macro, eps1 at tau_c, median I before it, the sliding
    fraction in LOADING and the slip onsets up to EPS1_FIXED and tau_c of
    the summary `s` (grainlog.open_summary) of a stress-controlled run."""
    m, ev = s.macro, s.slip_events
    before = m["tau"] < s.tau_c
    loading = (m["tau"] > LOADING[0]) & (m["tau"] < LOADING[1])
    return {"seed": int(s.config["grains.seed"]),
            "tau_c": s.tau_c,
            "mu_macro": s.tau_c / (s.tau_c + 2.0),
            "eps1_at_tau_c": float(m["eps1"][before][-1]) if before.any() else float("nan"),
            "median_I": float(np.median(m["inertial_number"][1:][before[1:]])),
            "sliding": float(m["sliding_fraction"][loading].mean()),
            "onsets_to_eps1": int(ev[m["eps1"] <= EPS1_FIXED].sum()),
            "onsets_to_tau_c": int(ev[before].sum())}


def mean_and_error(values):
    """(mean, standard error) of two or more values."""
    m = sum(values) / len(values)
    return m, math.sqrt(sum((x - m) ** 2 for x in values) / (len(values) - 1) / len(values))


def mean_err(values):
    """'mean +- standard error' over the values that are not NaN."""
    v = [x for x in values if x == x]
    if not v:
        return "-"
    if len(v) < 2:
        return "%.4g (n = 1)" % v[0]
    return "%.4g +- %.2g" % mean_and_error(v)

"""A run summary (``grainlog-reanalyze summarize``; log_format/FORMAT.md,
"Run summary"): one run reduced to what the ensemble analyses need, read
whole (a few hundred kB)."""
import os
from typing import Any, Dict, Optional

import numpy as np

from . import macro as _macro
from .errors import FormatError, NoSuchRunError, NotALogError
from .values import Value, ini_values, scalar

SUMMARY_FORMAT = "grainlog-summary"
READABLE_MAJOR = 1
STUDIES = ("stress_rate", "strain", "strain_window")
NETWORKS = ("all", "major", "minor")


class RunSummary:
    """A run summary. Open it with ``grainlog.open_summary(path)``.

    Attributes
    ----------
    path : str
    format_version : tuple of int
    attrs : dict
        The file's root attributes, typed.
    config : dict
        The run's config, ``"section.key"``, typed.
    options : dict
        The analysis settings the summary was made with, typed.
    grains : int
    tau_c : float
        tau_c / sigma3 (NaN without a critical point; ``critical_point`` says why).
    critical_point : str
    median_inertial_number_before_tau_c : float
    macro : numpy structured array
        The biaxial test's macro series (the columns of macro.csv).
    slip_events : numpy int64 array
        Per macro row, the slip onsets after the row before, up to this one.
    crossovers : dict of arrays
        The l* samples: study (str), state (Delta requested), delta (served),
        xi, size (L, Dmax), l_star, l_star_null (Dmax), decay_exponent, bound,
        bound_null (0 value, 1 lower bound, 2 upper bound); ``done`` and
        ``skipped`` say whether the collapse could use the log.
    decays : dict of arrays
        state, delta, q, exponent of <tau-dot^q>(L).
    overlaps : dict
        chi4's raw counts per initial snapshot: step, contacts (I x 3: all,
        major, minor), slid (I x 3W), slid_by_tau_c (I x 3) and, from format
        1.1, slid_to_end (I x 3); ``tau_c`` and ``skipped``.
    """

    def __init__(self, path: str):
        if not os.path.exists(path):
            raise NoSuchRunError("%s: no such file" % path)
        if os.path.isdir(path):
            raise NotALogError("%s: a folder, not a run summary (a run log? use grainlog.open_log)" % path, path)
        import h5py
        self.path = path
        try:
            with h5py.File(path, "r") as f:
                self._read(f)
        except OSError as e:
            raise FormatError("%s: not a readable HDF5 run summary (%s)" % (path, e), path) from None
        except KeyError as e:
            raise FormatError("%s: a run summary without %s" % (path, e), path) from None

    def _read(self, f: Any) -> None:
        path = self.path
        if scalar(f.attrs.get("format", b"")) != SUMMARY_FORMAT:
            raise NotALogError("%s: not a grainlog run summary" % path, path)
        version = tuple(int(v) for v in f.attrs["format_version"])
        if version[0] > READABLE_MAJOR:
            raise FormatError("%s: summary format %d is newer than this reader" % (path, version[0]), path)
        self.format_version = version
        self.attrs = {k: scalar(v) for k, v in f.attrs.items()}
        values, phase = f["macro/values"][...], f["macro/phase"][...]
        phases = scalar(f["macro"].attrs["phases"]).split(",")
        columns = scalar(f["macro"].attrs["columns"]).split(",")
        self.macro = np.zeros(len(values), dtype=_macro.DTYPE)
        for k, name in enumerate(columns):
            self.macro[name] = values[:, k]
        self.macro["phase"] = [phases[p] for p in phase]
        self.slip_events = f["macro/slip_events"][...].astype(np.int64)
        c = f["crossovers"]
        v = c["values"][...]
        self.crossovers: Dict[str, Any] = {"study": np.array([STUDIES[k] for k in c["study"][...]])}
        for k, name in enumerate(scalar(c.attrs["columns"]).split(",")):
            self.crossovers[name] = v[:, k]
        bound = c["bound"][...].reshape(-1, 2)
        self.crossovers["bound"], self.crossovers["bound_null"] = bound[:, 0], bound[:, 1]
        self.crossovers["done"] = bool(scalar(c.attrs["done"])) if "done" in c.attrs else True
        self.crossovers["skipped"] = scalar(c.attrs["skipped"]) if "skipped" in c.attrs else ""
        decay = c["decay"][...].reshape(-1, 4)
        self.decays = {name: decay[:, k] for k, name in enumerate(("state", "delta", "q", "exponent"))}
        o = f["overlaps"]
        self.overlaps: Dict[str, Any] = {name: o[name][...] for name in
                                         ("step", "contacts", "slid", "slid_by_tau_c", "slid_to_end") if name in o}
        self.overlaps["tau_c"] = float(scalar(o.attrs["tau_c"]))
        self.overlaps["skipped"] = scalar(o.attrs["skipped"])
        self.config: Dict[str, Value] = ini_values(self.attrs["config"])
        self.options: Dict[str, Value] = ini_values("[options]\n" + self.attrs["options"], prefix_sections=False)
        self.source = self.attrs["source"]
        #: The log's run id (None for a summary from before run ids).
        self.run_id: Optional[str] = self.attrs.get("run_id")
        self.grains = int(self.attrs["grains"])
        self.tau_c = float(self.attrs["tau_c"])
        self.critical_point = self.attrs["critical_point"]
        self.median_inertial_number_before_tau_c = float(self.attrs["median_inertial_number_before_tau_c"])

    def __repr__(self) -> str:
        return "RunSummary(%r, grains=%d, tau_c=%g)" % (self.path, self.grains, self.tau_c)

    @property
    def outcome(self) -> Optional[Dict[str, Value]]:
        """The run's result.ini as a dict of typed values, or None if it had none."""
        text = self.attrs.get("result")
        return ini_values(text, prefix_sections=False) if text else None

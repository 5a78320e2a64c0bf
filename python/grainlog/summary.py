"""A run summary (``grainlog-reanalyze summarize``; log_format/FORMAT.md,
"Run summary"): one run reduced to what the ensemble analyses need, read
whole (a few hundred kB)."""
import os
from typing import Any, Dict, Optional, Tuple

import numpy as np

from . import macro as _macro
from .errors import FormatError, NoSuchRunError, NotALogError
from .values import Value, ini_values, scalar

#: d eps_p, the unit of the options' strain windows written as multiples
#: ("2p": 2e-5; reanalysis/timeline/include/grainlog/reanalysis/timeline/window_selection.h).
D_EPS_P = 1e-5

SUMMARY_FORMAT = "grainlog-summary"
READABLE_MAJOR = 1
STUDIES = ("stress_rate", "strain", "strain_window")
NETWORKS = ("all", "major", "minor")


# The fields each summary format added, for the error that names it.
_ADDED_IN = {"slid_to_end": (1, 1), "count-to": (1, 1)}


class _Fields(dict):
    """A summary's dict of fields: a field the file's format lacks raises
    KeyError saying so (and which format has it)."""

    def __init__(self, path: str, version: Tuple[int, ...], what: str, values: Dict[str, Any]):
        super().__init__(values)
        self._where, self._version, self._what = path, version, what

    def __missing__(self, key: str) -> Any:
        added = _ADDED_IN.get(key)
        format_text = "%d.%d" % tuple(self._version[:2])
        if added and tuple(self._version[:2]) < added:
            raise KeyError("%s: summary format %s has no %s[%r] (written from format %d.%d on; summarize the log "
                           "again)" % (self._where, format_text, self._what, key, added[0], added[1]))
        raise KeyError("%s: no %s[%r] in this summary (format %s)" % (self._where, self._what, key, format_text))


def _typed_option(name: str, value: Value) -> Any:
    """An analysis option as a value: a list as a tuple of numbers (a strain
    window "2p" as 2 * D_EPS_P), a number as itself, a word as text."""
    if not isinstance(value, str) or "," not in value and not value.endswith("p"):
        return value
    items = []
    for item in value.split(","):
        try:
            items.append(float(item[:-1]) / round(1 / D_EPS_P) if item.endswith("p") else
                         int(item) if item.lstrip("-").isdigit() else float(item))
        except ValueError:
            return value  # words, as "largest window"
    return tuple(items) if "," in value or name.endswith("windows") else items[0]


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
    options_text : dict
        The same as written (``"q": "1,2"``, ``"chi4-windows": "0.01p,..."``).
    tau_c : float
        tau_c / sigma3 (NaN without a critical point).
    critical_point : bool
        Whether the run has one (detected, or tau_c given to summarize).
    critical_point_reason : str
        Why it has none ("" when it has one).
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
        chi4's raw counts for I initial snapshots: step (I), contacts (I x 3:
        the networks all, major, minor), slid (I x 3W: column n * W + w, the
        contacts of network n that slid within window w of the options'
        chi4-windows), slid_by_tau_c (I x 3: up to tau_c) and, from format
        1.1, slid_to_end (I x 3: to the run's end); ``tau_c`` and
        ``skipped``. A field the file's format lacks raises KeyError naming
        the format that has it.
    """

    def __init__(self, path: str):
        if not os.path.exists(path):
            raise NoSuchRunError("%s: no such file" % path, path)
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
        self.overlaps: Dict[str, Any] = _Fields(path, version, "overlaps", {
            name: o[name][...] for name in ("step", "contacts", "slid", "slid_by_tau_c", "slid_to_end") if name in o})
        self.overlaps["tau_c"] = float(scalar(o.attrs["tau_c"]))
        self.overlaps["skipped"] = scalar(o.attrs["skipped"])
        self.config: Dict[str, Value] = ini_values(self.attrs["config"])
        self.options_text: Dict[str, Value] = ini_values("[options]\n" + self.attrs["options"], prefix_sections=False)
        self.options: Dict[str, Any] = _Fields(path, version, "options",
                                               {k: _typed_option(k, v) for k, v in self.options_text.items()})
        self.source = self.attrs["source"]
        #: The log's run id (None for a summary from before run ids).
        self.run_id: Optional[str] = self.attrs.get("run_id")
        self.grains = int(self.attrs["grains"])
        self.tau_c = float(self.attrs["tau_c"])
        said = str(self.attrs["critical_point"])
        self.critical_point = said == "yes"
        self.critical_point_reason = "" if self.critical_point else said
        self.median_inertial_number_before_tau_c = float(self.attrs["median_inertial_number_before_tau_c"])

    def __repr__(self) -> str:
        return "RunSummary(%r, grains=%d, tau_c=%g)" % (self.path, self.grains, self.tau_c)

    @property
    def outcome(self) -> Optional[Dict[str, Value]]:
        """The run's result.ini as a dict of typed values, or None if it had none."""
        text = self.attrs.get("result")
        return ini_values(text, prefix_sections=False) if text else None

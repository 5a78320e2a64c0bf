"""A log's full states (snapshots/step_N.h5, log_format/FORMAT.md "State
file"): the list of them, looked up by index, step or axial strain, and one
read into arrays by grain id."""
import bisect
import glob
import os
import re
from typing import Any, Callable, Dict, Iterator, List, Optional, Union

import numpy as np

from .errors import FormatError
from .values import scalar

STATE_FORMAT = "grainlog-state"
READABLE_MAJOR = 2  # 2.0: /grains/fluctuating_velocity; 1.x: /grains/velocity


def _text(value: Any) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


_STEP_NAME = re.compile(r"^step_(\d+)\.h5$")


class Snapshot:
    """One full state: a log's snapshot (``snapshots/step_N.h5``) or any
    state file (``prepared.h5``, ``final.h5``, a packing); ``read()`` loads
    its arrays.

    Attributes
    ----------
    path : str
    step : int
        The global step of the state (from a snapshot's name; from the
        file's attributes for another state file).
    eps1 : float or None
        The axial strain at this step, from the log's macro series (linear
        between rows), for a log's snapshot in the biaxial test; None
        elsewhere.
    time, phase : from the file's attributes (step * dt, and ``prepare``,
        ``biaxial`` or ``packing``), without reading its arrays.
    """

    def __init__(self, path: str, run: Optional["RunOfSnapshots"] = None,
                 eps1_of_step: Optional[Callable[[np.ndarray], np.ndarray]] = None):
        self.path = os.fspath(path)
        match = _STEP_NAME.match(os.path.basename(self.path))
        self.step = int(match.group(1)) if match else int(self._attribute("step"))
        self._run = run
        self._eps1_of_step = eps1_of_step

    def __repr__(self) -> str:
        return "Snapshot(step=%d)" % self.step

    def _attribute(self, name: str) -> Any:
        import h5py
        if not os.path.exists(self.path):
            raise FormatError("%s: no such state file" % self.path, self.path)
        try:
            with h5py.File(self.path, "r") as f:
                if _text(f.attrs.get("format", b"")) != STATE_FORMAT:
                    raise FormatError("%s: not a grainlog state file" % self.path, self.path)
                return scalar(f.attrs[name])
        except (OSError, KeyError) as e:
            raise FormatError("%s: unreadable state file (%s)" % (self.path, e), self.path) from None

    @property
    def eps1(self) -> Optional[float]:
        if self._eps1_of_step is None:
            return None
        value = float(self._eps1_of_step(np.array([self.step]))[0])
        return value if np.isfinite(value) else None

    @property
    def time(self) -> float:
        return self.step * float(self._attribute("dt"))

    @property
    def phase(self) -> str:
        return _text(self._attribute("phase"))

    def read(self, dims: int = 2) -> Dict[str, Any]:
        """The state as arrays by grain id (0-based).

        Parameters
        ----------
        dims : 2 or 3
            3 gives positions, velocities and forces as N x 3 arrays (z = 0),
            as 3D tools (freud, OVITO, MDAnalysis) expect.

        Returns
        -------
        dict with
            step (int), time (float, step * dt, model time units), dt, phase (str);
            id, radius, mass (Dmax, 2D mass density 1);
            position (in the cell, [0, L)), unwrapped, image;
            velocity (total: the cell's affine part plus the fluctuating one),
            fluctuating_velocity (what the engine integrates), spin;
            force (N x dims, sigma3 Dmax) and torque (sigma3 Dmax^2): the net
            contact force and torque on each grain, None in files without them;
            cell (h, the side lengths), cell_rate (hdot), centre (h / 2, of
            dims components);
            box: ``{"Lx", "Ly", "xy", "is2D"}``, so that
            ``freud.box.Box(**state["box"])`` is the cell (positions centred
            on it: ``position - centre``);
            contacts: i, j (i < j, int64), fn, ft, touching, sliding;
            exact: False for a float32 strain snapshot (analysis only).
        """
        if dims not in (2, 3):
            raise ValueError("dims must be 2 or 3, not %r" % (dims,))
        import h5py
        try:
            with h5py.File(self.path, "r") as f:
                if _text(f.attrs.get("format", b"")) != STATE_FORMAT:
                    raise FormatError("%s: not a grainlog state file" % self.path, self.path)
                major = int(f.attrs["format_version"][0])
                if major > READABLE_MAJOR:
                    raise FormatError("%s: state format %d is newer than this reader" % (self.path, major), self.path)
                state = self._arrays(f, dims)
        except (OSError, KeyError) as e:
            raise FormatError("%s: unreadable snapshot (%s)" % (self.path, e), self.path) from None
        if self._run is not None:
            self._run.check(self.path, state)
        return state

    def _arrays(self, f: Any, dims: int) -> Dict[str, Any]:
        g, c = f["grains"], f["contacts"]
        cell = f["cell"].attrs
        h, hdot = np.asarray(cell["h"], dtype=float), np.asarray(cell["hdot"], dtype=float)
        s = g["reduced_position"][...].astype(float)
        image = g["image"][...].astype(np.int64)
        u = g["fluctuating_velocity" if int(f.attrs["format_version"][0]) >= 2 else "velocity"][...].astype(float)
        key = c["key"][...].astype(np.uint64)
        flags = c["flags"][...]
        force = g["force"][...].astype(float) if "force" in g else None
        step, dt = int(scalar(f.attrs["step"])), float(scalar(f.attrs["dt"]))

        def lift(a: Optional[np.ndarray]) -> Optional[np.ndarray]:
            if a is None or dims == 2:
                return a
            return np.column_stack([a, np.zeros(len(a))])

        return {
            "step": step, "time": step * dt, "dt": dt, "phase": _text(f.attrs["phase"]),
            "id": g["id"][...].astype(np.int64), "radius": g["radius"][...], "mass": g["mass"][...],
            "cell": h, "cell_rate": hdot, "centre": np.append(h / 2, 0.0) if dims == 3 else h / 2,
            "box": {"Lx": float(h[0]), "Ly": float(h[1]), "xy": 0.0, "is2D": True},
            "position": lift(s * h), "unwrapped": lift((s + image) * h), "image": image,
            "velocity": lift(hdot * s + u), "fluctuating_velocity": lift(u),
            "spin": g["spin"][...].astype(float),
            "force": lift(force),
            "torque": g["torque"][...].astype(float) if "torque" in g else None,
            "contacts": {"i": (key >> np.uint64(32)).astype(np.int64),
                         "j": (key & np.uint64(0xFFFFFFFF)).astype(np.int64),
                         "fn": c["normal_force"][...].astype(float) if "normal_force" in c else None,
                         "ft": c["tangential_force"][...].astype(float),
                         "touching": (flags & 1) != 0, "sliding": (flags & 2) != 0},
            "exact": _text(f.attrs["precision"]) == "float64",
            "run_id": _text(f.attrs["run_id"]) if "run_id" in f.attrs else None,
        }


class RunOfSnapshots:
    """What a log's snapshots must carry to be its run's: the header's run id
    and its grains (radii and masses, bit for bit)."""

    def __init__(self, header_path: str, run_id: Optional[str], radius: np.ndarray, mass: np.ndarray):
        self.header_path, self.run_id, self.radius, self.mass = header_path, run_id, radius, mass

    def check(self, path: str, state: Dict[str, Any]) -> None:
        if state["run_id"] != self.run_id:
            raise FormatError("%s: of run %s, not of %s's run %s: the snapshot or the header is another run's" %
                              (path, state["run_id"] or "(none)", self.header_path, self.run_id or "(none)"), path)
        if not (np.array_equal(state["radius"], self.radius) and np.array_equal(state["mass"], self.mass)):
            raise FormatError("%s: its %d grains are not those of %s (%d grains): the snapshot or the header is "
                              "another run's" % (self.header_path, len(self.radius), path, len(state["radius"])), path)


class SnapshotList:
    """The snapshots of a log, in step order: ``len``, iteration, indexing
    and slicing as a list, lookup by step (``at_step``) and by axial strain
    (``nearest_eps1``), and ``refresh()`` to see the snapshots a live run
    has published since."""

    def __init__(self, directory: str, eps1_of_step: Optional[Callable[[np.ndarray], np.ndarray]] = None,
                 run: Optional[RunOfSnapshots] = None):
        self.directory = directory
        self._eps1_of_step = eps1_of_step
        self._run = run
        self._items: List[Snapshot] = []
        self.refresh()

    def refresh(self) -> "SnapshotList":
        """Re-reads the folder (a published snapshot is complete: the engine
        renames it into place)."""
        paths = glob.glob(os.path.join(self.directory, "snapshots", "step_*.h5"))
        self._items = sorted((Snapshot(p, self._run, self._eps1_of_step) for p in paths
                              if _STEP_NAME.match(os.path.basename(p))), key=lambda s: s.step)
        return self

    def __len__(self) -> int:
        return len(self._items)

    def __iter__(self) -> Iterator[Snapshot]:
        return iter(self._items)

    def __getitem__(self, k: Union[int, slice]) -> Union[Snapshot, List[Snapshot]]:
        return self._items[k]

    def __repr__(self) -> str:
        if not self._items:
            return "SnapshotList([])"
        return "SnapshotList(%d snapshots, steps %d..%d)" % (len(self), self._items[0].step, self._items[-1].step)

    @property
    def steps(self) -> np.ndarray:
        """The snapshots' steps, ascending (int64)."""
        return np.array([s.step for s in self._items], dtype=np.int64)

    def at_step(self, step: int) -> Snapshot:
        """The snapshot taken at exactly `step` (KeyError if there is none)."""
        k = bisect.bisect_left([s.step for s in self._items], step)
        if k < len(self._items) and self._items[k].step == step:
            return self._items[k]
        raise KeyError("%s: no snapshot at step %d" % (self.directory, step))

    def nearest_step(self, step: int) -> Snapshot:
        """The snapshot nearest to `step`."""
        if not self._items:
            raise KeyError("%s: no snapshot" % self.directory)
        steps = self.steps
        return self._items[int(np.argmin(np.abs(steps - step)))]

    def nearest_eps1(self, eps1: float, tolerance: Optional[float] = None) -> Snapshot:
        """The biaxial test's snapshot whose axial strain (from the macro
        series, linear between rows) is nearest to `eps1`; its ``eps1``
        says how near. With `tolerance`, KeyError where the nearest is
        farther from `eps1` than that."""
        if self._eps1_of_step is None:
            raise ValueError("these snapshots have no macro series to look eps1 up in")
        steps = self.steps
        strains = self._eps1_of_step(steps)
        valid = np.isfinite(strains)
        if not valid.any():
            raise KeyError("%s: no snapshot in the biaxial test" % self.directory)
        candidates = np.nonzero(valid)[0]
        k = int(candidates[np.argmin(np.abs(strains[valid] - eps1))])
        if tolerance is not None and abs(strains[k] - eps1) > tolerance:
            raise KeyError("%s: the snapshot nearest to eps1 = %g is at eps1 = %g (step %d), farther than the "
                           "tolerance %g" % (self.directory, eps1, strains[k], self._items[k].step, tolerance))
        return self._items[k]

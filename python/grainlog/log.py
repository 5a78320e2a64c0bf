"""A run log (a run's output.dir): its header and config, macro series, slip
onsets, snapshots and outcome, read as the C++ tools read it.

Damage is treated as ``grainlog-reanalyze`` treats it: every sound block
before a damaged one is readable, so a step range that lies wholly before
the damage is read; a range that reaches it raises FormatError with the byte
offset and the last good step. A finished run (one with result.ini) must
reach its final step: a stream that stops short of it is damage too; only a
run still being written, or killed, may end early, and a read that reaches
the end of such a run's stream warns (UnfinishedRunWarning), as
``grainlog-reanalyze events`` notes it.
"""
import os
import struct
import warnings
from typing import Any, Dict, Iterator, Optional, Tuple

import numpy as np

from . import events as _events
from . import macro as _macro
from .errors import FormatError, NoSuchRunError, NotALogError, RunStartingError, UnfinishedRunWarning
from .run_id import ids_named
from .snapshots import RunOfSnapshots, SnapshotList
from .stream import INTERVAL, Block, Cursor, Stream, StreamEnd
from .values import Value, ini_values, reference_defaults, scalar

LOG_FORMAT = "grainlog-run-log"
READABLE_MAJOR = 1


def _looks_like_hdf5(path: str) -> bool:
    with open(path, "rb") as f:
        return f.read(8) == b"\x89HDF\r\n\x1a\n"


def path_argument(path: Any, what: str) -> str:
    """`path` as a str (an os.PathLike too); TypeError naming `what` for anything else."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("%s: a path (str or os.PathLike), not %r" % (what, path))
    return os.fspath(path)


def check_run_directory(directory: str) -> str:
    """The header's path, or the error that says why `directory` is no log."""
    if not os.path.exists(directory):
        raise NoSuchRunError("%s: no such file or directory" % directory, directory)
    if os.path.isfile(directory):
        if _looks_like_hdf5(directory):
            import h5py
            try:
                with h5py.File(directory, "r") as f:
                    kind = f.attrs.get("format", b"")
            except OSError:
                kind = b""
            if (kind.decode() if isinstance(kind, bytes) else str(kind)) == "grainlog-summary":
                raise NotALogError("%s: a run summary, not a log (use grainlog.open_summary)" % directory, directory)
        raise NotALogError("%s: a file, not a run log (a log is a run's output.dir)" % directory, directory)
    header = os.path.join(directory, "header.h5")
    if not os.path.exists(header):
        if any(os.path.exists(os.path.join(directory, name)) for name in ("run.ini", "writer.lock", "macro.csv")):
            raise RunStartingError("%s: a run that has not yet written its log's header (header.h5); "
                                   "try again once it has started" % directory)
        raise NotALogError("%s: not a run log (no header.h5)" % directory, directory)
    return header


def _writer_pid(lock_path: str) -> Optional[int]:
    """The pid holding the run's writer lock (a POSIX record lock on
    writer.lock, as log_format/src/writer_lock.cpp takes it), or None."""
    if not os.path.exists(lock_path):
        return None
    import fcntl
    flock = struct.pack("hhqqi4x", fcntl.F_WRLCK, os.SEEK_SET, 0, 0, 0)  # struct flock on Linux
    fd = os.open(lock_path, os.O_RDONLY)
    try:
        l_type, _, _, _, pid = struct.unpack("hhqqi4x", fcntl.fcntl(fd, fcntl.F_GETLK, flock))
    finally:
        os.close(fd)
    return pid if l_type != fcntl.F_UNLCK else None


class RunLog:
    """A run log. Open it with ``grainlog.open_log(directory)``, best as a
    context manager (``with grainlog.open_log(d) as log: ...``).

    Attributes
    ----------
    directory : str
    header : dict
        The header's attributes, typed (``dt`` a float, ``seed`` an int).
    config : dict
        Every config key in effect, ``"section.key"``, typed (numbers as numbers);
        a key the header's config leaves out (``contact.cell_motion`` at its
        default) at the default its ``config_reference`` gives.
    radius, mass : numpy arrays by grain id.
    snapshots : SnapshotList
    """

    def __init__(self, directory: "str | os.PathLike[str]"):
        self.directory = directory = path_argument(directory, "open_log")
        header = check_run_directory(directory)
        import h5py
        try:
            with h5py.File(header, "r") as f:
                kind = scalar(f.attrs.get("format", b""))
                if kind != LOG_FORMAT:
                    raise NotALogError("%s: an HDF5 file, but not a grainlog run-log header" % header, header)
                version = f.attrs["format_version"]
                if int(version[0]) > READABLE_MAJOR:
                    raise FormatError("%s: run log format %d is newer than this reader" % (header, version[0]),
                                      header)
                self.header = {k: scalar(v) for k, v in f.attrs.items()}
                self.radius, self.mass = f["grains/radius"][...], f["grains/mass"][...]
        except (OSError, KeyError) as e:
            raise FormatError("%s: unreadable header (%s)" % (header, e), header) from None
        # The config as written, and the defaults of the keys it leaves out.
        self.config: Dict[str, Value] = {**reference_defaults(self.header.get("config_reference", "")),
                                         **ini_values(self.header["config"])}
        #: The run's identity (16 hex digits; None for a log from before run ids):
        #: the stream's blocks and the snapshots carry it.
        self.run_id: Optional[str] = self.header.get("run_id")
        if self.run_id is not None and not (len(self.run_id) == 16 and
                                            all(c in "0123456789abcdefABCDEF" for c in self.run_id)):
            raise FormatError("%s: run_id %r is not 16 hex digits" % (header, self.run_id), header)
        if self.run_id is not None:
            self._check_run_id(header)
        self.stream = Stream(os.path.join(directory, "stream.glog"), self.run_id, check_tags=self.run_id is not None)
        self.snapshots = SnapshotList(directory, self._eps1_of_steps,
                                      RunOfSnapshots(header, self.run_id, self.radius, self.mass))
        self._macro_cache: Optional[np.ndarray] = None

    def _check_run_id(self, header: str) -> None:
        """The header's id must be the one its config and grains make (FORMAT.md,
        "Run id"), as the C++ readers require."""
        definition = int(self.header.get("run_id_definition", 1))
        try:
            ids = ids_named(definition, self.header["config"], self.header.get("initial_state"), self.radius,
                            self.mass)
        except ValueError as e:
            raise FormatError("%s: %s" % (header, e), header) from None
        if self.run_id.lower() not in ids:
            raise FormatError("%s: its run id %s is not the id of the config and grains it holds (%s): the header "
                              "was edited or is damaged" % (header, self.run_id, ids[0]), header)

    def __enter__(self) -> "RunLog":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """Drops what the log keeps in memory (files are opened per read)."""
        self._macro_cache = None

    def __repr__(self) -> str:
        return "RunLog(%r)" % self.directory

    @property
    def outcome(self) -> Optional[Dict[str, Value]]:
        """result.ini as a dict of typed values, or None while the run goes on (or if it failed)."""
        path = os.path.join(self.directory, "result.ini")
        if not os.path.exists(path):
            return None
        with open(path) as f:
            return ini_values(f.read(), prefix_sections=False)

    @property
    def is_being_written(self) -> bool:
        """True while an engine holds the run's writer lock."""
        return _writer_pid(os.path.join(self.directory, "writer.lock")) is not None

    @property
    def stream_end(self) -> StreamEnd:
        """Where the stream's sound blocks end, from a pass over every block's
        checksums: ("complete" | "truncated" | "damaged", byte offset, last
        step, reason). A finished run whose stream stops short of its final
        step is "damaged" here."""
        end = self.stream.scan()
        return self._judged(end)

    def _final_step(self) -> Optional[int]:
        outcome = self.outcome
        return int(outcome["final_step"]) if outcome and "final_step" in outcome else None

    def _judged(self, end: StreamEnd) -> StreamEnd:
        final = self._final_step()
        if end.state != "damaged" and final is not None and (end.last_step is None or end.last_step < final):
            return StreamEnd("damaged", end.offset, end.last_step,
                             "the stream stops at step %s, short of the finished run's final step %d (%s)" %
                             (end.last_step, final, "cut mid-block" if end.state == "truncated" else
                              "cut at a block boundary"))
        return end

    def _intervals(self, from_step: Optional[int] = None,
                   to_step: Optional[int] = None) -> Iterator[Tuple[Block, bytes, bytes]]:
        """The interval blocks that overlap [from_step, to_step], each with its two sections."""
        blocks = self.stream.blocks(from_step=from_step, to_step=to_step)
        try:
            for block in blocks:
                if block.kind != INTERVAL:
                    continue
                r = Cursor(block.payload, block.where)
                yield block, r.section(), r.section()
        except FormatError as e:
            if to_step is not None and e.last_step_reaches(to_step):
                return  # the range lies wholly before the damage
            raise
        end = self.stream.end
        if end is None:
            return  # stopped at to_step, before the stream's end
        judged = self._judged(end)
        if to_step is not None and judged.last_step is not None and to_step <= judged.last_step:
            return  # the sound blocks hold the whole range asked for: what follows is not read
        if judged.state == "damaged":
            raise FormatError("%s: %s (byte %d)" % (self.stream.path, judged.reason, judged.offset),
                              self.stream.path, judged.offset, judged.last_step)
        if self.outcome is None:
            self._warn_unfinished(judged)  # the range asked for reaches past what the stream holds

    def _warn_unfinished(self, end: StreamEnd) -> None:
        how = ("stops mid-block at byte %d (an interrupted write)" % end.offset if end.state == "truncated"
               else "ends at a whole block")
        who = "is being written" if self.is_being_written else "was killed or failed"
        warnings.warn(UnfinishedRunWarning(
            "%s: a run without an outcome (no result.ini): it %s; its stream %s, so what was read ends at step %s" %
            (self.directory, who, how, end.last_step)), stacklevel=3)

    def events(self, from_step: Optional[int] = None, to_step: Optional[int] = None,
               as_dataframe: bool = False) -> Any:
        """Slip onsets with from_step <= step <= to_step.

        Returns
        -------
        dict of numpy arrays ``step`` (int64), ``i``, ``j`` (int64 grain ids,
        0-based, i < j), ``fn``, ``ft`` (float32, sigma3 Dmax: the contact's
        forces at the onset), or a pandas DataFrame with ``as_dataframe=True``.
        """
        parts = []
        for block, events_payload, _ in self._intervals(from_step, to_step):
            e = _events.decode(events_payload, block.first_step, block.where)
            keep = np.ones(len(e["step"]), dtype=bool)
            if from_step is not None:
                keep &= e["step"] >= from_step
            if to_step is not None:
                keep &= e["step"] <= to_step
            parts.append({k: v[keep] for k, v in e.items()})
        table = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]} if parts else _events.empty()
        if as_dataframe:
            import pandas
            return pandas.DataFrame(table)
        return table

    def macro(self, as_dataframe: bool = False) -> Any:
        """The macro series (the columns of macro.csv: step, time, sigma_xx,
        sigma_yy, sigma_xy, tau (units of sigma3), eps1, dS_S0,
        inertial_number, phi, z_star, rattler_fraction, sliding_fraction,
        contacts, kinetic_energy, phase) as a numpy structured array, or a
        pandas DataFrame with ``as_dataframe=True``."""
        rows = [_macro.decode(m, block.where) for block, _, m in self._intervals()]
        table = np.concatenate(rows) if rows else _macro.empty()
        self._macro_cache = table
        if as_dataframe:
            import pandas
            return pandas.DataFrame({name: table[name] for name in table.dtype.names})
        return table

    def _eps1_of_steps(self, steps: np.ndarray) -> np.ndarray:
        """eps1 of the biaxial test at each step (NaN outside it)."""
        m = self._macro_cache if self._macro_cache is not None else self.macro()
        b = m[m["phase"] == "biaxial"]
        if len(b) == 0:
            return np.full(len(steps), np.nan)
        eps1 = np.interp(steps, b["step"], b["eps1"])
        eps1[(steps < b["step"][0]) | (steps > b["step"][-1])] = np.nan
        return eps1

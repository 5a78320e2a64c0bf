"""Read grainlog run logs from Python (numpy and h5py; pandas if present).

    import grainlog
    log = grainlog.open("runs/paper_2500")
    log.config["biaxial.dsigma1"]            # every config key in effect, as text
    macro = log.macro()                      # numpy structured array, the columns of macro.csv
    ev = log.events(from_step=1_000_000, to_step=1_100_000)   # dict of arrays: step, i, j, fn, ft
    snap = log.snapshots[-1].read()          # positions, velocities, spins, contacts, cell
    log.outcome                              # result.ini, or None while running
    s = grainlog.open_summary("results/small/n2500/seed_0001.h5")   # a run summary (summarize)
    s.macro, s.outcome, s.crossovers, s.overlaps

The stream (stream.glog, log_format/FORMAT.md) is decoded here from its
specification: every block's header and payload checksums are verified, a
damaged block raises FormatError naming its byte offset, and an incomplete
last block (a log being written) ends the stream quietly (`stream_end`).
A step range skips whole blocks by their headers without decompressing
them. Grain ids are 0-based everywhere, as in the C++ tools' tables.
"""
import configparser
import glob
import os
import struct
import zlib

import numpy as np

__all__ = ["open", "open_summary", "RunLog", "RunSummary", "Snapshot", "FormatError"]

BLOCK_HEADER = struct.Struct("<4sHHHHIIIqqII")  # 48 bytes (FORMAT.md, stream.glog)
MAGIC = b"GLBK"
READABLE_MAJOR = 1
RECENT_PAIRS = 64
MACRO_FLOATS = ("time", "sigma_xx", "sigma_yy", "sigma_xy", "tau", "eps1", "dS_S0", "inertial_number", "phi",
                "z_star", "rattler_fraction", "sliding_fraction", "kinetic_energy")
MACRO_DTYPE = np.dtype([("step", "i8")] + [(c, "f8") for c in MACRO_FLOATS[:12]] + [("contacts", "i8"),
                       ("kinetic_energy", "f8"), ("phase", "U16")])


class FormatError(Exception):
    """A log that is not one, or is damaged: the message names the file and the byte offset."""


class _Bytes:
    """A cursor over a payload, with the stream's varints."""

    def __init__(self, data, where):
        self.data, self.at, self.where = data, 0, where

    def take(self, n):
        if self.at + n > len(self.data):
            raise FormatError("%s: payload ends early" % self.where)
        chunk = self.data[self.at:self.at + n]
        self.at += n
        return chunk

    def varint(self):
        value, shift = 0, 0
        while True:
            byte = self.take(1)[0]
            value |= (byte & 0x7F) << shift
            if byte < 0x80:
                return value
            shift += 7
            if shift > 63:
                raise FormatError("%s: varint too long" % self.where)

    def signed(self):
        z = self.varint()
        return (z >> 1) ^ -(z & 1)

    def section(self):
        raw_size, packed_size = self.varint(), self.varint()
        body = self.take(raw_size if packed_size == 0 else packed_size)
        if packed_size == 0:
            return body
        raw = zlib.decompress(body)
        if len(raw) != raw_size:
            raise FormatError("%s: section does not decompress to its size" % self.where)
        return raw


def _decode_events(payload, first_step, where):
    r = _Bytes(payload, where)
    (mu,) = struct.unpack("<d", r.take(8))
    r.take(1)  # force mantissa bits: the dropped bits are zeros already
    n = r.varint()
    steps = np.empty(n, dtype=np.int64)
    step = first_step
    for k in range(n):
        step += r.varint()
        steps[k] = step
    flags, ranks, keys = [0] * n, [0] * n, [0] * n
    recent, previous_new_i = [], 0
    for k in range(n):
        code = r.varint()
        flags[k], rank = code & 3, (code >> 2) - 1
        if rank >= 0:
            if rank >= len(recent):
                raise FormatError("%s: slip event refers to an unknown pair" % where)
            key = recent.pop(rank)
        else:
            i = previous_new_i + r.signed()
            j = i + r.varint()
            previous_new_i = i
            key = (i << 32) | j
        ranks[k], keys[k] = rank, key
        recent.insert(0, key)
        del recent[RECENT_PAIRS:]
    planes = np.frombuffer(r.take(4 * n), dtype=np.uint8).reshape(4, n).astype(np.uint32)
    codes = planes[0] | (planes[1] << 8) | (planes[2] << 16) | (planes[3] << 24)
    fn_bits = np.empty(n, dtype=np.uint32)
    ft = np.empty(n, dtype=np.float32)
    recent_fn, previous = [], 0  # [(key, fn bits)], most recent first
    for k in range(n):
        rank = ranks[k]
        if rank >= 0:
            _, reference = recent_fn.pop(rank)
        else:
            reference = previous
        bits = int(codes[k]) ^ reference
        recent_fn.insert(0, (keys[k], bits))
        del recent_fn[RECENT_PAIRS:]
        previous = fn_bits[k] = bits
    fn = fn_bits.view(np.float32)
    for k in range(n):
        if flags[k] & 2:
            (ft[k],) = struct.unpack("<f", r.take(4))
        else:
            on_cone = np.float32(mu * float(fn[k]))
            ft[k] = -on_cone if flags[k] & 1 else on_cone
    keys = np.array(keys, dtype=np.uint64)
    return {"step": steps, "i": (keys >> np.uint64(32)).astype(np.uint32),
            "j": (keys & np.uint64(0xFFFFFFFF)).astype(np.uint32), "fn": fn.copy(), "ft": ft}


def _decode_macro(payload, where):
    r = _Bytes(payload, where)
    n = r.varint()
    rows = np.zeros(n, dtype=MACRO_DTYPE)
    step = 0
    for k in range(n):
        step += r.signed()
        rows["step"][k] = step
    for column in MACRO_FLOATS:
        words = np.frombuffer(r.take(8 * n), dtype="<u8")
        rows[column] = np.bitwise_xor.accumulate(words).view("<f8") if n else []
    contacts = 0
    for k in range(n):
        contacts += r.signed()
        rows["contacts"][k] = contacts
    for k in range(n):
        rows["phase"][k] = r.take(r.varint()).decode()
    return rows


class Snapshot:
    """One full state of the log (snapshots/step_N.h5); read() loads it."""

    def __init__(self, path):
        self.path = path
        self.step = int(os.path.basename(path)[5:-3])

    def __repr__(self):
        return "Snapshot(step=%d)" % self.step

    def read(self):
        """The state as arrays, by grain id (0-based): positions in the cell and unwrapped, velocities
        total (affine + fluctuating) and fluctuating, spins, radii, masses, the cell, and the contacts
        (ids i < j, normal and tangential force, touching / sliding flags)."""
        import h5py
        with h5py.File(self.path, "r") as f:
            g, c = f["grains"], f["contacts"]
            cell = f["cell"].attrs
            h, hdot = np.asarray(cell["h"], dtype=float), np.asarray(cell["hdot"], dtype=float)
            s = g["reduced_position"][...].astype(float)
            image = g["image"][...]
            u = g["velocity"][...].astype(float)
            key = c["key"][...].astype(np.uint64)
            flags = c["flags"][...]
            return {
                "step": int(f.attrs["step"]), "phase": _text(f.attrs["phase"]), "dt": float(f.attrs["dt"]),
                "id": g["id"][...], "radius": g["radius"][...], "mass": g["mass"][...],
                "cell": h, "cell_rate": hdot,
                "position": s * h, "unwrapped": (s + image) * h, "image": image,
                "velocity": hdot * s + u, "fluctuating_velocity": u,
                "spin": g["spin"][...].astype(float),
                "contacts": {"i": (key >> np.uint64(32)).astype(np.uint32),
                             "j": (key & np.uint64(0xFFFFFFFF)).astype(np.uint32),
                             "fn": c["normal_force"][...].astype(float) if "normal_force" in c else None,
                             "ft": c["tangential_force"][...].astype(float),
                             "touching": (flags & 1) != 0, "sliding": (flags & 2) != 0},
                "exact": _text(f.attrs["precision"]) == "float64",
            }


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class RunLog:
    """A run log: its header and config, macro series, slip events, snapshots and outcome."""

    def __init__(self, directory):
        self.directory = directory
        header = os.path.join(directory, "header.h5")
        if not os.path.exists(header):
            raise FormatError("%s: not a run log (no header.h5)" % directory)
        import h5py
        with h5py.File(header, "r") as f:
            if _text(f.attrs.get("format", b"")) != "grainlog-run-log":
                raise FormatError("%s: an HDF5 file, but not a grainlog run-log header" % header)
            self.header = {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in f.attrs.items()}
            self.radius, self.mass = f["grains/radius"][...], f["grains/mass"][...]
        parser = configparser.ConfigParser(interpolation=None)
        parser.read_string(self.header["config"])
        self.config = {"%s.%s" % (section, k): v for section in parser.sections() for k, v in parser[section].items()}
        self.snapshots = sorted((Snapshot(p) for p in glob.glob(os.path.join(directory, "snapshots", "step_*.h5"))
                                 if os.path.basename(p)[5:-3].isdigit()), key=lambda s: s.step)
        self.stream_end = None

    @property
    def outcome(self):
        """result.ini as a dict, or None while the run goes on (or if it failed)."""
        path = os.path.join(self.directory, "result.ini")
        if not os.path.exists(path):
            return None
        parser = configparser.ConfigParser(interpolation=None)
        parser.read(path)
        return dict(parser["result"])

    def _blocks(self):
        """(header fields, payload offset, stored bytes) of every readable block, checksums verified."""
        path = os.path.join(self.directory, "stream.glog")
        with builtins_open(path, "rb") as f:
            data = f.read()
        offset = 0
        self.stream_end = ("complete", len(data))
        previous = None
        while offset < len(data):
            if offset + BLOCK_HEADER.size > len(data):
                self.stream_end = ("truncated", offset)
                return
            fields = BLOCK_HEADER.unpack_from(data, offset)
            magic, major, _, kind, encoding, stored, raw, crc, first, last, _, header_crc = fields
            where = "%s: block at byte %d" % (path, offset)
            if magic != MAGIC or zlib.crc32(data[offset:offset + 44]) != header_crc:
                raise FormatError("%s: damaged header" % where)
            if major > READABLE_MAJOR:
                raise FormatError("%s: stream format %d is newer than this reader" % (where, major))
            start = offset + BLOCK_HEADER.size
            if start + stored > len(data):
                self.stream_end = ("truncated", offset)
                return
            payload = data[start:start + stored]
            if zlib.crc32(payload) != crc:
                raise FormatError("%s: damaged payload (checksum)" % where)
            if previous and (first < previous[0] or last < previous[1]):
                raise FormatError("%s: steps %d..%d go back behind the previous block's" % (where, first, last))
            previous = (first, last)
            if encoding == 1:
                payload = zlib.decompress(payload)
            if len(payload) != raw:
                raise FormatError("%s: payload size" % where)
            yield kind, first, last, payload, where
            offset = start + stored

    def _intervals(self, from_step=None, to_step=None):
        for kind, first, last, payload, where in self._blocks():
            if kind != 1 or (from_step is not None and last < from_step) or (to_step is not None and first > to_step):
                continue
            r = _Bytes(payload, where)
            events_payload, macro_payload = r.section(), r.section()
            yield first, events_payload, macro_payload, where

    def events(self, from_step=None, to_step=None):
        """Slip onsets with from_step <= step <= to_step: dict of numpy arrays step, i, j, fn, ft."""
        parts = []
        for first, events_payload, _, where in self._intervals(from_step, to_step):
            e = _decode_events(events_payload, first, where)
            keep = np.ones(len(e["step"]), dtype=bool)
            if from_step is not None:
                keep &= e["step"] >= from_step
            if to_step is not None:
                keep &= e["step"] <= to_step
            parts.append({k: v[keep] for k, v in e.items()})
        if not parts:
            return {"step": np.empty(0, np.int64), "i": np.empty(0, np.uint32), "j": np.empty(0, np.uint32),
                    "fn": np.empty(0, np.float32), "ft": np.empty(0, np.float32)}
        return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}

    def macro(self, as_dataframe=False):
        """The macro series (the columns of macro.csv) as a numpy structured array, or a pandas
        DataFrame with as_dataframe=True."""
        rows = [_decode_macro(m, where) for _, _, m, where in self._intervals()]
        table = np.concatenate(rows) if rows else np.zeros(0, dtype=MACRO_DTYPE)
        if as_dataframe:
            import pandas
            return pandas.DataFrame({name: table[name] for name in table.dtype.names})
        return table


class RunSummary:
    """A run summary (grainlog-reanalyze summarize; log_format/FORMAT.md, "Run summary"): the macro
    series, the outcome, the l* samples and chi4's counts of one run, read whole (a few hundred kB)."""

    STUDIES = ("stress_rate", "strain", "strain_window")

    def __init__(self, path):
        import h5py
        self.path = path
        with h5py.File(path, "r") as f:
            if _text(f.attrs.get("format", b"")) != "grainlog-summary":
                raise FormatError("%s: not a grainlog run summary" % path)
            if int(f.attrs["format_version"][0]) > READABLE_MAJOR:
                raise FormatError("%s: summary format %d is newer than this reader" % (path, f.attrs["format_version"][0]))
            self.attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in f.attrs.items()}
            values, phase = f["macro/values"][...], f["macro/phase"][...]
            phases = _text(f["macro"].attrs["phases"]).split(",")
            columns = _text(f["macro"].attrs["columns"]).split(",")
            self.macro = np.zeros(len(values), dtype=MACRO_DTYPE)
            for k, name in enumerate(columns):
                self.macro[name] = values[:, k]
            self.macro["phase"] = [phases[p] for p in phase]
            self.slip_events = f["macro/slip_events"][...]  # per macro row, the onsets since the row before
            c = f["crossovers"]
            v = c["values"][...]
            self.crossovers = {"study": np.array([self.STUDIES[k] for k in c["study"][...]])}
            for k, name in enumerate(_text(c.attrs["columns"]).split(",")):
                self.crossovers[name] = v[:, k]
            self.crossovers["bound"], self.crossovers["bound_null"] = c["bound"][:, 0], c["bound"][:, 1]
            o = f["overlaps"]
            # slid_to_end: format 1.1 on; older summaries counted to tau_c only.
            self.overlaps = {name: o[name][...] for name in ("step", "contacts", "slid", "slid_by_tau_c", "slid_to_end")
                             if name in o}
        parser = configparser.ConfigParser(interpolation=None)
        parser.read_string(self.attrs["config"])
        self.config = {"%s.%s" % (section, k): v for section in parser.sections() for k, v in parser[section].items()}
        self.source, self.grains, self.tau_c = self.attrs["source"], int(self.attrs["grains"]), float(self.attrs["tau_c"])

    @property
    def outcome(self):
        """The run's result.ini as a dict, or None if it had none."""
        if not self.attrs.get("result"):
            return None
        parser = configparser.ConfigParser(interpolation=None)
        parser.read_string(self.attrs["result"])
        return dict(parser["result"])


builtins_open = open


def open_summary(path):
    """Opens a run summary file (grainlog-reanalyze summarize)."""
    return RunSummary(path)


def open(directory):  # noqa: A001 (grainlog.open, like h5py.File)
    """Opens the run log in `directory` (a run's output.dir)."""
    return RunLog(directory)

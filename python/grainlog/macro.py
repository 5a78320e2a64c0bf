"""The macro series: the macro section of an interval block (one row every
``output.macro_every`` steps), with the columns of macro.csv. Stresses in
units of sigma3 (compression positive), strains dimensionless, time in the
model's units (sqrt(m/kn) scaled, see docs/model.md), energies in sigma3 Dmax^2."""
import numpy as np

from .stream import Cursor

# The columns of vocabulary/macro_row.h's kMacroColumns, in its order, with
# their types (python/tests/test_schema.py holds them to it); the stream
# keeps the float64 ones in this order.
COLUMNS = (("step", "i8"), ("time", "f8"), ("sigma_xx", "f8"), ("sigma_yy", "f8"), ("sigma_xy", "f8"),
           ("tau", "f8"), ("eps1", "f8"), ("dS_S0", "f8"), ("inertial_number", "f8"), ("phi", "f8"),
           ("z_star", "f8"), ("rattler_fraction", "f8"), ("sliding_fraction", "f8"), ("contacts", "i8"),
           ("kinetic_energy", "f8"))
FLOAT_COLUMNS = tuple(name for name, kind in COLUMNS if kind == "f8")
DTYPE = np.dtype(list(COLUMNS) + [("phase", "U16")])


def empty() -> np.ndarray:
    return np.zeros(0, dtype=DTYPE)


def decode(payload: bytes, where: str) -> np.ndarray:
    """The macro rows of one block, as a structured array of DTYPE."""
    r = Cursor(payload, where)
    n = r.count(8 * len(FLOAT_COLUMNS) + 2, "macro rows")  # each: its doubles, a step and a count varint
    rows = np.zeros(n, dtype=DTYPE)
    step = 0
    for k in range(n):
        step += r.signed()
        rows["step"][k] = step
    for column in FLOAT_COLUMNS:
        words = np.frombuffer(r.take(8 * n), dtype="<u8")
        rows[column] = np.bitwise_xor.accumulate(words).view("<f8") if n else []
    contacts = 0
    for k in range(n):
        contacts += r.signed()
        rows["contacts"][k] = contacts
    for k in range(n):
        rows["phase"][k] = r.take(r.varint()).decode()
    return rows

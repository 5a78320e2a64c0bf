"""The macro series: the macro section of an interval block (one row every
``output.macro_every`` steps), with the columns of macro.csv. Stresses in
units of sigma3 (compression positive), strains dimensionless, time in the
model's units (sqrt(m/kn) scaled, see docs/model.md), energies in sigma3 Dmax^2."""
import numpy as np

from .stream import Cursor

FLOAT_COLUMNS = ("time", "sigma_xx", "sigma_yy", "sigma_xy", "tau", "eps1", "dS_S0", "inertial_number", "phi",
                 "z_star", "rattler_fraction", "sliding_fraction", "kinetic_energy")
DTYPE = np.dtype([("step", "i8")] + [(c, "f8") for c in FLOAT_COLUMNS[:12]] + [("contacts", "i8"),
                 ("kinetic_energy", "f8"), ("phase", "U16")])


def empty() -> np.ndarray:
    return np.zeros(0, dtype=DTYPE)


def decode(payload: bytes, where: str) -> np.ndarray:
    """The macro rows of one block, as a structured array of DTYPE."""
    r = Cursor(payload, where)
    n = r.count(8 * len(FLOAT_COLUMNS) + 2, "macro rows")  # each: 13 doubles, a step and a count varint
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

"""Slip onsets: the events section of an interval block (log_format/FORMAT.md,
"Slip events"), decoded into arrays. Grain ids are 0-based and int64 (so
that differences of ids never wrap); forces are float32 as the log keeps them."""
import struct
from typing import Dict

import numpy as np

from .errors import FormatError
from .stream import Cursor

RECENT_PAIRS = 64
COLUMNS = ("step", "i", "j", "fn", "ft")


def empty() -> Dict[str, np.ndarray]:
    """No events, with the columns' types."""
    return {"step": np.empty(0, np.int64), "i": np.empty(0, np.int64), "j": np.empty(0, np.int64),
            "fn": np.empty(0, np.float32), "ft": np.empty(0, np.float32)}


def decode(payload: bytes, first_step: int, where: str) -> Dict[str, np.ndarray]:
    """The slip onsets of one block: step, i, j (i < j), fn, ft."""
    r = Cursor(payload, where)
    (mu,) = struct.unpack("<d", r.take(8))
    r.take(1)  # force mantissa bits: the dropped bits are zeros already
    n = r.count(6, "slip events")  # each: a step varint, a code varint, 4 bytes of fn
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
            if i < 0 or j >= 1 << 32:
                raise FormatError("%s: slip event with grain ids %d, %d" % (where, i, j))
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
        if ranks[k] >= 0:
            _, reference = recent_fn.pop(ranks[k])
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
    key_array = np.array(keys, dtype=np.uint64)
    return {"step": steps, "i": (key_array >> np.uint64(32)).astype(np.int64),
            "j": (key_array & np.uint64(0xFFFFFFFF)).astype(np.int64), "fn": fn.copy(), "ft": ft}

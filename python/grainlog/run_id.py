"""A run's id, recomputed from what its header says it names (log_format/FORMAT.md,
"Run id"): the config keys the run reads, the digest of the state it
starts from and its grains, as CRC-64/XZ. The reader compares it with the
header's id, as the C++ readers do, so that a config edited by hand (the
id kept) or an id cut short is refused."""
from typing import Dict, Iterable, List, Optional

import numpy as np

from ._config_keys import KEYS

_POLY = 0xC96C5795D7870F42  # CRC-64/XZ's polynomial 0x42F0E1EBA9EA3693, reflected


def _table() -> List[int]:
    table = []
    for byte in range(256):
        crc = byte
        for _ in range(8):
            crc = (crc >> 1) ^ _POLY if crc & 1 else crc >> 1
        table.append(crc)
    return table


_TABLE = _table()


def crc64_xz(chunks: Iterable[bytes]) -> int:
    """CRC-64/XZ (init and final xor all ones, reflected) of the chunks in order."""
    crc = 0xFFFFFFFFFFFFFFFF
    table = _TABLE
    for chunk in chunks:
        for byte in chunk:
            crc = table[(crc ^ byte) & 0xFF] ^ (crc >> 8)
    return crc ^ 0xFFFFFFFFFFFFFFFF


def setting_keys(ini: str) -> Dict[str, str]:
    """Every "section.key" of an INI text with its value, as the engine
    reads a config (Boost.Program_options: '#' starts a comment, keys and
    values trimmed)."""
    keys: Dict[str, str] = {}
    section = ""
    for line in ini.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("[") and line.endswith("]"):
            section = line[1:-1].strip()
            continue
        if "=" in line:
            key, value = line.split("=", 1)
            keys[(section + "." if section else "") + key.strip()] = value.strip()
    return keys


def _in_effect(ini: str) -> Dict[str, str]:
    keys = setting_keys(ini)
    for name, (default, _, _, _, quiet, _) in KEYS.items():
        if quiet:
            keys.setdefault(name, default)
    return keys


def run_reads_key(key: str, config: Dict[str, str]) -> bool:
    """Whether the run of `config` reads `key` for its numbers (the key
    table's roles; a key the table does not know counts as read unless it
    is an output's or the grains' key)."""
    known = KEYS.get(key)
    if known is None:
        return not key.startswith("output.") and not key.startswith("grains.")
    _, numbers, preparation_only, test_only, _, under = known
    if not numbers:
        return False
    protocol = config.get("run.protocol", "")
    if (protocol == "biaxial" and preparation_only) or (protocol == "prepare" and test_only):
        return False
    if under is not None:
        setting, value = under
        return config.get(setting, KEYS[setting][0]) == value
    return True


def _id(identity: str, radius: np.ndarray, mass: np.ndarray) -> str:
    crc = crc64_xz((identity.encode(), np.ascontiguousarray(radius, dtype="<f8").tobytes(),
                    np.ascontiguousarray(mass, dtype="<f8").tobytes()))
    return "%016x" % crc


def _definition_one_identity(keys: Dict[str, str], with_kernel: bool) -> str:
    def outside(key: str) -> bool:
        return (key.startswith("output.") or key in ("run.threads", "run.max_steps") or
                (key == "numerics.pair_kernel" and not with_kernel))
    return "".join("%s = %s\n" % (k, keys[k]) for k in sorted(keys) if not outside(k))


def ids_named(definition: int, config_ini: str, initial_state: Optional[str], radius: np.ndarray,
              mass: np.ndarray) -> List[str]:
    """The ids the writer of a header may have given: definition 2's one;
    definition 1's, with and without numerics.pair_kernel (a log written
    before that key left the identity)."""
    if definition == 2:
        keys = _in_effect(config_ini)
        identity = "".join("%s = %s\n" % (k, keys[k]) for k in sorted(keys) if run_reads_key(k, keys))
        return [_id("run id 2\n" + identity + "initial state = %s\n" % (initial_state or ""), radius, mass)]
    if definition == 1:
        keys = setting_keys(config_ini)
        return [_id(_definition_one_identity(keys, with_kernel), radius, mass) for with_kernel in (False, True)]
    raise ValueError("run id definition %r is not one this reader knows (1 or 2)" % (definition,))

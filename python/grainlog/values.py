"""Text values of the programs' INI files (configs, outcomes, analysis
settings) as Python numbers where they are numbers."""
import configparser
import re
from typing import Any, Dict, Union

Value = Union[int, float, bool, str]


def typed(text: str) -> Value:
    """An INI value as int, float or bool where it reads as one, else the text.

    >>> typed("1e-06"), typed("2500"), typed("true"), typed("radius")
    (1e-06, 2500, True, 'radius')
    """
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def ini_values(text: str, prefix_sections: bool = True) -> Dict[str, Value]:
    """Every key of an INI text, typed: ``{"section.key": value}`` (or
    ``{"key": value}`` with ``prefix_sections=False``)."""
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str  # keys as written
    parser.read_string(text)
    out: Dict[str, Value] = {}
    for section in parser.sections():
        for key, value in parser[section].items():
            out["%s.%s" % (section, key) if prefix_sections else key] = typed(value)
    return out


def reference_defaults(reference: str) -> Dict[str, Value]:
    """The default of every key the engine's help text (the header's
    ``config_reference``) lists, typed: its ``--section.key arg (=value)``
    lines. What a log's config leaves out (a key written only away from its
    default) is at this default."""
    out: Dict[str, Value] = {}
    for match in re.finditer(r"^\s*--([a-z_0-9]+\.[a-z_0-9]+) arg \(=(.*?)\)(?:\s|$)", reference, re.MULTILINE):
        text = match.group(2)
        out[match.group(1)] = "" if text == '""' else typed(text)
    return out


def scalar(value: Any) -> Any:
    """An HDF5 attribute as Python gives it plainly: text as str, a
    one-element array as its Python number, other arrays as they are."""
    if isinstance(value, bytes):
        return value.decode()
    shape = getattr(value, "shape", None)
    if shape is not None and getattr(value, "size", 0) == 1:
        return value.reshape(-1)[0].item()
    if hasattr(value, "item") and shape == ():
        return value.item()
    return value

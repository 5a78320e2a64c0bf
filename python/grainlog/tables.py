"""The CSV tables that ``grainlog-reanalyze`` writes (docs/reanalysis.md):
multi-scale curves (``multiscale --out``), crossover scales (``--crossover``),
the collapse's points and fits, chi4's tables, as pandas DataFrames (or
numpy structured arrays where pandas is not installed)."""
import csv
import os
from typing import Any, Dict, List

import numpy as np

from .errors import FormatError, NoSuchRunError


def read_rows(path: str) -> List[Dict[str, str]]:
    """A CSV table's rows as dicts of text, by column name (no pandas needed)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text: Any) -> float:
    """A table cell as a float; NaN for an empty or non-numeric cell."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def read_table(path: str, as_dataframe: bool = True) -> Any:
    """A CSV table with a header row: a DataFrame, or a numpy structured
    array with ``as_dataframe=False`` (numbers as numbers, text as str)."""
    if not os.path.exists(path):
        raise NoSuchRunError("%s: no such file" % path)
    with open(path, newline="") as f:
        header = f.readline()
    if "," not in header and not header.strip():
        raise FormatError("%s: not a CSV table with a header row" % path, path)
    if as_dataframe:
        try:
            import pandas
        except ImportError:
            as_dataframe = False
        else:
            return pandas.read_csv(path)
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")


def read_multiscale(path: str, as_dataframe: bool = True) -> Any:
    """The curves <x^q>(L) of ``grainlog-reanalyze multiscale --out FILE`` (W, L in Dmax)."""
    return read_table(path, as_dataframe)


def read_crossovers(path: str, as_dataframe: bool = True) -> Any:
    """The crossover scales l* (Dmax) of ``multiscale --crossover FILE``, with their bounds."""
    return read_table(path, as_dataframe)


def read_collapse(folder: str, as_dataframe: bool = True) -> Any:
    """``(points, fit)`` of a ``grainlog-reanalyze collapse --out DIR`` folder."""
    return (read_table(os.path.join(folder, "collapse_points.csv"), as_dataframe),
            read_table(os.path.join(folder, "collapse_fit.csv"), as_dataframe))


def read_chi4(folder: str, as_dataframe: bool = True) -> Any:
    """``(pooled, by_delta, summary)`` of a ``grainlog-reanalyze chi4 --out DIR`` folder (one size)."""
    return tuple(read_table(os.path.join(folder, name), as_dataframe)
                 for name in ("chi4.csv", "chi4_by_delta.csv", "chi4_summary.csv"))

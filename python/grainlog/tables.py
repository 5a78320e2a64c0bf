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


def _column(cells: List[str]) -> np.ndarray:
    """A column's cells typed as pandas types them: int64 where every cell
    is an integer, float64 where every non-empty cell is a number (an empty
    one NaN), text otherwise; never a made-up value for an empty cell."""
    filled = [c for c in cells if c != ""]
    if filled and len(filled) == len(cells):
        try:
            return np.array([int(c) for c in cells], dtype=np.int64)
        except ValueError:
            pass
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=str)


def _structured(path: str, rows: List[List[str]], names: List[str]) -> np.ndarray:
    columns = []
    for k, name in enumerate(names):
        if any(len(r) != len(names) for r in rows):
            raise FormatError("%s: a row without %d cells (the header's)" % (path, len(names)), path)
        columns.append(_column([r[k] for r in rows]))
    table = np.zeros(len(rows), dtype=[(n, c.dtype) for n, c in zip(names, columns)])
    for name, column in zip(names, columns):
        table[name] = column
    return table


def read_table(path: "str | os.PathLike[str]", as_dataframe: bool = True) -> Any:
    """A CSV table with a header row: a DataFrame, or a numpy structured
    array with ``as_dataframe=False`` or without pandas, typed alike
    (integers as int64, numbers as float64 with NaN for an empty cell, text
    as str). A file that is not such a table (binary, XML, no header)
    raises FormatError naming it."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("read_table: a path (str or os.PathLike), not %r" % (path,))
    path = os.fspath(path)
    if not os.path.exists(path):
        raise NoSuchRunError("%s: no such file" % path, path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except UnicodeDecodeError:
        raise FormatError("%s: not a CSV table (not text: an HDF5 file or other binary?)" % path, path) from None
    if not rows or not rows[0] or rows[0][0].lstrip().startswith("<") or len(rows[0]) < 2:
        raise FormatError("%s: not a CSV table with a header row (an XML or other text file?)" % path, path)
    if as_dataframe:
        try:
            import pandas
        except ImportError:
            as_dataframe = False
        else:
            return pandas.read_csv(path)
    return _structured(path, rows[1:], rows[0])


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
    """``(pooled, by_delta, summary)`` of a ``grainlog-reanalyze chi4 --out DIR`` folder (one size).
    ``by_delta``'s ``delta`` is text: each Delta's rows, then ``mean``, the
    rows of their mean (docs/reanalysis.md, "chi4")."""
    return tuple(read_table(os.path.join(folder, name), as_dataframe)
                 for name in ("chi4.csv", "chi4_by_delta.csv", "chi4_summary.csv"))

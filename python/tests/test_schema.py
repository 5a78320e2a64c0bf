"""The macro series' columns are declared once, in C++
(log_format/include/grainlog/log_format/macro_columns.h): the package's
dtype and FORMAT.md's description of the stream follow that order."""
import os
import re

from conftest import source_dir
from grainlog import macro


def test_the_dtype_has_the_columns_of_the_engines_macro_csv(log_dir):
    with open(os.path.join(log_dir, "macro.csv")) as f:
        header = f.readline().strip().split(",")
    assert list(macro.DTYPE.names) == header


def test_the_declaration_and_format_md_list_the_float64_columns_in_stream_order():
    declared = open(os.path.join(source_dir(), "log_format/include/grainlog/log_format/macro_columns.h")).read()
    reals = re.findall(r'\{"(\w+)", &MacroRecord::\w+, nullptr', declared)
    assert tuple(reals) == macro.FLOAT_COLUMNS
    described = open(os.path.join(source_dir(), "log_format/FORMAT.md")).read()
    sentence = re.search(r"then for each of ([\w\s,]+): n uint64", described).group(1)
    assert tuple(re.findall(r"\w+", sentence)) == macro.FLOAT_COLUMNS

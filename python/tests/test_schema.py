"""The macro series' columns are declared once, in C++
(vocabulary/include/grainlog/vocabulary/macro_row.h): the package's dtype
and FORMAT.md's description of the stream follow that order."""
import os
import re

from conftest import source_dir
from grainlog import macro


def test_the_dtype_has_the_columns_of_the_engines_macro_csv(log_dir):
    with open(os.path.join(log_dir, "macro.csv")) as f:
        header = f.readline().strip().split(",")
    assert list(macro.DTYPE.names) == header


def test_the_declaration_and_format_md_list_the_float64_columns_in_stream_order():
    declared = open(os.path.join(source_dir(), "vocabulary/include/grainlog/vocabulary/macro_row.h")).read()
    columns = re.findall(r'\{"(\w+)", (&MacroRow::\w+|nullptr), (&MacroRow::\w+|nullptr)', declared)
    assert len(columns) == 15
    assert tuple((name, "f8" if real != "nullptr" else "i8") for name, real, _ in columns) == macro.COLUMNS
    reals = re.findall(r'\{"(\w+)", &MacroRow::\w+, nullptr', declared)
    assert tuple(reals) == macro.FLOAT_COLUMNS
    described = open(os.path.join(source_dir(), "log_format/FORMAT.md")).read()
    sentence = re.search(r"then for each of ([\w\s,]+): n uint64", described).group(1)
    assert tuple(re.findall(r"\w+", sentence)) == macro.FLOAT_COLUMNS


def test_format_md_lists_the_summarys_declared_datasets():
    """log_format/include/grainlog/log_format/summary_datasets.h declares the
    run summary's datasets (the C++ suite holds a written file to it);
    FORMAT.md's table lists the same paths and types."""
    declared = open(os.path.join(source_dir(), "log_format/include/grainlog/log_format/summary_datasets.h")).read()
    paths = re.findall(r'\{"([\w/]+)", "(\w+)"\}', declared)
    assert len(paths) >= 12
    described = open(os.path.join(source_dir(), "log_format/FORMAT.md")).read()
    summary = described[described.index("## Run summary"):]
    rows = re.findall(r"^\| `/([\w/]+)` \| (\w+) \|", summary, re.M)
    assert rows == paths


def test_the_summary_reader_reads_every_declared_dataset(log_dir, reanalyze, tmp_path):
    """Each declared dataset is opened by grainlog.open_summary."""
    import subprocess
    import h5py
    from grainlog import summary as summary_module
    out = str(tmp_path / "s.h5")
    subprocess.run([reanalyze, "summarize", log_dir, "--out", out], check=True, capture_output=True)
    declared = re.findall(r'\{"([\w/]+)", "\w+"\}', open(os.path.join(
        source_dir(), "log_format/include/grainlog/log_format/summary_datasets.h")).read())
    opened = set()
    original = h5py.Group.__getitem__

    def spy(group, name):
        item = original(group, name)
        if isinstance(item, h5py.Dataset):
            opened.add(item.name.lstrip("/"))
        return item

    h5py.Group.__getitem__ = spy
    try:
        summary_module.RunSummary(out)
    finally:
        h5py.Group.__getitem__ = original
    assert set(declared) <= opened, "not read: %s" % sorted(set(declared) - opened)


def test_the_event_columns_are_the_declared_fields():
    declared = open(os.path.join(source_dir(), "log_format/include/grainlog/log_format/records.h")).read()
    fields = re.search(r"kSlipEventFields\{\{([^}]*)\}\}", declared).group(1)
    from grainlog import events
    assert tuple(re.findall(r'"(\w+)"', fields)) == events.COLUMNS == tuple(events.empty())

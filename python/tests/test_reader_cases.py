"""What the reader says where the C++ tools say it: a killed run's reads
warn, a lookup by strain says how near it is, any state file reads, the
tables and summaries come typed, and every wrong argument is named."""
import os
import warnings

import numpy as np
import pytest

import grainlog
from conftest import source_dir

# A summary of a clean build, format 1.2 (results/README.md).
SUMMARY = os.path.join("results", "fast_prepare", "n2500", "seed_0001.h5")
# Format 1.0: before slid_to_end and count-to.
OLD_SUMMARY = os.path.join("results", "small", "n2500", "seed_0001.h5")


def killed_copy(log_dir, copy_of, cut_inside_block):
    """A copy of the finished log as a kill leaves it: no result.ini, its
    stream cut a few bytes into its middle block or at that block's start."""
    killed = copy_of(log_dir, "killed")
    os.remove(os.path.join(killed, "result.ini"))
    middle = list(grainlog.open_log(killed).stream.blocks())[20]
    with open(os.path.join(killed, "stream.glog"), "r+b") as f:
        f.truncate(middle.offset + (7 if cut_inside_block else 0))
    return killed, middle


@pytest.mark.parametrize("cut_inside_block", [True, False])
def test_a_killed_runs_reads_warn_that_it_has_no_outcome(log_dir, copy_of, cut_inside_block):
    killed, middle = killed_copy(log_dir, copy_of, cut_inside_block)
    log = grainlog.open_log(killed)
    said = "stops mid-block at byte %d" % middle.offset if cut_inside_block else "ends at a whole block"
    with pytest.warns(grainlog.UnfinishedRunWarning, match="a run without an outcome .no result.ini.*" + said):
        events = log.events()
    with pytest.warns(grainlog.UnfinishedRunWarning):
        log.macro()
    assert events["step"].max() <= middle.first_step
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a range that ends before the cut reads without a word
        before = log.events(to_step=middle.first_step - 1)
    assert len(before["step"]) > 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        grainlog.open_log(log_dir).events()  # a finished run says nothing


def test_a_lookup_by_strain_says_how_near_it_is(log_dir):
    log = grainlog.open_log(log_dir)
    middle = log.snapshots[len(log.snapshots) // 2]
    assert middle.eps1 is not None and middle.phase == "biaxial"
    assert middle.time == pytest.approx(middle.step * log.header["dt"])
    far = middle.eps1 + 0.5
    nearest = log.snapshots.nearest_eps1(far)
    assert abs(nearest.eps1 - far) > 0.4  # no snapshot is that far on: the answer says so
    with pytest.raises(KeyError, match="farther than the tolerance"):
        log.snapshots.nearest_eps1(far, tolerance=1e-3)
    assert log.snapshots.nearest_eps1(middle.eps1, tolerance=1e-12) is middle


def test_any_state_file_reads_as_a_snapshot(log_dir):
    final = grainlog.Snapshot(os.path.join(log_dir, "final.h5"))
    log = grainlog.open_log(log_dir)
    assert final.step == log.outcome["final_step"] and final.phase == "biaxial" and final.eps1 is None
    assert final.read()["step"] == final.step
    prepared = grainlog.Snapshot(os.path.join(os.path.dirname(log_dir), "packing", "prepared.h5"))
    assert prepared.phase == "prepare" and prepared.read()["position"].shape == (150, 2)
    with pytest.raises(grainlog.FormatError, match="not a grainlog state file"):
        grainlog.Snapshot(os.path.join(log_dir, "header.h5"))


def test_the_freud_recipe_centres_in_two_and_three_dimensions(log_dir):
    snap = grainlog.open_log(log_dir).snapshots[-1]
    for dims in (2, 3):
        state = snap.read(dims=dims)
        centred = state["position"] - state["centre"]
        assert centred.shape == (150, dims)
        assert (np.abs(centred[:, :2]) <= state["cell"] / 2).all()


def test_tables_come_typed_without_pandas_and_other_files_are_named(tmp_path, log_dir):
    table = tmp_path / "t.csv"
    table.write_text("fit,n_sizes,value\nstress,3,1.5\nstrain,,nan\n")
    plain = grainlog.read_table(str(table), as_dataframe=False)
    assert plain["n_sizes"].dtype == np.float64 and np.isnan(plain["n_sizes"][1]) and plain["n_sizes"][0] == 3
    assert plain["fit"].tolist() == ["stress", "strain"] and plain["value"][0] == 1.5
    whole = tmp_path / "w.csv"
    whole.write_text("n,x\n1,2\n3,4\n")
    assert grainlog.read_table(whole, as_dataframe=False)["n"].dtype == np.int64  # a PathLike too
    with pytest.raises(grainlog.FormatError, match="header.h5: not a CSV table .not text"):
        grainlog.read_table(os.path.join(log_dir, "header.h5"))
    pvd = tmp_path / "grains.pvd"
    pvd.write_text('<?xml version="1.0"?>\n<VTKFile type="Collection">\n')
    with pytest.raises(grainlog.FormatError, match="grains.pvd: not a CSV table with a header row"):
        grainlog.read_table(str(pvd))


def test_wrong_arguments_are_named(tmp_path):
    missing = str(tmp_path / "nowhere")
    with pytest.raises(grainlog.NoSuchRunError) as e:
        grainlog.open_log(missing)
    assert e.value.errno == 2 and e.value.filename == missing and e.value.path == missing
    assert str(e.value) == missing + ": no such file or directory"
    for call in (grainlog.open_log, grainlog.read_table):
        with pytest.raises(TypeError, match="a path .str or os.PathLike., not None"):
            call(None)


def test_summary_fields_are_typed_and_a_field_its_format_lacks_is_named():
    s = grainlog.open_summary(os.path.join(source_dir(), SUMMARY))
    assert s.critical_point is True and s.critical_point_reason == ""
    assert s.options["q"] == (1, 2) and s.options_text["q"] == "1,2"
    assert s.options["chi4-windows"][:3] == (1e-7, 2e-7, 5e-7)
    assert s.options["deltas"][0] == 0.42 and s.options["count-to"] == "tau_c"
    windows = len(s.options["chi4-windows"])
    assert s.overlaps["slid"].shape[1] == 3 * windows
    old = grainlog.open_summary(os.path.join(source_dir(), OLD_SUMMARY))
    with pytest.raises(KeyError, match=r"summary format 1.0 has no overlaps\['slid_to_end'\] .written from format 1.1"):
        old.overlaps["slid_to_end"]


def test_a_missing_client_fails_its_test_naming_the_package():
    from conftest import client
    with pytest.raises(pytest.fail.Exception, match="no_such_client is not installed: scripts/setup.sh installs it "
                                                     r"\(Debian's python3-no-such-client\)"):
        client("no_such_client", "python3-no-such-client")


def _cases():
    import csv
    path = os.path.join(source_dir(), "tests", "reader_cases", "cases.csv")
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(rows))


def _damaged(log_dir, copy_of, case):
    """A copy of the finished log with the case's damage at its 21st block."""
    import struct
    import zlib
    from grainlog.stream import BLOCK_HEADER
    copy = copy_of(log_dir, case["name"])
    if case["finished"] == "no":
        os.remove(os.path.join(copy, "result.ini"))
    stream = os.path.join(copy, "stream.glog")
    blocks = list(grainlog.stream.Stream(stream).blocks(decode=False))
    target, before = blocks[20], blocks[19]
    data = bytearray(open(stream, "rb").read())
    if case["damage"] == "cut_inside":
        data = data[:target.offset + 7]
    elif case["damage"] == "cut_at":
        data = data[:target.offset]
    elif case["damage"] == "flip_payload":
        data[target.offset + BLOCK_HEADER.size + 3] ^= 0xFF
    elif case["damage"] == "retag":
        fields = list(BLOCK_HEADER.unpack_from(data, target.offset))
        fields[10] ^= 1 << 40
        header = bytearray(BLOCK_HEADER.pack(*fields))
        header[-4:] = struct.pack("<I", zlib.crc32(bytes(header[:-4])))
        data[target.offset:target.offset + BLOCK_HEADER.size] = header
    else:
        raise AssertionError("cases.csv: no damage %r" % case["damage"])
    open(stream, "wb").write(bytes(data))
    return copy, before.last_step


def _cpp(reanalyze, log, to_step=None):
    """grainlog-reanalyze events: (outcome, message, event count)."""
    import subprocess
    args = [reanalyze, "events", log] + (["--to-step", str(to_step)] if to_step is not None else [])
    done = subprocess.run(args, capture_output=True, text=True)
    outcome = "refused" if done.returncode == 1 else "noted" if "note:" in done.stderr else "read"
    assert done.returncode in (0, 1), done.stderr
    return outcome, done.stderr, len(done.stdout.splitlines()) - 1


def _python(log, to_step=None):
    """grainlog's events(): (outcome, message, event count)."""
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        try:
            events = grainlog.open_log(log).events(to_step=to_step)
        except grainlog.FormatError as e:
            return "refused", str(e), None
    noted = [w for w in said if issubclass(w.category, grainlog.UnfinishedRunWarning)]
    return ("noted" if noted else "read"), " ".join(str(w.message) for w in noted), len(events["step"])


@pytest.mark.parametrize("case", _cases(), ids=lambda c: c["name"])
def test_both_readers_treat_each_damaged_or_unfinished_log_alike(log_dir, copy_of, reanalyze, case):
    log, range_end = _damaged(log_dir, copy_of, case)
    for to_step, expected in ((None, case["whole"]), (range_end, case["range"])):
        cpp, python = _cpp(reanalyze, log, to_step), _python(log, to_step)
        assert (cpp[0], python[0]) == (expected, expected), (to_step, cpp[1], python[1])
        if expected != "refused":
            assert cpp[2] == python[2], "the readers read different event counts (to_step %s)" % to_step
        if to_step is None and case["message"]:
            assert case["message"] in cpp[1] and case["message"] in python[1], (cpp[1], python[1])

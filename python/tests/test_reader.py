"""The reader against the C++ tools on a real log, value for value: the
events and the macro series equal `grainlog-reanalyze events` and `macro`
(forces to float32's last bit: the CSV's 9 digits round-trip float32), a
step range is the full read's slice, a snapshot equals `export --format
csv`, and a summary holds the log's biaxial series."""
import io
import os

import numpy as np

import grainlog
from conftest import run


def table(text):
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True, dtype=None, encoding=None)


def test_events_are_the_cpp_tools_value_for_value(log_dir, reanalyze):
    with grainlog.open_log(log_dir) as log:
        ev = log.events()
        assert log.stream_end.state == "complete"
    ref = table(run(reanalyze, "events", log_dir))
    assert len(ref) > 100
    assert len(ev["step"]) == len(ref)
    for column in ("step", "i", "j"):
        np.testing.assert_array_equal(ev[column], ref[column], err_msg=column)
    for column in ("fn", "ft"):
        np.testing.assert_array_equal(ev[column], ref[column].astype(np.float32), err_msg=column)


def test_a_step_range_is_the_full_reads_slice(log_dir):
    log = grainlog.open_log(log_dir)
    ev = log.events()
    lo, hi = int(np.percentile(ev["step"], 30)), int(np.percentile(ev["step"], 60))
    part = log.events(from_step=lo, to_step=hi)
    keep = (ev["step"] >= lo) & (ev["step"] <= hi)
    assert keep.sum() > 10
    for column in ev:
        np.testing.assert_array_equal(part[column], ev[column][keep], err_msg=column)


def test_the_macro_series_is_the_cpp_tools(log_dir, reanalyze):
    log = grainlog.open_log(log_dir)
    macro = log.macro()
    ref = table(run(reanalyze, "macro", log_dir))
    assert len(macro) == len(ref)
    for column in ref.dtype.names:
        if column == "phase":
            assert list(macro[column]) == list(ref[column])
        elif column in ("step", "contacts"):
            np.testing.assert_array_equal(macro[column], ref[column], err_msg=column)
        else:
            # The CSV prints 10 significant digits, 6 for some columns.
            np.testing.assert_allclose(macro[column], ref[column], rtol=5e-6, atol=1e-300, err_msg=column)


def test_a_snapshot_is_the_exported_one(log_dir, reanalyze, tmp_path):
    log = grainlog.open_log(log_dir)
    snapshot = log.snapshots[len(log.snapshots) // 2]
    state = snapshot.read()
    out = str(tmp_path / "export")
    run(reanalyze, "export", log_dir, "--snapshots", "%d:%d" % (snapshot.step, snapshot.step), "--format", "csv",
        "--out", out)
    grains = table(open(os.path.join(out, "grains_%012d.csv" % snapshot.step)).read())
    np.testing.assert_array_equal(state["id"], grains["id"])
    np.testing.assert_allclose(state["position"][:, 0], grains["x"], rtol=1e-15)
    np.testing.assert_allclose(state["unwrapped"][:, 1], grains["y_unwrapped"], rtol=1e-15)
    np.testing.assert_allclose(state["velocity"][:, 0], grains["vx"], rtol=1e-14, atol=1e-300)
    np.testing.assert_allclose(state["fluctuating_velocity"][:, 1], grains["uy"], rtol=1e-15, atol=1e-300)
    np.testing.assert_allclose(state["spin"], grains["spin"], rtol=1e-15, atol=1e-300)
    # The net contact force on each grain: the contacts' pairs cancel in the sum.
    force = state["force"]
    assert force.shape == (len(state["id"]), 2) and np.abs(force).sum() > 0
    assert np.abs(force.sum(axis=0)).max() < 1e-9 * np.abs(force).sum()
    assert state["torque"].shape == (len(state["id"]),)
    assert state["step"] == snapshot.step
    assert (state["contacts"]["i"] < state["contacts"]["j"]).all()


def test_a_summary_holds_the_logs_biaxial_series_and_its_slip_events_per_row(log_dir, reanalyze, tmp_path):
    path = str(tmp_path / "run.summary.h5")
    run(reanalyze, "summarize", log_dir, "--out", path)
    s = grainlog.open_summary(path)
    log = grainlog.open_log(log_dir)
    m = log.macro()
    b = m[m["phase"] == "biaxial"]
    for name in b.dtype.names:
        np.testing.assert_array_equal(s.macro[name], b[name], err_msg=name)
    assert s.outcome == log.outcome
    steps = log.events()["step"]
    rows = np.searchsorted(b["step"], steps, side="left")  # the first row at or after each onset
    np.testing.assert_array_equal(s.slip_events, np.bincount(rows[rows < len(b)], minlength=len(b)))
    assert s.slip_events.sum() > 100
    # Every dataset of the summary (log_format/FORMAT.md, "Run summary").
    assert s.format_version >= (1, 1)
    assert set(s.overlaps) >= {"step", "contacts", "slid", "slid_by_tau_c", "slid_to_end", "tau_c", "skipped"}
    assert s.overlaps["slid_to_end"].shape == s.overlaps["slid_by_tau_c"].shape
    assert (s.overlaps["slid_to_end"] >= s.overlaps["slid_by_tau_c"]).all()
    assert set(s.crossovers) >= {"study", "state", "delta", "xi", "size", "l_star", "l_star_null", "decay_exponent",
                                 "bound", "bound_null", "done", "skipped"}
    assert set(s.decays) == {"state", "delta", "q", "exponent"}
    assert s.options["count-to"] == "tau_c" and isinstance(s.options["quasi-static-I"], float)
    assert isinstance(s.grains, int) and s.grains == 150


def test_a_state_file_of_format_1_is_still_read(log_dir, reanalyze, copy_of):
    """State format 2.0 renamed /grains/velocity (format 1.x) to
    /grains/fluctuating_velocity; a 1.x file reads the same, here and in the
    C++ tools."""
    import h5py
    old = copy_of(log_dir, "format1")
    snapshot = grainlog.open_log(old).snapshots[-1]
    with h5py.File(snapshot.path, "r+") as f:
        assert tuple(f.attrs["format_version"])[0] == 2
        f["grains"].move("fluctuating_velocity", "velocity")
        f.attrs["format_version"] = np.array([1, 1], dtype=np.int32)
    new_state = grainlog.open_log(log_dir).snapshots[-1].read()
    old_state = snapshot.read()
    np.testing.assert_array_equal(old_state["fluctuating_velocity"], new_state["fluctuating_velocity"])
    tables = []
    for directory in (log_dir, old):
        out = os.path.join(old, "..", "csv_" + os.path.basename(directory))
        run(reanalyze, "export", directory, "--snapshots", "%d:%d" % (snapshot.step, snapshot.step), "--format", "csv",
            "--out", out)
        tables.append(open(os.path.join(out, "grains_%012d.csv" % snapshot.step)).read())
    assert tables[0] == tables[1]

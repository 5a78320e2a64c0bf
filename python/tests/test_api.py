"""The API a numpy, pandas, MDAnalysis or freud user expects: typed
configs and outcomes, Python scalars, int64 ids, DataFrames, a context
manager, snapshots looked up by index, step and eps1 with their forces,
time, N x 3 positions and a freud box, readers of the analysis tables,
distinct errors, a version, and no builtin shadowed."""
import builtins
import os
import subprocess
import sys

import numpy as np
import pytest

import grainlog
from conftest import client, run
from grainlog.values import reference_defaults


def test_the_version_is_the_programs(log_dir):
    with grainlog.open_log(log_dir) as log:
        assert log.header["program_version"].startswith("grainlog %s-" % grainlog.__version__)


def test_the_version_prints_from_any_directory(tmp_path):
    done = subprocess.run([sys.executable, "-c", "import grainlog; print(grainlog.__version__)"], cwd=str(tmp_path),
                          capture_output=True, text=True, env={k: v for k, v in os.environ.items()})
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == grainlog.__version__


def test_config_outcome_and_header_are_typed(log_dir):
    log = grainlog.open_log(log_dir)
    assert log.config["biaxial.dsigma1"] == 2e-5
    assert log.config["grains.count"] == 150 and isinstance(log.config["grains.count"], int)
    assert log.config["run.protocol"] == "biaxial"
    # Written only away from its default: read back as the default the header's reference gives.
    assert "cell_motion" not in log.header["config"]
    assert log.config["contact.cell_motion"] == "included"
    assert isinstance(log.header["dt"], float) and log.header["dt"] > 0
    assert isinstance(log.header["seed"], int)
    outcome = log.outcome
    assert outcome["stop_reason"] == "biaxial.stop_tau"
    assert isinstance(outcome["final_step"], int) and isinstance(outcome["final_tau"], float)


def test_the_help_texts_defaults_are_read_typed():
    help_text = ("  --grains.count arg (=10000)           number of disks N\n"
                 "  --grains.from_file arg (=\"\")          start from this packing\n"
                 "  --prepare.stress_tolerance arg (=0.0001)\n"
                 "                                        equilibrium: below this\n")
    assert reference_defaults(help_text) == {"grains.count": 10000, "grains.from_file": "",
                                             "prepare.stress_tolerance": 1e-4}


def test_ids_are_int64_and_events_come_as_a_dataframe(log_dir):
    pandas = client("pandas", "python3-pandas")
    log = grainlog.open_log(log_dir)
    ev = log.events()
    assert ev["i"].dtype == np.int64 and ev["j"].dtype == np.int64
    assert (ev["i"] - ev["j"] < 0).all()  # differences never wrap
    df = log.events(as_dataframe=True)
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == ["step", "i", "j", "fn", "ft"]
    assert len(df) == len(ev["step"])
    assert isinstance(log.macro(as_dataframe=True), pandas.DataFrame)


def test_snapshots_are_a_list_looked_up_by_step_and_eps1(log_dir):
    with grainlog.open_log(log_dir) as log:
        snaps = log.snapshots
        assert len(snaps) > 3
        assert [s.step for s in snaps] == sorted(s.step for s in snaps)
        middle = snaps[len(snaps) // 2]
        assert snaps.at_step(middle.step) is middle
        with pytest.raises(KeyError):
            snaps.at_step(middle.step + 1)
        assert snaps.nearest_step(middle.step + 1) is middle
        m = log.macro()
        b = m[m["phase"] == "biaxial"]
        eps1 = float(np.interp(middle.step, b["step"], b["eps1"]))
        assert snaps.nearest_eps1(eps1) is middle
        assert len(snaps.refresh()) == len(snaps)


def test_a_state_has_time_forces_and_a_freud_box(log_dir):
    log = grainlog.open_log(log_dir)
    snap = log.snapshots[-1]
    state = snap.read()
    assert state["time"] == pytest.approx(snap.step * log.header["dt"])
    assert state["force"].shape == (150, 2) and state["torque"].shape == (150,)
    flat = snap.read(dims=3)
    assert flat["position"].shape == (150, 3) and (flat["position"][:, 2] == 0).all()
    np.testing.assert_array_equal(flat["position"][:, :2], state["position"])
    assert flat["force"].shape == (150, 3)
    box = state["box"]
    assert box == {"Lx": state["cell"][0], "Ly": state["cell"][1], "xy": 0.0, "is2D": True}
    assert ((state["position"] >= 0) & (state["position"] < state["cell"])).all()
    with pytest.raises(ValueError):
        snap.read(dims=4)


def test_the_analysis_tables_come_as_dataframes(log_dir, reanalyze, tmp_path):
    pandas = client("pandas", "python3-pandas")
    curves, crossovers = str(tmp_path / "tau.csv"), str(tmp_path / "lstar.csv")
    run(reanalyze, "multiscale", log_dir, "--field", "stress-rate", "--states", "delta:0.2", "--windows", "1T",
        "--out", curves, "--crossover", crossovers)
    c = grainlog.read_multiscale(curves)
    assert isinstance(c, pandas.DataFrame) and len(c) > 3 and "L" in c.columns
    x = grainlog.read_crossovers(crossovers)
    assert isinstance(x, pandas.DataFrame) and len(x) >= 1
    plain = grainlog.read_table(curves, as_dataframe=False)
    assert len(plain) == len(c)


def test_each_wrong_path_has_its_own_error(log_dir, reanalyze, tmp_path):
    with pytest.raises(grainlog.NoSuchRunError):
        grainlog.open_log(str(tmp_path / "nowhere"))
    assert issubclass(grainlog.NoSuchRunError, FileNotFoundError)
    summary = str(tmp_path / "s.h5")
    run(reanalyze, "summarize", log_dir, "--out", summary)
    with pytest.raises(grainlog.NotALogError, match="a run summary, not a log .use grainlog.open_summary"):
        grainlog.open_log(summary)
    with pytest.raises(grainlog.NotALogError, match="a folder, not a run summary"):
        grainlog.open_summary(log_dir)
    starting = tmp_path / "starting"
    starting.mkdir()
    (starting / "run.ini").write_text("[grains]\ncount = 10\n")
    with pytest.raises(grainlog.RunStartingError):
        grainlog.open_log(str(starting))
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(grainlog.NotALogError, match="no header.h5"):
        grainlog.open_log(str(empty))
    garbage = tmp_path / "garbage"
    shutil_copy = __import__("shutil").copytree
    shutil_copy(log_dir, str(garbage))
    (garbage / "header.h5").write_bytes(b"not hdf5 at all")
    with pytest.raises(grainlog.FormatError, match="header.h5"):
        grainlog.open_log(str(garbage))


def test_a_star_import_shadows_no_builtin():
    namespace = {}
    exec("from grainlog import *", namespace)
    shadowed = [name for name in namespace if name != "__builtins__" and hasattr(builtins, name)]
    assert shadowed == []
    assert "open" not in namespace

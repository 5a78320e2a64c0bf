"""What the package's tests share: the programs they check the reader
against, and the short logs those programs make once per session.

The programs are found through GRAINLOG_SIM and GRAINLOG_REANALYZE (as ctest
sets them), else on PATH, else in the build/ folder of the source tree
these tests sit in (GRAINLOG_SOURCE_DIR names that tree where the tests were
copied elsewhere). A test that finds no program fails, saying where it
looked."""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))


def source_dir():
    """The repository the tests belong to (docs/python.md, the examples)."""
    candidates = [os.environ.get("GRAINLOG_SOURCE_DIR", ""), os.path.join(HERE, "..", "..")]
    for c in candidates:
        if c and os.path.exists(os.path.join(c, "docs", "python.md")):
            return os.path.abspath(c)
    raise AssertionError("no grainlog source tree: set GRAINLOG_SOURCE_DIR (looked in %s)" % candidates)


def program(variable, name, build_path):
    """A program by environment variable, PATH or the source tree's build folder."""
    looked = []
    for candidate in (os.environ.get(variable), shutil.which(name)):
        if candidate:
            looked.append(candidate)
            if os.access(candidate, os.X_OK):
                return candidate
    try:
        built = os.path.join(source_dir(), "build", build_path)
        looked.append(built)
        if os.access(built, os.X_OK):
            return built
    except AssertionError:
        pass
    raise AssertionError("%s not found (set %s; looked at %s)" % (name, variable, looked or "nothing"))


@pytest.fixture(scope="session")
def sim():
    return program("GRAINLOG_SIM", "grainlog-sim", os.path.join("bin", "grainlog-sim"))


@pytest.fixture(scope="session")
def reanalyze():
    return program("GRAINLOG_REANALYZE", "grainlog-reanalyze", os.path.join("bin", "grainlog-reanalyze"))


def client(module, package):
    """A client module the tests check the reader with (pandas, MDAnalysis,
    vtk), imported when a test needs it: a missing one fails that test,
    naming the Debian package scripts/setup.sh installs."""
    import importlib
    import warnings
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return importlib.import_module(module)
    except ImportError:
        pytest.fail("%s is not installed: scripts/setup.sh installs it (Debian's %s)" % (module, package))


def run(*args, cwd=None):
    """Runs a program; its standard output, or AssertionError with its standard error."""
    done = subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=cwd)
    if done.returncode != 0:
        raise AssertionError("%s failed (%d): %s" % (" ".join(map(str, args)), done.returncode, done.stderr))
    return done.stdout


SHORT = ["--grains.count=150", "--prepare.phi_initial=0.6", "--prepare.inertial_number=0.1", "--output.macro_every=200"]


def short_biaxial_log(sim, directory, dsigma1):
    """Prepares 150 grains in DIRECTORY/packing and loads them to tau = 2.2 at
    `dsigma1` into DIRECTORY/run; returns the run's folder."""
    run(sim, *SHORT, "--run.protocol=prepare", "--output.dir=%s" % os.path.join(directory, "packing"))
    log_dir = os.path.join(directory, "run")
    run(sim, *SHORT, "--run.protocol=biaxial", "--grains.from_file=%s" % os.path.join(directory, "packing", "prepared.h5"),
        "--biaxial.dsigma1=%g" % dsigma1, "--biaxial.stop_tau=2.2", "--output.dir=%s" % log_dir)
    return log_dir


@pytest.fixture(scope="session")
def log_dir(sim, tmp_path_factory):
    """A finished short biaxial test at dsigma1 = 2e-5 (thousands of slip onsets)."""
    return short_biaxial_log(sim, str(tmp_path_factory.mktemp("short")), 2e-5)


@pytest.fixture(scope="session")
def moving_log_dir(sim, tmp_path_factory):
    """Loaded fast enough (1e-4) that the cell moves: total and fluctuating velocities differ."""
    return short_biaxial_log(sim, str(tmp_path_factory.mktemp("moving")), 1e-4)


@pytest.fixture
def copy_of(tmp_path):
    """A fresh copy of a log folder, to damage."""
    def make(directory, name="copy"):
        target = str(tmp_path / name)
        shutil.copytree(directory, target)
        return target
    return make

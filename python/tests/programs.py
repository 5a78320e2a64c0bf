"""What the Python tests share: the programs under test (GRAINLOG_SIM,
GRAINLOG_REANALYZE, as ctest sets them), running them, and the short
biaxial test of 150 grains they read."""
import os
import subprocess

SIM = os.environ.get("GRAINLOG_SIM", "build/engine/grainlog-sim")
REANALYZE = os.environ.get("GRAINLOG_REANALYZE", "build/reanalysis/grainlog-reanalyze")


def run(*args):
    """Runs a program; its standard output, or AssertionError with its standard error."""
    done = subprocess.run(list(args), capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError("%s failed (%d): %s" % (" ".join(args), done.returncode, done.stderr))
    return done.stdout


def short_biaxial_log(directory, dsigma1):
    """Prepares 150 grains in DIRECTORY/packing and loads them to tau = 2.2 at `dsigma1` into
    DIRECTORY/run; returns the run's folder."""
    common = ["--grains.count=150", "--prepare.phi_initial=0.6", "--prepare.inertial_number=0.1",
              "--output.macro_every=200"]
    run(SIM, *common, "--run.protocol=prepare", "--output.dir=" + os.path.join(directory, "packing"))
    log_dir = os.path.join(directory, "run")
    run(SIM, *common, "--run.protocol=biaxial", "--grains.from_file=" + os.path.join(directory, "packing", "prepared.h5"),
        "--biaxial.dsigma1=%g" % dsigma1, "--biaxial.stop_tau=2.2", "--output.dir=" + log_dir)
    return log_dir

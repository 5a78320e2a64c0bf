"""Read grainlog run logs and run summaries from Python (numpy and h5py;
pandas where installed).

    import grainlog
    with grainlog.open_log("runs/quick") as log:
        log.config["biaxial.dsigma1"]          # every config key in effect, typed (1e-06)
        macro = log.macro()                    # numpy structured array: the columns of macro.csv
        ev = log.events(from_step=100_000, as_dataframe=True)   # step, i, j (int64), fn, ft
        state = log.snapshots.nearest_eps1(0.002).read()        # positions, velocities, forces, box
        log.outcome                            # result.ini, typed; None while the run goes on
    s = grainlog.open_summary("results/small/n2500/seed_0001.h5")   # a run summary

The stream (stream.glog, log_format/FORMAT.md) is decoded here from its
specification, every checksum verified; damage raises FormatError with the
file and byte offset, after every sound block before it. Grain ids are
0-based everywhere, as in the C++ tools' tables.
"""
from ._version import __version__
from .errors import (FormatError, GrainlogError, NoSuchRunError, NotALogError, RunStartingError,
                     UnfinishedRunWarning)
from .log import RunLog
from .snapshots import Snapshot, SnapshotList
from .stream import StreamEnd
from .summary import RunSummary
from .tables import read_chi4, read_collapse, read_crossovers, read_multiscale, read_table

__all__ = ["__version__", "open_log", "open_summary", "RunLog", "RunSummary", "Snapshot", "SnapshotList",
           "StreamEnd", "GrainlogError", "FormatError", "NoSuchRunError", "NotALogError", "RunStartingError",
           "UnfinishedRunWarning",
           "read_table", "read_multiscale", "read_crossovers", "read_collapse", "read_chi4"]


def open_log(directory: str) -> RunLog:
    """Opens the run log in `directory` (a run's output.dir).

    Raises NoSuchRunError (no such path), NotALogError (a summary or another
    file, or a folder without a log), RunStartingError (a run that has not
    yet written its header) or FormatError (a damaged header)."""
    return RunLog(directory)


def open_summary(path: str) -> RunSummary:
    """Opens a run summary file (``grainlog-reanalyze summarize``)."""
    return RunSummary(path)

"""The package's exceptions: one base, and one class for each way a path can
fail to be the thing asked for, so that a caller can tell them apart."""
import errno
import os
from typing import Optional, Union


class GrainlogError(Exception):
    """Base of every error the package raises on purpose."""


class FormatError(GrainlogError, ValueError):
    """A file that is not what it should be, or is damaged.

    Attributes
    ----------
    path : str
        The file.
    offset : int or None
        Byte offset of the damage in the file, where one is known.
    last_good_step : int or None
        For a damaged stream: the last step of the last sound block before
        the damage (None if the first block is damaged).
    """

    def __init__(self, message: str, path: str = "", offset: Optional[int] = None,
                 last_good_step: Optional[int] = None):
        super().__init__(message)
        self.path, self.offset, self.last_good_step = path, offset, last_good_step

    def last_step_reaches(self, step: int) -> bool:
        """Whether the sound blocks before the damage cover `step`."""
        return self.last_good_step is not None and step <= self.last_good_step


class NoSuchRunError(GrainlogError, FileNotFoundError):
    """The path does not exist: ``errno`` is ENOENT, ``filename`` and
    ``path`` the path."""

    def __init__(self, message: str, path: Union[str, "os.PathLike[str]", None] = None):
        super().__init__(errno.ENOENT, message, path)
        self.path = path

    def __str__(self) -> str:
        return str(self.strerror)


class UnfinishedRunWarning(UserWarning):
    """A read of a run whose stream ends without an outcome: the run was
    killed (its stream may stop mid-block, at an interrupted write) or is
    still being written. What was read is what the stream holds up to the
    last sound block; the C++ analyses refuse such a run unless told
    ``--allow-unfinished``, and ``grainlog-reanalyze events`` notes it."""


class NotALogError(FormatError):
    """The path exists but is not a run log (a run summary, another file, a
    folder without a header); the message says what it is and what opens it."""


class RunStartingError(GrainlogError):
    """A run folder whose engine has not yet written the log's header: try
    again once the run has started (``grainlog-sim`` writes it first)."""

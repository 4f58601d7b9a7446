"""One base error and its typed children.

Every error raised on bad input names where the bad value came from (file, field, value),
so that a user can fix it without reading the code.
"""

from __future__ import annotations

from typing import Any


class EhubsimError(Exception):
    """Base of every error ehubsim raises on purpose. One that ends a run carries the closed
    ledger's RunResult as ``result`` (set by the runner; None otherwise)."""

    result: Any = None


class InputError(EhubsimError, ValueError):
    """Bad user input: a file, field or value that cannot be used.

    Parameters
    ----------
    message : what is wrong.
    file, field, value : where; each is shown when given.
    """

    def __init__(self, message: str, *, file=None, field=None, value=None):
        self.file = None if file is None else str(file)
        self.field = field
        self.value = value
        where = []
        if self.file is not None:
            where.append(f"file {self.file}")
        if field is not None:
            where.append(f"field {field}")
        if value is not None:
            where.append(f"value {value!r}")
        super().__init__(f"{message} ({', '.join(where)})" if where else message)


class NetworkError(InputError):
    """The SUMO network cannot be used as given (missing file, no projection, ...)."""


class LayoutError(InputError):
    """A hub layout is invalid."""


class ProfileError(InputError):
    """A traveller preference profile is invalid."""


class ODError(InputError):
    """An origin-destination file is invalid as a whole (a bad row is reported per row)."""


class ScenarioError(InputError):
    """A scenario file is invalid."""


class GBFSError(InputError):
    """A GBFS feed cannot be read (a missing or non-JSON file, an unknown version, a field of
    the wrong type)."""


class StudyError(InputError):
    """A study file is invalid."""


class SolverError(EhubsimError, RuntimeError):
    """A solver failed in a way that is not an answer (not 'infeasible', not 'time limit')."""


class SimulationError(EhubsimError, RuntimeError):
    """SUMO stopped or reported an error that ends the run (its ledger was closed first)."""


class OutputError(EhubsimError, OSError):
    """An output file could not be written (disk full, made unwritable): names the file and
    how far the writing got."""

    def __init__(self, message: str, *, file=None):
        self.file = None if file is None else str(file)
        super().__init__(f"{message} (file {self.file})" if file is not None else message)


class RunInterrupted(EhubsimError):
    """The run was stopped by a signal (SIGINT, SIGTERM); its ledger was closed first.

    ``exit_code`` is the shell's 128 + signal number (130 for SIGINT, 143 for SIGTERM)."""

    def __init__(self, signal_name: str, exit_code: int):
        self.signal_name = signal_name
        self.exit_code = exit_code
        super().__init__(f"run interrupted by {signal_name}")

"""One base error and its typed children.

Every error raised on bad input names where the bad value came from (file, field, value),
so that a user can fix it without reading the code.
"""

from __future__ import annotations


class EhubsimError(Exception):
    """Base of every error ehubsim raises on purpose."""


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


class SolverError(EhubsimError, RuntimeError):
    """A solver failed in a way that is not an answer (not 'infeasible', not 'time limit')."""


class SimulationError(EhubsimError, RuntimeError):
    """SUMO stopped or reported an error that ends the run."""

"""Routers: one file per algorithm, one entry point :func:`make_router`.

Every router has ``route(origin, destination, prefs) -> Journey`` and reads the live hub state
and network speeds it was built with; all return the same :class:`~ehubsim.journey.Journey`.
"""

from __future__ import annotations

import enum

from ..hubs import HubState
from ..network import Network
from .exact import ExactRouter
from .milp import MilpRouter
from .reduction import PaperRouter, ReducedMilpRouter


class Algorithm(str, enum.Enum):
    """Routing algorithms. ``exact`` is the default; the others are the study's solvers."""

    EXACT = "exact"
    MILP = "milp"
    MILP_REDUCED = "milp-reduced"
    PAPER = "paper"

    def __str__(self) -> str:
        return self.value


_ROUTERS = {Algorithm.EXACT: ExactRouter, Algorithm.MILP: MilpRouter,
            Algorithm.MILP_REDUCED: ReducedMilpRouter, Algorithm.PAPER: PaperRouter}


def make_router(network: Network, state: HubState, *, algorithm: Algorithm | str = "exact"):
    """A router of the given algorithm over ``network`` and the live ``state``."""
    return _ROUTERS[Algorithm(algorithm)](network, state)


__all__ = ["Algorithm", "ExactRouter", "MilpRouter", "PaperRouter", "ReducedMilpRouter",
           "make_router"]

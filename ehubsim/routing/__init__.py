"""Routers: one file per algorithm, one entry point :func:`make_router`.

Every router implements :class:`~.base.Router` (``route``, and ``nearest_dock``,
``prefetch_speeds``, ``close`` for the closed loop), reads the live hub state and network
speeds it was built with, and returns the same :class:`~ehubsim.journey.Journey`. The
:mod:`.tables` (hub-rooted walking and riding tables) serve the exact router and the study's
heuristics; :mod:`.layered` (the layered MILP) serves ``milp`` and ``milp-reduced``.
"""

from __future__ import annotations

import enum
import importlib
from typing import TYPE_CHECKING

from .base import Router

if TYPE_CHECKING:  # the routers load numba and HiGHS: imported when first used
    from ..hubs import HubState
    from ..network import Network
    from .dijkstra import PaperRouter
    from .exact import ExactRouter
    from .milp import MilpRouter
    from .reduction import ReducedMilpRouter, ReducedPaperRouter

_LAZY = {"PaperRouter": ".dijkstra", "ExactRouter": ".exact", "MilpRouter": ".milp",
         "ReducedMilpRouter": ".reduction", "ReducedPaperRouter": ".reduction"}


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class Algorithm(str, enum.Enum):
    """Routing algorithms. ``exact`` is the default; the others are the study's solvers."""

    EXACT = "exact"
    MILP = "milp"
    MILP_UNPRUNED = "milp-unpruned"
    MILP_CBC = "milp-cbc"
    MILP_UNPRUNED_CBC = "milp-unpruned-cbc"
    MILP_REDUCED = "milp-reduced"
    PAPER = "paper"
    PAPER_REDUCED = "paper-reduced"

    def __str__(self) -> str:
        return self.value


def make_router(network: Network, state: HubState, *,
                algorithm: Algorithm | str = "exact") -> Router:
    """A router of the given algorithm over ``network`` and the live ``state``.

    ``milp`` is given the study's reduced MILP as its incumbent (a feasible journey's cost,
    used only as an upper bound; HiGHS proves the optimum); build :class:`MilpRouter` directly
    for a MILP that uses nothing else."""
    from .dijkstra import PaperRouter
    from .exact import ExactRouter
    from .milp import MilpRouter
    from .reduction import ReducedMilpRouter, ReducedPaperRouter

    algorithm = Algorithm(algorithm)
    if algorithm is Algorithm.EXACT:
        return ExactRouter(network, state)
    if algorithm is Algorithm.MILP:
        reduced = ReducedMilpRouter(network, state)

        def incumbent(o, d, prefs) -> float:
            journey = reduced.route(o, d, prefs)
            return journey.cost if journey.ok else float("inf")

        return MilpRouter(network, state, incumbent=incumbent, tables=reduced.tables)
    if algorithm is Algorithm.MILP_UNPRUNED:  # as the study solved it: every arc, no bound
        return MilpRouter(network, state, prune=False)
    if algorithm in (Algorithm.MILP_CBC, Algorithm.MILP_UNPRUNED_CBC):  # the study's CBC
        return MilpRouter(network, state, prune=algorithm is Algorithm.MILP_CBC,
                          solver="cbc")
    if algorithm is Algorithm.MILP_REDUCED:
        return ReducedMilpRouter(network, state)
    if algorithm is Algorithm.PAPER_REDUCED:
        return ReducedPaperRouter(network, state)
    return PaperRouter(network, state)


__all__ = ["Algorithm", "ExactRouter", "MilpRouter", "PaperRouter", "ReducedMilpRouter",
           "ReducedPaperRouter", "Router", "make_router"]

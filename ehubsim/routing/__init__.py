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
    MILP_PER_EDGE = "milp-per-edge"
    MILP_REDUCED = "milp-reduced"
    PAPER = "paper"
    PAPER_ON_FOOT = "paper-on-foot"
    PAPER_REDUCED = "paper-reduced"

    @property
    def closed_loop_problem(self) -> str:
        """Why a simulation cannot plan with this algorithm ('' if it can)."""
        if self is Algorithm.PAPER:
            return ("the published Dijkstra can leave a vehicle at the destination, off a hub, "
                    "which a simulation cannot realise; use paper-on-foot (its on-foot reading)")
        if self is Algorithm.MILP_PER_EDGE:
            return ("the per-edge MILP is the study's timing model, sound for at most 3 "
                    "transitions; a simulation plans with milp (the same optimum)")
        return ""

    def __str__(self) -> str:
        return self.value


class Solver(str, enum.Enum):
    """The MILP's solver: HiGHS (the default), or COIN-OR CBC, the study's open solver."""

    HIGHS = "highs"
    CBC = "cbc"

    def __str__(self) -> str:
        return self.value


def option_problem(algorithm: Algorithm | str, solver: Solver | str = Solver.HIGHS,
                   prune: bool = True) -> str:
    """Why these router options do not go together ('' if they do): the solver and pruning
    choose how the full-network MILP is solved and apply to ``milp`` only; the per-edge MILP
    takes a solver, and keeps every arc."""
    algorithm = Algorithm(algorithm)
    if algorithm is Algorithm.MILP_PER_EDGE:
        return "" if prune else "the per-edge MILP keeps every arc: prune does not apply"
    if algorithm is not Algorithm.MILP and (Solver(solver) is not Solver.HIGHS or not prune):
        return f"solver and prune apply to the milp algorithm only, not {algorithm}"
    return ""


def make_router(network: Network, state: HubState, *, algorithm: Algorithm | str = "exact",
                solver: Solver | str = Solver.HIGHS, prune: bool = True) -> Router:
    """A router of the given algorithm over ``network`` and the live ``state``.

    ``milp`` takes a ``solver`` (HiGHS or CBC) and ``prune`` (drop the arcs the bounds rule
    out; ``False``: every arc, as the study solved it). Pruned, it is given the study's reduced
    MILP as its incumbent (a feasible journey's cost, used only as an upper bound; the solver
    proves the optimum); build :class:`MilpRouter` directly for a MILP that uses nothing
    else."""
    from .dijkstra import PaperRouter
    from .exact import ExactRouter
    from .milp import MilpRouter
    from .reduction import ReducedMilpRouter, ReducedPaperRouter

    algorithm, solver = Algorithm(algorithm), Solver(solver)
    problem = option_problem(algorithm, solver, prune)
    if problem:
        raise ValueError(problem)
    if algorithm is Algorithm.EXACT:
        return ExactRouter(network, state)
    if algorithm is Algorithm.MILP:
        if not prune:
            return MilpRouter(network, state, prune=False, solver=solver.value)
        reduced = ReducedMilpRouter(network, state)

        def incumbent(o, d, prefs) -> float:
            journey = reduced.route(o, d, prefs)
            return journey.cost if journey.ok else float("inf")

        return MilpRouter(network, state, incumbent=incumbent, tables=reduced.tables,
                          solver=solver.value)
    if algorithm is Algorithm.MILP_PER_EDGE:
        return MilpRouter(network, state, per_edge=True, solver=solver.value)
    if algorithm is Algorithm.MILP_REDUCED:
        return ReducedMilpRouter(network, state)
    if algorithm is Algorithm.PAPER_REDUCED:
        return ReducedPaperRouter(network, state)
    return PaperRouter(network, state, on_foot=algorithm is Algorithm.PAPER_ON_FOOT)

__all__ = ["Algorithm", "ExactRouter", "MilpRouter", "PaperRouter", "ReducedMilpRouter",
           "ReducedPaperRouter", "Router", "Solver", "make_router", "option_problem"]

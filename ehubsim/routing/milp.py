"""The routing model as a mixed-integer programme, solved with HiGHS (``--algorithm milp``).

Formulation (one unit of flow from the origin to the destination through a layered graph):

* Legs ``l = 0 .. L-1`` with ``L = T_max + 1``. Walking legs are copies of the walking graph at
  ``l = 0`` and ``l >= 2``; riding legs are copies of each allowed vehicle mode's graph at
  ``1 <= l <= L-2`` (a ride must be followed by a change to walking).
* Walking copy: junctions, one node per hub, the origin O and the destination D; both
  directions of every pedestrian edge; a hub joins the two ends of its edge at its position.
* Riding copy of mode s: one node per SUMO edge (meaning "at its end"); connections e -> e'
  cost the time across the junction and along e'; DEP_a -> e_a starts a ride at hub a's
  position, e' -> ARR_b ends one (across the junction) on hub b's edge at its position,
  DEP_a -> ARR_b rides along one edge. DEP_a exists where a free
  vehicle of s is docked, ARR_b where a dock of s is free.
* Binary x on every arc; mode-change arcs join copy l to copy l+1 at a hub (walk -> DEP,
  ARR -> walk, ARR_b -> DEP_b of another mode), each costing D(h, s -> s').

    min  sum_arcs alpha_mode(arc) * time(arc) * x + sum_changes D * x
    s.t. flow conservation: out(O in copy 0) = 1, into SINK = 1 (D of every walking copy -> SINK)
         energy, per riding copy (l, s):  sum length(arc) x  <=  sum_a B_a * x(enter DEP_a)
         no ride from a hub to itself:    x(enter DEP_a) + x(leave ARR_a) <= 1
         x binary

Per-edge (``milp-per-edge``, the study's own formulation made sound): one copy of the walking
graph and one of each allowed vehicle mode's, the change arcs between them at hubs, flow
conservation per node and mode (one unit out of O, one into D), T_max as a row of its own
(the change arcs used, at most T_max), the same energy rows per mode copy, every arc kept (as
the study solved it). The study's printed constraints are not a path model: the mode
constraint sets one mode on every arc leaving each node of the (unknown) path, the flow
balance sums over the index it is written for and gives the origin no outflow, and the energy
recursion along the path is not linear; the formulation here is what they describe. It equals
the layered model for T_max <= 3, where no journey rents one mode twice and a cycle of changes
off the path would need changes the path has not left; from T_max = 4 such a cycle could lend
its rental's battery to the path's ride of that mode, so it refuses larger T_max.

B_a is the range of the best-charged free vehicle of s at hub a. Each riding copy carries at
most one rental (copies are only entered from the previous leg), so every rental has its own
budget, and a rider may rent one mode several times. T_max holds because the journey has at
most L legs. Bans remove copies; alpha scales arc costs.

Exact preprocessing: an arc is dropped only if a lower bound on the cost of any journey through
it exceeds an upper bound U (the walk-only cost, or a given feasible cost). The lower bounds
come from this module's own Dijkstra searches: walking from O (first leg), walking from the
nearest hub (later walks), riding from the nearest pickup (rides), and the cheapest way on to
D. Nothing is taken from the exact router. An ``incumbent`` may be injected: the cost of a
feasible journey found another way (``make_router(..., "milp")`` passes the study's reduced
MILP), used only as a tighter upper bound when the relaxation's optimum breaks a battery budget;
``MilpRouter(network, state)`` alone uses none.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from ..hubs import HubState
from ..journey import Journey, Place, Status
from ..modes import VEHICLE_MODES
from ..network import Network
from ..preferences import Preferences
from .base import found, invalid_query
from .layered import FullGraphs, solve_layered
from .tables import HubTables, TablesOnDemand

INF = math.inf
#: an incumbent: the cost of some feasible journey for (origin, destination, prefs), or inf
Incumbent = Callable[[Place, Place, Preferences], float]


class MilpRouter(TablesOnDemand):
    """The model solved as a MILP with HiGHS on the full network: an exact, independent check
    of the exact router, and the place to add constraints (money, energy objectives)."""

    name = "milp"
    exact = True

    #: the largest T_max the per-edge formulation is sound for (see the module)
    PER_EDGE_MAX_TRANSITIONS = 3

    def __init__(self, network: Network, state: HubState, *, time_limit_s: float = 60.0,
                 incumbent: Incumbent | None = None, tables: HubTables | None = None,
                 prune: bool = True, solver: str = "highs", per_edge: bool = False):
        self.net = network
        self.state = state
        self.time_limit_s = time_limit_s
        self.incumbent = incumbent
        self.prune = prune and not per_edge
        self.solver = solver
        self.per_edge = per_edge
        self.name = ("milp-per-edge" if per_edge else "milp" + ("" if prune else "-unpruned")) \
            + ("" if solver == "highs" else f"-{solver}")
        self.incumbent_calls = 0
        self._tables = tables  # for the closed loop's docks; built on the first ask if None
        self.graphs = FullGraphs(network, state)

    # -------------------------------------------------------------- query
    def route(self, origin: Place, destination: Place, prefs: Preferences, *,
              upper_bound: float = INF) -> Journey:
        t0 = time.perf_counter()
        bad = invalid_query(self.net, origin, destination, self.name, self.exact)
        if bad is not None:
            return bad
        if self.per_edge and prefs.max_transitions > self.PER_EDGE_MAX_TRANSITIONS:
            return Journey(Status.INVALID, algorithm=self.name, reason=(
                f"the per-edge formulation is sound for at most "
                f"{self.PER_EDGE_MAX_TRANSITIONS} transitions, not {prefs.max_transitions}"))
        walk = self.graphs.walk_graph(origin, destination)
        rides = {m: g for m in VEHICLE_MODES if prefs.allows(m)
                 and (g := self.graphs.ride_graph(m)) is not None}
        status, cost, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                              upper_bound=upper_bound, prune=self.prune,
                                              solver=self.solver, per_edge=self.per_edge,
                                              time_limit_s=self.time_limit_s,
                                              incumbent=None if self.incumbent is None else
                                              lambda: self._incumbent(origin, destination,
                                                                      prefs))
        if status is Status.NO_JOURNEY:
            # a bound below the optimum (a wrong incumbent) would make it infeasible: re-solve
            status, cost, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                                  solver=self.solver, per_edge=self.per_edge,
                                                  time_limit_s=self.time_limit_s)
        ms = (time.perf_counter() - t0) * 1e3
        if status is not Status.OK:
            reason = {Status.NO_JOURNEY: "the MILP is infeasible",
                      Status.TIME_LIMIT: "HiGHS stopped at its time limit"}[status]
            return Journey(status, algorithm=self.name, solve_ms=ms, reason=reason)
        return found(self.net, self.graphs.legs(legs, origin, destination), cost, self.name,
                     True, t0)

    def _incumbent(self, origin: Place, destination: Place, prefs: Preferences) -> float:
        self.incumbent_calls += 1
        return self.incumbent(origin, destination, prefs) if self.incumbent else INF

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

import itertools
import math
import time
from collections.abc import Callable

import numpy as np

from ..hubs import HubState
from ..journey import Journey, Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s
from .base import invalid_query
from .layered import LayerGraph, solve_layered
from .tables import HubTables

INF = math.inf
#: an incumbent: the cost of some feasible journey for (origin, destination, prefs), or inf
Incumbent = Callable[[Place, Place, Preferences], float]


class MilpRouter:
    """The model solved as a MILP with HiGHS on the full network: an exact, independent check
    of the exact router, and the place to add constraints (money, energy objectives)."""

    name = "milp"
    exact = True

    def __init__(self, network: Network, state: HubState, *, time_limit_s: float = 60.0,
                 incumbent: Incumbent | None = None, tables: HubTables | None = None,
                 prune: bool = True):
        self.net = network
        self.state = state
        self.time_limit_s = time_limit_s
        self.incumbent = incumbent
        self.prune = prune
        if not prune:
            self.name = "milp-unpruned"
        self.incumbent_calls = 0
        self._tables = tables  # for the closed loop's docks; built on the first ask if None
        self.k = len(state.hubs)
        self.h_edge = np.array([network.edge_index[h.edge] for h in state.hubs], dtype=np.int64)
        self.h_pos = np.array([h.pos_m for h in state.hubs], dtype=float)
        u, v, length = network.walk_arcs()
        pair_edge = np.array([network.walk_pair_edge[(int(a), int(b))]
                              for a, b in zip(u, v, strict=True)], dtype=np.int64)
        self._walk_base = (u, v, length, pair_edge)

    # ------------------------------------------------------------- graphs
    def walk_graph(self, o: Place, d: Place) -> LayerGraph:
        net, k = self.net, self.k
        J = net.n_nodes
        u, v, length, pair_edge = self._walk_base
        hub = J + np.arange(k)
        origin, dest = J + k, J + k + 1
        src, dst, lens, edges = [u, v], [v, u], [length, length], [pair_edge, pair_edge]
        he, hp = self.h_edge, self.h_pos
        hl = net.length_m[he]
        for a, b in ((hub, net.from_node[he]), (net.from_node[he], hub)):
            src.append(a)
            dst.append(b)
            lens.append(hp)
            edges.append(he)
        for a, b in ((hub, net.to_node[he]), (net.to_node[he], hub)):
            src.append(a)
            dst.append(b)
            lens.append(hl - hp)
            edges.append(he)
        extra = []  # (src, dst, length, edge) along one edge
        for i in range(k):
            for j in range(k):
                if i != j and he[i] == he[j]:
                    extra.append((hub[i], hub[j], abs(hp[i] - hp[j]), he[i]))
        eo, ed = net.edge_index[o.edge], net.edge_index[d.edge]
        extra += [(origin, int(net.from_node[eo]), o.pos_m, eo),
                  (origin, int(net.to_node[eo]), net.length_m[eo] - o.pos_m, eo),
                  (int(net.from_node[ed]), dest, d.pos_m, ed),
                  (int(net.to_node[ed]), dest, net.length_m[ed] - d.pos_m, ed)]
        for i in range(k):
            if he[i] == eo:
                extra.append((origin, hub[i], abs(hp[i] - o.pos_m), eo))
            if he[i] == ed:
                extra.append((hub[i], dest, abs(hp[i] - d.pos_m), ed))
        if eo == ed:
            extra.append((origin, dest, abs(d.pos_m - o.pos_m), eo))
        ex = np.array(extra, dtype=float).reshape(-1, 4)
        src.append(ex[:, 0].astype(np.int64))
        dst.append(ex[:, 1].astype(np.int64))
        lens.append(ex[:, 2])
        edges.append(ex[:, 3].astype(np.int64))
        length_all = np.concatenate(lens)
        return LayerGraph(Mode.WALK, J + k + 2, np.concatenate(src).astype(np.int64),
                          np.concatenate(dst).astype(np.int64),
                          length_all / net.params[Mode.WALK].speed_mps, length_all,
                          np.concatenate(edges).astype(np.int64), hub=hub, origin=origin,
                          dest=dest)

    def ride_graph(self, mode: Mode) -> LayerGraph | None:
        net, k, state = self.net, self.k, self.state
        offered = np.array([state.offers(i, mode) for i in range(k)], dtype=bool)
        if not offered.any():
            return None
        E = net.n_edges
        graph, lgraph = net.ride_graph(mode), net.ride_length_graph(mode)
        coo = graph.tocoo()  # row-major: the data stay in arc order
        speed = net.ride_speed_mps(mode)
        via_m, via_s = net.via(mode)
        indptr, pred, arc = net.in_arcs(mode)
        budget = np.array([net.params[mode].range_m(s) if s >= 0 else 0.0
                           for s in state.best_soc[mode]])
        pick = offered & (state.best_soc[mode] >= 0) & (budget > 0)
        drop = offered & (state.free_docks[mode] > 0)
        dep = np.where(pick, E + np.arange(k), -1)
        arr = np.where(drop, E + k + np.arange(k), -1)
        src, dst, tim, lens, edges = [coo.row], [coo.col], [coo.data], [lgraph.data], \
            [coo.col]
        he, hp = self.h_edge, self.h_pos
        extra = []
        for a in np.flatnonzero(pick):
            ea = int(he[a])
            rest = net.length_m[ea] - hp[a]
            extra.append((dep[a], ea, rest / speed[ea], rest, ea))
        for b in np.flatnonzero(drop):  # across the junction and on to the hub's position
            eb = int(he[b])
            for n in range(indptr[eb], indptr[eb + 1]):
                extra.append((int(pred[n]), arr[b], via_s[arc[n]] + hp[b] / speed[eb],
                              via_m[arc[n]] + hp[b], eb))
        for a in np.flatnonzero(pick):
            for b in np.flatnonzero(drop):
                if a != b and he[a] == he[b] and hp[b] >= hp[a]:
                    d = hp[b] - hp[a]
                    extra.append((dep[a], arr[b], d / speed[he[a]], d, he[a]))
        ex = np.array(extra, dtype=float).reshape(-1, 5)
        src.append(ex[:, 0].astype(np.int64))
        dst.append(ex[:, 1].astype(np.int64))
        tim.append(ex[:, 2])
        lens.append(ex[:, 3])
        edges.append(ex[:, 4].astype(np.int64))
        return LayerGraph(mode, E + 2 * k, np.concatenate(src).astype(np.int64),
                          np.concatenate(dst).astype(np.int64), np.concatenate(tim),
                          np.concatenate(lens), np.concatenate(edges).astype(np.int64),
                          dep=dep, arr=arr, budget_m=budget)

    # -------------------------------------------------------------- query
    def route(self, origin: Place, destination: Place, prefs: Preferences, *,
              upper_bound: float = INF) -> Journey:
        t0 = time.perf_counter()
        bad = invalid_query(self.net, origin, destination, self.name, self.exact)
        if bad is not None:
            return bad
        walk = self.walk_graph(origin, destination)
        rides = {m: g for m in VEHICLE_MODES if prefs.allows(m)
                 and (g := self.ride_graph(m)) is not None}
        status, cost, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                              upper_bound=upper_bound, prune=self.prune,
                                              time_limit_s=self.time_limit_s,
                                              incumbent=None if self.incumbent is None else
                                              lambda: self._incumbent(origin, destination,
                                                                      prefs))
        if status is Status.NO_JOURNEY:
            # a bound below the optimum (a wrong incumbent) would make it infeasible: re-solve
            status, cost, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                                  time_limit_s=self.time_limit_s)
        ms = (time.perf_counter() - t0) * 1e3
        if status is not Status.OK:
            reason = {Status.NO_JOURNEY: "the MILP is infeasible",
                      Status.TIME_LIMIT: "HiGHS stopped at its time limit"}[status]
            return Journey(status, algorithm=self.name, solve_ms=ms, reason=reason)
        out = self._legs(legs, origin, destination)
        travel = sum(leg.time_s for leg in out) + sum(
            change_time_s(self.net, a.mode, b.mode) for a, b in itertools.pairwise(out))
        return Journey(Status.OK, tuple(out), cost, travel, self.name, True, ms)

    def _incumbent(self, origin: Place, destination: Place, prefs: Preferences) -> float:
        self.incumbent_calls += 1
        return self.incumbent(origin, destination, prefs)

    # ------------------------------------------------------- closed loop
    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        """As :meth:`HubTables.nearest_dock` (the fastest ride to a free dock in range); the
        tables are built on the first call."""
        if self._tables is None:
            self._tables = HubTables(self.net, self.state)
        return self._tables.nearest_dock(mode, hub, soc)

    def prefetch_car_times(self, arc_times: np.ndarray) -> None:
        """Nothing to grow ahead: each query builds its own graphs."""

    def close(self) -> None:
        if self._tables is not None:
            self._tables.close()

    def _legs(self, legs, origin: Place, destination: Place) -> list[Leg]:
        out = []
        ids = self.net.edge_ids
        hub_ids = [h.id for h in self.state.hubs]
        k = self.k
        for graph, arcs in legs:
            arcs = np.array(arcs)
            seq = [int(e) for e in graph.edge[arcs]]
            edges = [e for n, e in enumerate(seq) if n == 0 or e != seq[n - 1]]
            dist = float(graph.length_m[arcs].sum())
            secs = float(graph.time_s[arcs].sum())
            first, last = int(graph.src[arcs[0]]), int(graph.dst[arcs[-1]])
            if graph.mode is Mode.WALK:
                base = graph.hub[0] if k else graph.origin
                fh = None if first == graph.origin else hub_ids[first - base]
                th = None if last == graph.dest else hub_ids[last - base]
                fp = origin.pos_m if fh is None else self.h_pos[first - base]
                tp = destination.pos_m if th is None else self.h_pos[last - base]
                out.append(Leg(Mode.WALK, tuple(ids[e] for e in edges), float(fp), float(tp),
                               dist, secs, 0.0, fh, th))
            else:
                a = int(np.flatnonzero(graph.dep == first)[0])
                b = int(np.flatnonzero(graph.arr == last)[0])
                out.append(Leg(graph.mode, tuple(ids[e] for e in edges), float(self.h_pos[a]),
                               float(self.h_pos[b]), dist, secs,
                               self.net.params[graph.mode].energy_wh(dist), hub_ids[a],
                               hub_ids[b]))
        return out

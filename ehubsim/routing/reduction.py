"""The study's two heuristics on its reduced graph (baselines; NOT exact).

The reduced graph has k + 2 nodes, the origin, the destination and the hubs, joined by shortest
paths: walking between every pair, and riding between hubs by the *fastest* path of each mode.
It loses exactness where the range binds (a slower, shorter ride is never considered) and
where a hub is passed by a leg that does not stop there.

* :class:`ReducedMilpRouter` (``--algorithm milp-reduced``): the MILP of :mod:`.milp` on the
  reduced graph.
* :class:`ReducedPaperRouter` (``--algorithm paper-reduced``): the study's modified Dijkstra
  (published on the full graph: ``paper``, :mod:`.dijkstra`) run on the reduced graph: a
  heap of (cost, node, mode, transitions, energy per mode, path) starting at (0, origin, walk,
  0, -); pop the cheapest; at the destination return; skip a node already visited, else mark
  the node (the node alone, not node and mode) visited; for every neighbour and every mode
  available there, if the change from the current mode is allowed (same mode, or a hub offering
  both, within T_max and the preferences) and the energy left for that mode covers the leg,
  push the neighbour with the new cost, mode, transitions and energy. An empty heap: no path.
  The study notes it "does not always yield the global optimum"; the benchmark measures how
  often. Renting a mode sets that mode's energy to the best free vehicle's budget at the hub.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from typing import Any

import numpy as np

from ..hubs import HubState
from ..journey import Journey, Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s
from .base import found, invalid_query
from .layered import LayerGraph, solve_layered
from .tables import HoldsTables, HubTables

INF = math.inf


class ReducedGraph:
    """The k + 2 node graph of one query, from an exact router's precomputed tables."""

    def __init__(self, router: HubTables, o: Place, d: Place, kept: dict):
        self.r = router
        net = router.net
        router.refresh()
        self.o, self.d = o, d
        self.eo, self.ed = net.edge_index[o.edge], net.edge_index[d.edge]
        self.wo, self.wd = router.place_walk(self.eo, o.pos_m), router.place_walk(self.ed, d.pos_m)
        self.direct_m, self.direct_path = router.direct_walk((self.eo, o.pos_m),
                                                              (self.ed, d.pos_m), INF)
        self._kept = kept

    def ride_length(self, mode: Mode, a: int, b: int) -> float:
        key = (mode, a, b, self.r.net.speed_version)
        if key not in self._kept:
            self._kept[key] = self.r.path_length(self.r.ride[mode], a, b, fastest=True)
        return self._kept[key]

    def path(self, mode: Mode, a: int, b: int) -> list[int]:
        key = (mode, a, b, self.r.net.speed_version, "path")
        if key not in self._kept:
            self._kept[key] = self.r.fast_path(self.r.ride[mode], a, b, fastest=True)
        return self._kept[key]

    def joins(self, mode: Mode, a: int, b: int, c: int) -> bool:
        """Whether a rental passing through hub b from a on to c stays on one edge there
        (it may reach b on one side of the street and the ride on leave from the other)."""
        return self.path(mode, a, b)[-1] == self.path(mode, b, c)[0]

    def ride_ok(self, mode: Mode):
        state = self.r.state
        return state.pickable(mode), state.droppable(mode)

    # the reduced graph as layer graphs for the MILP ------------------------------------
    def walk_layer(self) -> LayerGraph:
        k = self.r.k
        orig, dest = k, k + 1
        hub = np.arange(k)
        src = np.concatenate([np.full(k, orig), hub, np.repeat(hub, k), [orig]]).astype(np.int64)
        dst = np.concatenate([hub, np.full(k, dest), np.tile(hub, k), [dest]]).astype(np.int64)
        length = np.concatenate([self.wo, self.wd, self.r.W.ravel(), [self.direct_m]]
                                ).astype(float)
        keep = (src != dst) & np.isfinite(length)
        length = length[keep]
        return LayerGraph(Mode.WALK, k + 2, src[keep], dst[keep],
                          length / self.r.walk_speed, length, np.full(keep.sum(), -1),
                          hub=hub, origin=orig, dest=dest)

    def ride_layer(self, mode: Mode) -> LayerGraph | None:
        table = self.r.ride.get(mode)
        if table is None:
            return None
        k = self.r.k
        pick, drop = self.ride_ok(mode)
        a, b = np.nonzero(np.isfinite(table.T) & pick[:, None] & drop[None, :])
        length = np.array([self.ride_length(mode, int(i), int(j)) for i, j in zip(a, b,
                                                                                  strict=True)])
        params = self.r.net.params[mode]
        budget = np.array([params.range_m(s) if s >= 0 else 0.0
                           for s in self.r.state.best_soc[mode]])
        return LayerGraph(mode, 2 * k, a.astype(np.int64), (k + b).astype(np.int64),
                          table.T[a, b], length.reshape(-1), np.full(a.size, -1),
                          dep=np.where(pick, np.arange(k), -1),
                          arr=np.where(drop, k + np.arange(k), -1), budget_m=budget)

    # legs -------------------------------------------------------------------------------
    def walk_piece(self, u, v) -> tuple[list[int], float]:
        """(edge path, metres) of a walk between reduced nodes ('O', 'D' or a hub index)."""
        r = self.r
        if u == "O" and v == "D":
            return list(self.direct_path), float(self.direct_m)
        if u != "O" and v != "D" and u == v:
            return [int(r.h_edge[u])], 0.0
        if u == "O":
            return r.hub_walk_path(v, self.eo, self.o.pos_m, toward_hub=True), float(self.wo[v])
        if v == "D":
            return r.hub_walk_path(u, self.ed, self.d.pos_m, toward_hub=False), float(self.wd[u])
        return (r.hub_walk_path(v, int(r.h_edge[u]), r.h_pos[u], toward_hub=True),
                float(r.W[u, v]))

    def legs(self, pieces) -> list[Leg]:
        """Legs from a node sequence [(from, to, mode)], merging consecutive pieces of one
        mode (a walk or a rental passing through a hub without stopping)."""
        r = self.r
        net = r.net
        ids = net.edge_ids
        out: list[Leg] = []
        for mode, grouped in itertools.groupby(pieces, key=lambda p: p[2]):
            group = list(grouped)
            edges: list[int] = []
            metres, secs = 0.0, 0.0
            if mode is Mode.WALK and len(group) > 1:
                # walking on through a hub is one walk: its own shortest path, because joining
                # the pieces would list a hub's edge that the walk only touches at its end
                group = [(group[0][0], group[-1][1], mode)]
            for u, v, _ in group:
                if mode is Mode.WALK:
                    path, m = self.walk_piece(u, v)
                    s = m / r.walk_speed
                else:
                    path = self.path(mode, u, v)
                    m, s = self.ride_length(mode, u, v), float(r.ride[mode].T[u, v])
                edges += path if not edges else path[1:] if path[0] == edges[-1] else path
                metres += m
                secs += s
            first, last = group[0][0], group[-1][1]
            if mode is Mode.WALK:
                fp = self.o.pos_m if first == "O" else float(r.h_pos[first])
                tp = self.d.pos_m if last == "D" else float(r.h_pos[last])
            else:  # a ride leaves and reaches its hubs on the side of the street it uses
                fp, tp = r.pos_on(mode, first, edges[0]), r.pos_on(mode, last, edges[-1])
            fh = None if first == "O" else r.hub_ids[first]
            th = None if last == "D" else r.hub_ids[last]
            energy = 0.0 if mode is Mode.WALK else net.params[mode].energy_wh(metres)
            if mode is Mode.WALK:  # planning metres: each edge walked costs a little more
                metres = net.walked_m(len(edges), metres)
            out.append(Leg(mode, tuple(ids[e] for e in edges), fp, tp, metres, secs, energy,
                           fh, th))
        return out


def _journey(name, legs, net, prefs, t0) -> Journey:
    cost = sum(prefs.factor(leg.mode) * leg.time_s for leg in legs)
    changes = sum(change_time_s(net, a.mode, b.mode) for a, b in itertools.pairwise(legs))
    return found(net, legs, cost + changes, name, False, t0,
                 reason="heuristic: may miss the optimum")


class _OnTables(HoldsTables):
    """A heuristic over the hub tables; the closed loop's calls go to the tables."""

    name = ""
    exact = False

    def __init__(self, network: Network, state: HubState, *, tables: HubTables | None = None):
        self.net = network
        self.state = state
        self.tables = tables or HubTables(network, state)
        self._kept: dict = {}  # fastest ride lengths and paths between hubs, across queries

    def _invalid(self, origin: Place, destination: Place) -> Journey | None:
        return invalid_query(self.net, origin, destination, self.name, self.exact)


class ReducedMilpRouter(_OnTables):
    """The MILP on the study's reduced graph (k + 2 nodes). A heuristic: see the module."""

    name = "milp-reduced"

    def __init__(self, network: Network, state: HubState, *, tables: HubTables | None = None,
                 time_limit_s: float = 60.0):
        super().__init__(network, state, tables=tables)
        self.time_limit_s = time_limit_s

    def route(self, origin: Place, destination: Place, prefs: Preferences) -> Journey:
        t0 = time.perf_counter()
        if (bad := self._invalid(origin, destination)) is not None:
            return bad
        g = ReducedGraph(self.tables, origin, destination, self._kept)
        walk = g.walk_layer()
        rides = {m: lay for m in VEHICLE_MODES if prefs.allows(m)
                 and (lay := g.ride_layer(m)) is not None}
        status, _, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                           time_limit_s=self.time_limit_s)
        if status is not Status.OK:
            return Journey(status, algorithm=self.name, exact=False,
                           solve_ms=(time.perf_counter() - t0) * 1e3,
                           reason="no journey on the reduced graph")
        k = self.tables.k
        pieces = []
        for graph, arcs in legs:
            for arc in arcs:
                u, v = int(graph.src[arc]), int(graph.dst[arc])
                if graph.mode is Mode.WALK:
                    pieces.append(("O" if u == k else u, "D" if v == k + 1 else v, Mode.WALK))
                else:
                    pieces.append((u, v - k, graph.mode))
        return _journey(self.name, g.legs(pieces), self.net, prefs, t0)


class ReducedPaperRouter(_OnTables):
    """The study's modified Dijkstra on its reduced graph (``paper-reduced``; the published
    algorithm on the full graph is ``paper``, :mod:`.dijkstra`). A heuristic: see the module."""

    name = "paper-reduced"

    def route(self, origin: Place, destination: Place, prefs: Preferences) -> Journey:
        t0 = time.perf_counter()
        if (bad := self._invalid(origin, destination)) is not None:
            return bad
        g = ReducedGraph(self.tables, origin, destination, self._kept)
        r, net, state = self.tables, self.net, self.state
        k = r.k
        ws = r.walk_speed
        aw = prefs.factor(Mode.WALK)
        modes = [m for m in VEHICLE_MODES if m in r.ride and prefs.allows(m)]
        counter = itertools.count()
        # (cost, tie, node: a hub index or "O" / "D", mode, mode changes, energy left, path)
        heap: list[tuple[float, int, Any, Mode, int, tuple, tuple]] = [
            (0.0, next(counter), "O", Mode.WALK, 0, (), ())]
        visited: set = set()
        while heap:
            cost, _, node, mode, trans, energy, path = heapq.heappop(heap)
            if node == "D":
                return _journey(self.name, g.legs(list(path)), net, prefs, t0)
            if node in visited:
                continue
            visited.add(node)
            left: dict[Mode, float] = dict(energy)
            nxt: Any
            for nxt in [*range(k), "D"]:
                if nxt == node:
                    continue
                for m in [Mode.WALK, *modes]:
                    if nxt == "D" and m is not Mode.WALK:
                        continue  # rides end at hubs
                    change = m is not mode
                    if change:
                        if node == "O":
                            continue  # the origin is no hub: one walks from it
                        if not (state.offers(node, m) and state.offers(node, mode)):
                            continue
                        if trans + 1 > prefs.max_transitions:
                            continue
                        if mode.is_vehicle and not state.droppable(mode)[node]:
                            continue
                        if m.is_vehicle and not state.pickable(m)[node]:
                            continue
                    if m is Mode.WALK:
                        if node == "O":
                            metres = g.direct_m if nxt == "D" else g.wo[nxt]
                        else:
                            metres = g.wd[node] if nxt == "D" else r.W[node, nxt]
                        t = metres / ws
                        new_energy = left
                    else:
                        if not state.offers(nxt, m):
                            continue
                        t = float(r.ride[m].T[node, nxt])
                        if not math.isfinite(t):
                            continue
                        if not change and not g.joins(m, path[-1][0], node, nxt):
                            continue  # passing through, it would jump across the street
                        budget = net.params[m].range_m(state.best_soc[m][node]) if change \
                            else left.get(m, 0.0)
                        need = g.ride_length(m, node, nxt)
                        if need > budget + 1e-9:
                            continue
                        new_energy = {**left, m: budget - need}
                    if not math.isfinite(t):
                        continue
                    c = cost + (aw if m is Mode.WALK else prefs.factor(m)) * t
                    if change:
                        c += change_time_s(net, mode, m)
                    heapq.heappush(heap, (c, next(counter), nxt, m, trans + change,
                                          tuple(sorted(new_energy.items())),
                                          (*path, (node, nxt, m))))
        return Journey(Status.NO_JOURNEY, algorithm=self.name, exact=False,
                       solve_ms=(time.perf_counter() - t0) * 1e3,
                       reason="the heap emptied: no feasible path found")

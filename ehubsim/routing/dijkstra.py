"""The study's modified Dijkstra, as published, on the full multi-modal graph (``paper``; NOT
exact).

The graph is the full network the MILP layers (:class:`~.layered.FullGraphs`): walking over
junctions, riding each vehicle mode over its SUMO edges, joined at hubs by mode changes (walk ->
a free vehicle, a vehicle -> walk at a free dock, or one vehicle -> another). As published: a
heap of (cost, node, mode, transitions, energy, path) starting at (0, origin, walk, 0); pop the
cheapest; at the destination return; skip a node already visited, else mark the node visited -
the node alone, not node and mode, which is what makes it a heuristic: a junction first reached
on foot is closed to the rides that would reach it later. A change is allowed at a hub that
offers both modes, within T_max; renting sets the mode's energy to the best free vehicle's
budget, and a ride arc is taken only if the energy left covers it. An empty heap: no journey
of this search. As the model requires (docs/MODEL.md), walking only is always a candidate too:
the published search can close every junction on the way to the destination to walking (the
riders reached them first) and so find nothing, or worse than walking, where a walk exists.
Riding edges are SUMO edges (their node is the junction they end at), so legs are routes SUMO
accepts, and costs are the model's (:mod:`docs/MODEL.md`).
"""

from __future__ import annotations

import heapq
import itertools
import math
import time

import numpy as np

from ..hubs import HubState
from ..journey import Journey, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s
from .base import found as found_journey
from .base import invalid_query
from .layered import FullGraphs, LayerGraph
from .tables import HubTables, TablesOnDemand


def _walk_only(walk: LayerGraph, alpha: float):
    """(cost, arcs) of the fastest walk from the origin to the destination, or None."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    best: dict[tuple[int, int], int] = {}
    for arc, (a, b) in enumerate(zip(walk.src.tolist(), walk.dst.tolist(), strict=True)):
        if (a, b) not in best or walk.time_s[arc] < walk.time_s[best[(a, b)]]:
            best[(a, b)] = arc
    arcs = np.fromiter(best.values(), dtype=np.int64, count=len(best))
    g = csr_matrix((walk.time_s[arcs] + 1e-12, (walk.src[arcs], walk.dst[arcs])),
                   shape=(walk.n, walk.n))
    dist, pred = dijkstra(g, indices=walk.origin, return_predecessors=True)
    if not np.isfinite(dist[walk.dest]):
        return None
    nodes = [walk.dest]
    while nodes[-1] != walk.origin:
        nodes.append(int(pred[nodes[-1]]))
    nodes.reverse()
    path = [best[(a, b)] for a, b in itertools.pairwise(nodes)]
    return alpha * float(walk.time_s[path].sum()), path


def _adjacency(g: LayerGraph):
    """Per node, the arcs leaving it, as Python lists (faster than numpy in the loop)."""
    order = np.argsort(g.src, kind="stable")
    indptr = np.searchsorted(g.src[order], np.arange(g.n + 1))
    return indptr.tolist(), order.tolist(), g.dst.tolist(), g.time_s.tolist(), \
        g.length_m.tolist()


class PaperRouter(TablesOnDemand):
    """The study's modified Dijkstra on the full graph. A heuristic: see the module."""

    name = "paper"
    exact = False

    def __init__(self, network: Network, state: HubState, *, tables: HubTables | None = None):
        self.net = network
        self.state = state
        self.graphs = FullGraphs(network, state)
        self._tables = tables
        self._rides: dict[Mode, tuple] = {}

    def _ride(self, mode: Mode):
        """The mode's riding graph and adjacency, rebuilt when stock or speeds change."""
        key = (self.state.version[mode].tobytes(), self.net.speed_version,
               self.state.no_pick[mode].tobytes(), self.state.no_drop[mode].tobytes())
        got = self._rides.get(mode)
        if got is None or got[0] != key:
            g = self.graphs.ride_graph(mode)
            got = (key, g, None if g is None else _adjacency(g))
            self._rides[mode] = got
        return got[1], got[2]

    def route(self, origin: Place, destination: Place, prefs: Preferences) -> Journey:
        t0 = time.perf_counter()
        bad = invalid_query(self.net, origin, destination, self.name, self.exact)
        if bad is not None:
            return bad
        net, k = self.net, self.graphs.k
        J, E, W = net.n_nodes, net.n_edges, net.n_walk_nodes
        walk = self.graphs.walk_graph(origin, destination)
        graphs: list[tuple[Mode, LayerGraph, tuple]] = [(Mode.WALK, walk, _adjacency(walk))]
        for m in VEHICLE_MODES:
            if prefs.allows(m):
                g, adj = self._ride(m)
                if g is not None:
                    graphs.append((m, g, adj))
        to_node = net.to_node.tolist()
        junction = net.walk_junction.tolist()
        # physical node of (graph, local node): junctions, then hubs; O and D apart
        def phys(gi: int, v: int) -> int:
            if gi == 0:  # W walking nodes (each on its junction), W + a hubs, then O and D
                return junction[v] if v < W else J + (v - W)
            return to_node[v] if v < E else J + ((v - E) % k)
        dep = {gi: g.dep.tolist() for gi, (_, g, _) in enumerate(graphs) if gi}
        budget = {gi: g.budget_m.tolist() for gi, (_, g, _) in enumerate(graphs) if gi}
        alpha = [prefs.factor(m) for m, _, _ in graphs]
        change = [[change_time_s(net, a, b) for b, _, _ in graphs] for a, _, _ in graphs]
        tmax = prefs.max_transitions
        counter = itertools.count()
        # entry: (cost, tie, graph, node, transitions, energy left, changed, record); records
        # hold (graph, arc or -1 for a change, parent record) for the path. A change keeps the
        # node and moves it to another mode's graph: as published, change and move are one
        # step, so the state right after a change is expanded although its node is visited
        records: list[tuple[int, int, int]] = []
        heap = [(0.0, next(counter), 0, walk.origin, 0, math.inf, False, -1)]
        visited = set()
        dest = walk.dest
        found = None
        while heap:
            cost, _, gi, v, trans, left, changed, rec = heapq.heappop(heap)
            if gi == 0 and v == dest:
                found = (cost, rec)
                break
            p = phys(gi, v)
            if p in visited and not changed:
                continue
            visited.add(p)
            _, g, (indptr, order, dsts, times, lengths) = graphs[gi]
            a = alpha[gi]
            for n in range(indptr[v], indptr[v + 1]):
                arc = order[n]
                w = dsts[arc]
                if gi:
                    need = lengths[arc]
                    if need > left + 1e-9:
                        continue  # the energy left does not cover the arc
                    nl = left - need
                else:
                    nl = left
                if phys(gi, w) in visited:
                    continue
                records.append((gi, arc, rec))
                heapq.heappush(heap, (cost + a * times[arc], next(counter), gi, w, trans, nl,
                                      False, len(records) - 1))
            if trans >= tmax:
                continue
            # mode changes at a hub: walk -> a free vehicle; a vehicle at a free dock -> walk
            # or another vehicle
            hub = None
            if gi == 0 and J <= v < J + k:
                hub = v - J
            elif gi and v >= E + k:
                hub = v - E - k
            if hub is None:
                continue
            for gj in range(len(graphs)):
                if gj == gi:
                    continue
                if gj == 0:
                    w = J + hub
                    nl = math.inf
                else:
                    w = dep[gj][hub]
                    if w < 0 or budget[gj][hub] <= 0:
                        continue
                    nl = budget[gj][hub]
                records.append((gj, -1, rec))
                heapq.heappush(heap, (cost + change[gi][gj], next(counter), gj, w, trans + 1,
                                      nl, True, len(records) - 1))
        walk_only = _walk_only(walk, prefs.factor(Mode.WALK))
        if walk_only is not None and (found is None or walk_only[0] <= found[0]):
            out = self.graphs.legs([(walk, walk_only[1])], origin, destination)
            return Journey(Status.OK, tuple(out), walk_only[0], out[0].time_s, self.name, False,
                           (time.perf_counter() - t0) * 1e3,
                           reason="heuristic: may miss the optimum")
        if found is None:
            return Journey(Status.NO_JOURNEY, algorithm=self.name, exact=False,
                           solve_ms=(time.perf_counter() - t0) * 1e3,
                           reason="the heap emptied: no feasible path found")
        cost, rec = found
        steps = []
        while rec >= 0:
            gi, arc, rec = records[rec]
            steps.append((gi, arc))
        steps.reverse()
        legs: list[tuple[LayerGraph, list[int]]] = []
        current: tuple[int, list[int]] | None = None
        for gi, arc in steps:
            if arc < 0:
                current = None
                continue
            if current is None or current[0] != gi:
                current = (gi, [])
                legs.append((graphs[gi][1], current[1]))
            current[1].append(arc)
        return found_journey(net, self.graphs.legs(legs, origin, destination), cost, self.name,
                             False, t0, reason="heuristic: may miss the optimum")

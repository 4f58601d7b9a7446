"""The study's modified Dijkstra on the full multi-modal graph, in its two readings (NOT exact).

The graph is the full network the MILP layers (:class:`~.layered.FullGraphs`): walking over
junctions, riding each vehicle mode over its SUMO edges, joined at hubs by mode changes (walk ->
a free vehicle, a vehicle -> walk at a free dock, or one vehicle -> another). As published: a
heap of (cost, node, mode, transitions, energy, path) starting at (0, origin, walk, 0); pop the
cheapest; at the destination return; skip a node already visited, else mark the node visited -
the node alone, not node and mode, which is what makes it a heuristic: a junction first reached
on foot is closed to the rides that would reach it later. A change is allowed at a hub that
offers both modes, within T_max; renting sets the mode's energy to the best free vehicle's
budget, and a ride arc is taken only if the energy left covers it.

Two readings of "at the destination return" (``current_node = v_d`` in the pseudo-code):

* ``paper`` (as published): the destination reached in any mode. A ride that reaches the
  destination's edge ends there, the vehicle left at the destination, off a hub: outside the
  model (docs/MODEL.md), which returns every vehicle to a hub, so its cost can be below the
  optimum, and the closed loop refuses it.
* ``paper-on-foot``: only on foot, so every vehicle is docked at a hub. With one visited flag
  per junction the ride closes the junctions round its drop-off hub while the docking time
  passes, so the final walk is rarely possible.

An empty heap: no journey of this search. As the model requires, walking only is always a
candidate too (``Journey.fallback`` says when the search itself found nothing). Riding edges
are SUMO edges (their node is the junction they end at), so legs are routes SUMO accepts, and
costs are the model's (:mod:`docs/MODEL.md`).
"""

from __future__ import annotations

import heapq
import itertools
import math
import time

import numpy as np

from ..hubs import HubState
from ..journey import Journey, Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s, side_pos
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


ARRIVED = -2  #: the node of a ride that reached the destination (``paper`` as published)


class PaperRouter(TablesOnDemand):
    """The study's modified Dijkstra on the full graph: ``paper`` as published (the destination
    reached in any mode), ``on_foot=True`` the ``paper-on-foot`` reading. A heuristic: see the
    module."""

    exact = False

    def __init__(self, network: Network, state: HubState, *, tables: HubTables | None = None,
                 on_foot: bool = False):
        self.name = "paper-on-foot" if on_foot else "paper"
        self.on_foot = on_foot
        self.net = network
        self.state = state
        self.graphs = FullGraphs(network, state)
        self._tables = tables
        self._rides: dict[Mode, tuple] = {}
        self._changed = state.watch()  # hubs whose stock or charge changed since a rebuild

    def _ride(self, mode: Mode):
        """The mode's riding graph and adjacency, rebuilt when stock or speeds change."""
        key = (self.net.speed_version, self.state.no_pick[mode].tobytes(),
               self.state.no_drop[mode].tobytes())
        got = self._rides.get(mode)
        if got is None or got[0] != key or self._changed[mode]:
            self._changed[mode].clear()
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
        ed = net.edge_index[destination.edge]
        cut_m = float(net.length_m[ed]) - destination.pos_m  # an arc into ed rides past D by it
        speed = {gi: net.ride_speed_mps(m)[ed] for gi, (m, _, _) in enumerate(graphs) if gi}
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
            if v == ARRIVED or (gi == 0 and v == dest):
                found = (cost, rec, v == ARRIVED)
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
                if gi and w == ed and not self.on_foot and lengths[arc] >= cut_m - 1e-9 \
                        and need - cut_m <= left + 1e-9:  # rides on to D and leaves it there
                    records.append((gi, arc, rec))
                    heapq.heappush(heap, (cost + a * (times[arc] - cut_m / speed[gi]),
                                          next(counter), gi, ARRIVED, trans, left - need + cut_m,
                                          False, len(records) - 1))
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
            if gi == 0 and W <= v < W + k:
                hub = v - W
            elif gi and v >= E + k:
                hub = v - E - k
            if hub is None:
                continue
            for gj in range(len(graphs)):
                if gj == gi:
                    continue
                if gj == 0:
                    w = W + hub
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
                           reason="heuristic: the search found no journey; walking only"
                           if found is None else "heuristic: may miss the optimum",
                           fallback=found is None)
        if found is None:
            return Journey(Status.NO_JOURNEY, algorithm=self.name, exact=False,
                           solve_ms=(time.perf_counter() - t0) * 1e3,
                           reason="the heap emptied: no feasible path found")
        cost, rec, arrived = found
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
        last = None
        if arrived:  # the last ride ends at D, its vehicle left there
            graph, arcs = legs.pop()
            last = self._ride_to_destination(graph, arcs, destination, cut_m)
        out = self.graphs.legs(legs, origin, destination) + ([last] if last else [])
        return found_journey(net, out, cost, self.name, False, t0,
                             reason="heuristic: may miss the optimum" if last is None else
                             "heuristic, as published: the vehicle is left at the destination")

    def _ride_to_destination(self, graph: LayerGraph, arcs: list[int], destination: Place,
                             cut_m: float) -> Leg:
        """The ride leg of ``arcs``, its last arc cut short at the destination."""
        net, a = self.net, np.asarray(arcs)
        seq = [int(e) for e in graph.edge[a] if e >= 0]
        edges = [e for n, e in enumerate(seq) if n == 0 or e != seq[n - 1]]
        hub = int(np.flatnonzero(graph.dep == int(graph.src[a[0]]))[0])
        dist = float(graph.length_m[a].sum()) - cut_m
        secs = float(graph.time_s[a].sum()) - cut_m / net.ride_speed_mps(graph.mode)[edges[-1]]
        return Leg(graph.mode, tuple(net.edge_ids[e] for e in edges),
                   side_pos(*self.graphs.sides[graph.mode], hub, edges[0]), destination.pos_m,
                   dist, secs, net.params[graph.mode].energy_wh(dist),
                   self.state.hubs[hub].id, None)

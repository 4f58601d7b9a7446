"""The exact range-constrained ride: the fastest ride between two hubs within a battery's range
(A* labelling with Pareto dominance on time and length, pruned by reverse lower bounds)."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
from scipy.sparse.csgraph import dijkstra

from ..modes import Mode
from ..network import Network
from ._common import _EPS, INF


def constrained_ride(net: Network, sides: dict, mode: Mode, a: int, b: int, budget_m: float):
    """Fastest ride a -> b of length <= budget: (time s, length m, edge path) or None.

    Exact A* labelling from both sides of a to either side of b: labels (time, length) at
    the end of an edge with Pareto dominance; reverse Dijkstra lower bounds on remaining
    time and length (the least over b's sides) prune the search; a label that reaches b
    queues its finished ride, which is the answer once nothing cheaper can follow."""
    graph, lgraph = net.ride_graph(mode), net.ride_length_graph(mode)
    time_e = net.edge_time_s(mode)
    edges, pos = sides[mode]
    ends = [(int(edges[b, s]), float(pos[b, s])) for s in (0, 1) if edges[b, s] >= 0]
    h_t, h_l = np.full(net.n_edges, INF), np.full(net.n_edges, INF)
    rev_t, rev_l = graph.T.tocsr(), lgraph.T.tocsr()
    for eb, pb in ends:
        lb = net.length_m[eb]
        h_t = np.minimum(h_t, dijkstra(rev_t, indices=eb) - time_e[eb] * (lb - pb) / lb)
        h_l = np.minimum(h_l, dijkstra(rev_l, indices=eb) - (lb - pb))
    counter = itertools.count()
    labels: dict[int, list[tuple[float, float]]] = {}
    heap: list[tuple] = []
    for t in (0, 1):
        ea, pa = int(edges[a, t]), float(pos[a, t])
        if ea >= 0 and math.isfinite(h_t[ea]):
            la = net.length_m[ea]
            t0, l0 = time_e[ea] * (la - pa) / la, la - pa
            heapq.heappush(heap, (t0 + h_t[ea], next(counter), t0, l0, ea, None, pa, None))
    # a label: (bound, tie, time, length, edge, parent, the position it left from on this
    # edge (None once it has left it), its finished ride (time, length) or None)
    while heap:
        _, _, t, length, e, parent, left_at, done = heapq.heappop(heap)
        node = (e, parent)
        if done is not None:
            path = []
            while node is not None:
                path.append(node[0])
                node = node[1]
            return (float(done[0]), float(done[1]), tuple(reversed(path)))
        for eb, pb in ends:  # b on this edge, ahead of the point the ride left from
            if e == eb and (left_at is None or pb >= left_at - _EPS):
                lb = net.length_m[eb]
                done_t, done_l = t - time_e[eb] * (lb - pb) / lb, length - (lb - pb)
                if done_l <= budget_m + _EPS:
                    heapq.heappush(heap, (done_t, next(counter), t, length, e, parent,
                                          None, (done_t, done_l)))
        lo, hi = graph.indptr[e], graph.indptr[e + 1]
        for nxt, w, lw in zip(graph.indices[lo:hi], graph.data[lo:hi], lgraph.data[lo:hi],
                              strict=True):
            nxt = int(nxt)
            nt, nl = t + w, length + lw
            if nl + h_l[nxt] > budget_m + _EPS or not math.isfinite(h_t[nxt]):
                continue
            front = labels.setdefault(nxt, [])
            if any(ft <= nt + _EPS and fl <= nl + _EPS for ft, fl in front):
                continue
            front[:] = [(ft, fl) for ft, fl in front if not (nt <= ft and nl <= fl)]
            front.append((nt, nl))
            heapq.heappush(heap, (nt + h_t[nxt], next(counter), nt, nl, nxt, node, None,
                                  None))
    return None

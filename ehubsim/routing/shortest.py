"""Many one-to-all shortest paths at once: the compiled Dijkstra of :mod:`.._kernels` over a
CSR graph, its sources split over threads (the kernel releases the GIL; scipy's does not)."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from .._kernels import dijkstra_rows, search_between

THREADS = max(1, min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                     else os.cpu_count() or 1))


def shortest_rows(graph: sp.csr_matrix, sources, pred: np.ndarray | None = None,
                  costs=None, limit: float = np.inf, threads: int = THREADS,
                  code: tuple[np.ndarray, int] | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """(dist, pred) of shape (len(sources), n), as ``scipy.sparse.csgraph.dijkstra(graph,
    indices=sources, return_predecessors=True, limit=limit)`` gives them (the same values
    where at most ``limit``: the tests compare); ``pred``, if given, is the int32 array the
    trees are written into. A 2-D ``sources`` gives each row several sources (negative: none)
    that start at ``costs`` (same shape): one search from both sides of a hub's street. The
    rows are split over ``threads``. ``code`` (per arc, what a tree keeps of it; the value
    kept where there is none) makes trees of something smaller than the predecessor node
    (:func:`tree_code`), in ``pred`` of the code's type."""
    n = graph.shape[0]
    sources = np.asarray(sources, dtype=np.int64)
    if sources.ndim == 1:
        sources = sources[:, None]
    costs = np.zeros(sources.shape) if costs is None else np.asarray(costs, dtype=float)
    dist = np.empty((sources.shape[0], n))
    if pred is None:
        pred = np.empty((sources.shape[0], n), dtype=np.int32)
    indptr = graph.indptr.astype(np.int32, copy=False)
    indices = graph.indices.astype(np.int32, copy=False)
    data = graph.data.astype(np.float64, copy=False)
    if code is None:  # each arc's source node: scipy's trees
        code = (np.repeat(np.arange(n, dtype=np.int32), np.diff(indptr)), -9999)
    arc_code, none = code

    def part(rows: slice) -> None:  # slices: views the kernel writes into
        dijkstra_rows(indptr, indices, data, sources[rows], costs[rows], dist[rows], pred[rows],
                      float(limit), arc_code, none)

    parts = [slice(int(p[0]), int(p[-1]) + 1)
             for p in np.array_split(np.arange(sources.shape[0]), threads) if p.size]
    if len(parts) <= 1:
        for p in parts:
            part(p)
    else:
        with ThreadPoolExecutor(len(parts)) as pool:
            list(pool.map(part, parts))
    return dist, pred


def tree_code(in_indptr: np.ndarray, in_order: np.ndarray) -> tuple[np.ndarray, int]:
    """A tree kept in the fewest bytes: per arc j of a CSR graph (arcs sorted by source then
    target), the rank of its source among the arcs into its target (``in_indptr``,
    ``in_order``: the arcs by target, as :meth:`Network.in_arcs` gives them), in the smallest
    unsigned type that holds every rank and one more value, the returned ``none``. On a street
    net a node has a handful of predecessors: one byte a node, where its index took four
    (the city's 1,000 hubs: 405 MiB of trees, 101 with it)."""
    rank = np.empty(in_order.size, dtype=np.int64)
    rank[in_order] = np.arange(in_order.size) - np.repeat(in_indptr[:-1], np.diff(in_indptr))
    most = int(rank.max(initial=0)) + 1
    dtype = next(t for t in (np.uint8, np.uint16, np.uint32) if most < np.iinfo(t).max)
    return rank.astype(dtype), int(np.iinfo(dtype).max)


def route_via_exits(net, mode, rest, exits) -> list[int] | None:
    """The fastest route (edge indices) from the current edge ``rest[0]`` to the last edge of
    ``rest`` that leaves through one of ``exits`` (other edges the vehicle's lane leads to) and
    does not take the arc ``rest[0] -> rest[1]`` it cannot (so it does not come back to the same
    lane end); None if there is none. A search from the exits that stops at the target
    (Dublin, 200 random rides: median 0.48 ms, where a whole tree toward the target took 1.9)."""
    graph = net.ride_graph(mode)
    here, target = int(rest[0]), int(rest[-1])
    row = slice(graph.indptr[here], graph.indptr[here + 1])
    arc = dict(zip(graph.indices[row].tolist(), graph.data[row].tolist(), strict=True))
    starts = np.array([e for e in exits if e in arc], dtype=np.int32)
    if not starts.size:
        return None
    data = graph.data.copy()
    data[row][graph.indices[row] == rest[1]] = np.inf
    n, m = graph.shape[0], graph.nnz + starts.size + 1
    pred = np.empty(n, dtype=np.int32)
    _, found = search_between(graph.indptr.astype(np.int32, copy=False),
                              graph.indices.astype(np.int32, copy=False), data, starts,
                              np.array([arc[e] for e in starts.tolist()]),
                              np.array([target], dtype=np.int32), np.zeros(1), np.inf, np.inf,
                              np.empty(n), pred, np.empty(m), np.empty(m, dtype=np.int32))
    if found < 0:
        return None
    path = [target]
    while pred[path[-1]] >= 0:
        path.append(int(pred[path[-1]]))
    return [here, *reversed(path)]


def _toward(nxt: np.ndarray, start: int, target: int) -> list[int]:
    """The path from ``start`` to ``target`` along a tree toward the target (``nxt``: each
    edge's next edge, from a Dijkstra on the reversed graph)."""
    path = [int(start)]
    while path[-1] != target:
        path.append(int(nxt[path[-1]]))
    return path


def faster_routes(net, mode, rides, delay=None, *, min_gain_s: float, min_share: float) -> dict:
    """Routes, under the network's current speeds, that beat the rest of rides under way.

    ``rides`` maps a key to (remaining edges, first the current one; slack m: how much longer the
    rest may get, by range); ``delay`` is :meth:`Network.delay_s` (computed if not given). A ride
    whose rest is at least ``min_gain_s`` slower than at free flow is looked at; it gets a new
    route (same last edge, current edge first) when that is faster by ``min_gain_s`` and by
    ``min_share`` of the rest, and no longer than it plus the slack. One Dijkstra per
    destination, on the reversed graph. Returns key -> edge indices."""
    graph, length = net.ride_graph(mode), net.ride_length_graph(mode)
    delay = net.delay_s(mode) if delay is None else delay
    slow: dict[int, list] = {}
    for key, (edges, slack) in rides.items():
        if len(edges) < 2 or float(delay[edges[1:]].sum()) < min_gain_s:
            continue  # an arc's time is its target edge's and a fixed junction crossing
        arcs = net.arc_positions(mode, edges)
        rest = float(graph.data[arcs].sum())
        slow.setdefault(int(edges[-1]), []).append(
            (key, edges, rest, float(length.data[arcs].sum()) + slack))
    out: dict = {}
    if not slow:
        return out
    back = graph.T.tocsr()  # e -> its predecessors, same weights: a tree toward a destination
    for target, asks in slow.items():
        wanted = [min(rest - min_gain_s, rest * (1 - min_share)) for _, _, rest, _ in asks]
        # bounded by the slowest acceptable answer: the search stops well short of the net
        dist, nxt = dijkstra(back, indices=target, limit=max(wanted), return_predecessors=True)
        for (key, edges, _, budget), want in zip(asks, wanted, strict=True):
            e = int(edges[0])
            if not dist[e] <= want:
                continue
            path = _toward(nxt, e, target)
            if float(length.data[net.arc_positions(mode, path)].sum()) <= budget:
                out[key] = path
    return out

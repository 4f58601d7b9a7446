"""Hub tables: what every hub-based router reads (the exact router and the study's heuristics).

Per layout, one multi-source Dijkstra from every hub over the walking junction graph gives hub ->
junction distances (so origin/destination -> hub is a gather per query) and the hub x hub
walking matrix W; per vehicle mode s, one Dijkstra by time from every hub (from both sides of
its street where it is two-way: :func:`._legs.hub_sides`) over the mode's edge graph gives the
fastest hub x hub times T_s. The range of a pickup hub a
(budget B_a = range of its best-charged free vehicle) is applied per row in R_s: a pair whose
fastest path fits keeps T_s; one whose shortest path (by length) does not fit is cut; the few in
between get an exact resource-constrained shortest path (A* labelling with Pareto dominance on
(time, distance), pruned by reverse lower bounds). Rows are recomputed when the hub's stock or
charge changes; a mode's whole table when live speeds change (grown ahead in a second thread:
:meth:`HubTables.prefetch_speeds`). Legs are rebuilt from the trees.
"""

from __future__ import annotations

import heapq
import itertools
import logging
import math
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from .._kernels import search_between
from ..hubs import HubState
from ..journey import Leg
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ._legs import hub_sides, side_pos
from .shortest import shortest_rows

log = logging.getLogger(__name__)

INF = math.inf
_EPS = 1e-9
_CHUNK = 64  # sources per block: (block x edges) distances at a time
_KEEP = 50_000  # walks kept per layout (places and pairs of places asked about again)


class _Recent(dict):
    """A dict that keeps its newest ``size`` entries: walking results, which never go stale
    (the walking net is fixed), for the places a run asks about again and again (the O-D
    places, the hubs travellers replan from)."""

    def __init__(self, size: int):
        super().__init__()
        self.size = max(int(size), 1)

    def put(self, key, value):
        if len(self) >= self.size:
            del self[next(iter(self))]
        self[key] = value
        return value


def _csr_min(src, dst, w, n) -> sp.csr_matrix:
    """CSR matrix keeping the smallest weight of duplicate arcs."""
    order = np.lexsort((w, dst, src))
    src, dst, w = src[order], dst[order], w[order]
    keep = np.ones(len(src), dtype=bool)
    keep[1:] = (src[1:] != src[:-1]) | (dst[1:] != dst[:-1])
    return sp.csr_matrix((w[keep], (src[keep], dst[keep])), shape=(n, n))


@dataclass
class _RideTable:
    """Precomputed riding data of one vehicle mode."""

    mode: Mode
    rows: np.ndarray        # hub indices offering the mode: the roots of the trees
    src_of_hub: np.ndarray  # hub index -> its row of tpred (-1 if not offered)
    loops: dict             # hub -> {side edge: (time, last edge) of the fastest return to it}
    tpred: np.ndarray       # (rows, edges) predecessor edges of each hub's fastest tree
    T: np.ndarray           # (k, k) fastest hub -> hub ride time, inf where impossible
    side: np.ndarray        # (k, k) the side (0 own edge, 1 the other) of b the fastest reaches
    R: np.ndarray           # (k, k) T with the range of each pickup hub's best vehicle applied
    pending: np.ndarray     # (k, k) bool: R still the lower bound T, the range not yet checked
    speed_version: int
    vmax: float
    fast_len: dict = field(default_factory=dict)  # (a, b) -> metres of the fastest ride


class HubTables:
    """Hub-rooted walking and riding tables of one layout, kept fresh with the hub state.

    Parameters
    ----------
    network : the network, with live edge speeds (see :meth:`Network.update_speeds`).
    state : live hub state; stock, charge and holds are read from it at every refresh.
    """

    #: lazy_range: check ranges only for the rides a journey uses (the exact router's tables)

    def __init__(self, network: Network, state: HubState, *, lazy_range: bool = False):
        self.net = network
        self.state = state
        self.lazy_range = lazy_range
        self.k = len(state.hubs)
        self.hub_ids = [h.id for h in state.hubs]
        self.h_edge = np.array([network.edge_index[h.edge] for h in state.hubs], dtype=np.int64)
        self.h_pos = np.array([h.pos_m for h in state.hubs], dtype=float)
        self.walk_speed = network.params[Mode.WALK].plan_speed_mps
        self._edge_m = network.walk_edge_m
        self.sides = {m: hub_sides(network, self.h_edge, self.h_pos, m) for m in VEHICLE_MODES}
        self._setup_walk()
        self.ride: dict[Mode, _RideTable] = {}
        self._special: dict[tuple[Mode, int, int], tuple[float, float, tuple[int, ...]]] = {}
        self._ride_legs: dict[Mode, dict[int, dict[int, Leg]]] = {}  # mode -> a -> b -> leg
        self._min_len_rows: dict[tuple[Mode, int], np.ndarray] = {}
        self._pool: _Prefetcher | None = None
        self._asked: dict[Mode, tuple[np.ndarray, np.ndarray]] = {}  # sent to the worker
        self._awaiting = False  # its answer not yet read
        self._grown: dict | None = None  # its answer: mode -> what _grow gives
        self._walk_buf: tuple | None = None  # direct_walk's search arrays, made on first use
        self._direct = _Recent(_KEEP)
        self._walk_legs = _Recent(_KEEP)
        self._place_walk = _Recent(_KEEP * 100 // max(self.k, 100))  # <= 40 MB of vectors
        for mode in VEHICLE_MODES:
            rows = np.array([i for i in range(self.k) if state.offers(i, mode)], dtype=np.int64)
            if rows.size:
                self.ride[mode] = self._setup_ride(mode, rows)
        self._seen = {m: state.version[m].copy() for m in VEHICLE_MODES}
        self._seen_changes = dict(state.changes)

    # ------------------------------------------------------------------ walking
    def _setup_walk(self) -> None:
        net, k = self.net, self.k
        J = net.n_nodes
        u, v, length = net.walk_arcs()
        o = self._edge_m  # every piece of a walk is (part of) one edge: each costs o more
        self._walk_graph = _csr_min(np.concatenate([u, v]), np.concatenate([v, u]),
                                    np.concatenate([length, length]) + o, J)
        hub_nodes = J + np.arange(k)
        hl = net.length_m[self.h_edge]
        src = np.concatenate([u, v, hub_nodes, hub_nodes])
        dst = np.concatenate([v, u, net.from_node[self.h_edge], net.to_node[self.h_edge]])
        w = np.concatenate([length, length, self.h_pos, hl - self.h_pos]) + o
        graph = _csr_min(src, dst, w, J + k)
        if k:
            dist, pred = shortest_rows(graph, hub_nodes)
        else:
            dist, pred = np.zeros((0, J + k)), np.zeros((0, J + k), dtype=np.int32)
        # metres from junction j to hub i, junction-major: a place reads two contiguous rows
        self._walk_at = np.ascontiguousarray(dist[:, :J].T)
        self._hub_walk_pred = pred
        self.W = self.walk_to_places(self.h_edge, self.h_pos).T.copy()  # W[i, j] metres
        np.fill_diagonal(self.W, 0.0)
        self._W_s = self.W / self.walk_speed

    def walk_to_places(self, edges: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """(n_places, k) walking metres between each place and each hub (planning metres:
        each edge walked costs :attr:`Network.walk_edge_m` more)."""
        net = self.net
        at = self._walk_at
        o = self._edge_m
        a = (pos + o)[:, None] + at[net.from_node[edges]]
        b = (net.length_m[edges] - pos + o)[:, None] + at[net.to_node[edges]]
        out = np.minimum(a, b)
        same = edges[:, None] == self.h_edge[None, :]
        if same.any():
            direct = np.abs(pos[:, None] - self.h_pos[None, :]) + o
            out = np.where(same, np.minimum(out, direct), out)
        return out

    def place_walk(self, edge: int, pos: float) -> np.ndarray:
        """Walking metres between the place (edge, pos) and every hub (kept; read-only)."""
        key = (edge, pos)
        w = self._place_walk.get(key)
        if w is None:
            w = self.walk_to_places(np.array([edge]), np.array([pos]))[0]
            w.flags.writeable = False
            self._place_walk.put(key, w)
        return w

    def place_leg(self, hub: int, edge: int, pos: float, toward_hub: bool) -> Leg:
        """The walk between the place (edge, pos) and a hub, toward the hub or from it (kept)."""
        key = (hub, edge, pos, toward_hub)
        leg = self._walk_legs.get(key)
        if leg is None:
            path = self.hub_walk_path(hub, edge, pos, toward_hub)
            metres = float(self.place_walk(edge, pos)[hub])
            h_id, h_pos = self.hub_ids[hub], self.h_pos[hub]
            leg = self._walk_legs.put(key, self.walk_leg(path, pos, h_pos, metres, None, h_id)
                                      if toward_hub else
                                      self.walk_leg(path, h_pos, pos, metres, h_id, None))
        return leg

    def hub_leg(self, a: int, b: int) -> Leg:
        """The walk from hub a to hub b (kept)."""
        key = (a, b)
        leg = self._walk_legs.get(key)
        if leg is None:
            path = self.hub_walk_path(b, int(self.h_edge[a]), self.h_pos[a], toward_hub=True)
            leg = self._walk_legs.put(key, self.walk_leg(path, self.h_pos[a], self.h_pos[b],
                                                         float(self.W[a, b]), self.hub_ids[a],
                                                         self.hub_ids[b]))
        return leg

    def hub_walk_path(self, hub: int, edge: int, pos: float, toward_hub: bool) -> list[int]:
        """Edge indices of the shortest walk between hub and the place (edge, pos)."""
        net = self.net
        if edge == self.h_edge[hub] and abs(pos - self.h_pos[hub]) <= self._walk_via_junction(
                hub, edge, pos) + _EPS:
            return [edge]
        at = self._walk_at
        ends = [(pos + at[net.from_node[edge], hub], int(net.from_node[edge])),
                (net.length_m[edge] - pos + at[net.to_node[edge], hub], int(net.to_node[edge]))]
        _, junction = min(ends)
        pred = self._hub_walk_pred[hub]
        nodes = [junction]
        J = net.n_nodes
        while pred[nodes[-1]] >= 0 and pred[nodes[-1]] < J:
            nodes.append(int(pred[nodes[-1]]))
        # nodes: place junction ... hub-side junction
        path = [edge] + [net.walk_edge_between(a, b) for a, b in itertools.pairwise(nodes)]
        path.append(int(self.h_edge[hub]))
        path = [e for n, e in enumerate(path) if n == 0 or e != path[n - 1]]
        return path[::-1] if toward_hub is False else path

    def _walk_via_junction(self, hub: int, edge: int, pos: float) -> float:
        net = self.net
        at = self._walk_at
        return float(min(pos + at[net.from_node[edge], hub],
                         net.length_m[edge] - pos + at[net.to_node[edge], hub]))

    def direct_walk(self, o: tuple[int, float], d: tuple[int, float], limit_m: float):
        """(metres, edge path) of the shortest walk from o to d where it is at most ``limit_m``
        long; else (inf, None) or a walk longer than the limit. Kept per pair of places (the
        walking net never changes): an exact walk for good, a miss with the limit searched to."""
        key = (o, d)
        hit = self._direct.get(key)  # (exact, searched to, metres, path)
        if hit is None or not (hit[0] or limit_m <= hit[1]):
            metres, path, found = self._search_walk(o, d, limit_m)
            if path is not None and metres <= limit_m:
                hit = self._direct.put(key, (True, INF, metres, tuple(path)))
            elif not found:  # nothing within the limit (but the walk along a shared edge)
                hit = self._direct.put(key, (False, limit_m, metres,
                                             None if path is None else tuple(path)))
            else:  # a walk found past the limit need not be the shortest: not kept
                return metres, path
        return hit[2], None if hit[3] is None else list(hit[3])

    def _search_walk(self, o: tuple[int, float], d: tuple[int, float], limit_m: float):
        net = self.net
        (eo, po), (ed, pd) = o, d
        best = INF
        path = None
        e_m = self._edge_m
        if eo == ed:
            best, path = abs(pd - po) + e_m, [eo]
        g = self._walk_graph
        if self._walk_buf is None:
            n, m = g.shape[0], g.indices.size + 3
            self._walk_buf = (g.indptr.astype(np.int32), g.indices.astype(np.int32), g.data,
                              np.empty(n), np.empty(n, dtype=np.int32), np.empty(m),
                              np.empty(m, dtype=np.int32))
        indptr, indices, data, dist, pred, heap_d, heap_v = self._walk_buf
        starts = np.array([net.from_node[eo], net.to_node[eo]], dtype=np.int32)
        ends = np.array([net.from_node[ed], net.to_node[ed]], dtype=np.int32)
        cost, end = search_between(indptr, indices, data, starts,
                                   np.array([po, net.length_m[eo] - po]) + e_m, ends,
                                   np.array([pd, net.length_m[ed] - pd]) + e_m, best,
                                   float(limit_m) if math.isfinite(limit_m) else INF,
                                   dist, pred, heap_d, heap_v)
        if end >= 0:
            best = float(cost)
            nodes = [int(ends[end])]
            while pred[nodes[-1]] >= 0:
                nodes.append(int(pred[nodes[-1]]))
            nodes.reverse()
            path = [eo] + [net.walk_edge_between(a, b)
                           for a, b in itertools.pairwise(nodes)] + [ed]
            path = [e for n, e in enumerate(path) if n == 0 or e != path[n - 1]]
        return best, path, end >= 0

    # ------------------------------------------------------------------- riding
    def _setup_ride(self, mode: Mode, rows: np.ndarray) -> _RideTable:
        net = self.net
        graph = net.ride_graph(mode)
        src_of_hub = np.full(self.k, -1, dtype=np.int64)
        src_of_hub[rows] = np.arange(rows.size)
        grown = self._take_prefetched(mode, rows, graph.data)
        T, side, loops, tpred = grown or self._grow(mode, rows, graph.data,
                                                    net.edge_time_s(mode))
        self._ride_legs[mode] = {}
        table = _RideTable(mode, rows, src_of_hub, loops, tpred, T, side, T.copy(),
                           np.zeros((self.k, self.k), dtype=bool), net.speed_version,
                           net.top_speed_mps(mode))
        for a in rows:
            self._apply_range(table, int(a))
        return table

    def _grow(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray, cost_e: np.ndarray):
        """(T, side, loops, trees) of ``mode`` for the hubs ``rows`` under arc times ``arc_w``
        and edge times ``cost_e``: the fastest hub x hub times and the side of the street they
        reach, each hub's fastest return to its sides' edges, and the predecessor edges of the
        fastest tree from each hub (rooted at both its sides). Reads only what never changes
        (the net's topology, the hubs' places), so the prefetch worker runs it on its own copy
        of these tables."""
        g = self.net.ride_graph(mode)
        graph = sp.csr_matrix((arc_w, g.indices, g.indptr), shape=g.shape)
        seeds, costs = self._starts(mode, rows, cost_e)
        T = np.full((self.k, self.k), INF)
        side = np.zeros((self.k, self.k), dtype=np.int8)
        loops: dict[int, dict] = {}
        trees = np.empty((rows.size, g.shape[0]), dtype=np.int32)
        for lo in range(0, rows.size, _CHUNK):
            hi = min(lo + _CHUNK, rows.size)
            dist, _ = shortest_rows(graph, seeds[lo:hi], trees[lo:hi], costs[lo:hi])
            vals, sides, back = self._pair_values(mode, rows[lo:hi], rows, dist, cost_e, arc_w)
            T[rows[lo:hi, None], rows] = vals
            side[rows[lo:hi, None], rows] = sides
            loops.update(zip(rows[lo:hi].tolist(), back, strict=True))
        T[rows, rows] = INF
        return T, side, loops, trees

    def _starts(self, mode: Mode, rows: np.ndarray, cost_e: np.ndarray):
        """(seeds, costs) of shape (len(rows), 2): each hub's side edges (-1: none) and the cost
        (``cost_e`` per edge) from its point to the end of each."""
        edges, pos = self.sides[mode]
        seeds = edges[rows]
        e = np.maximum(seeds, 0)
        length = self.net.length_m[e]
        costs = np.where(seeds >= 0, cost_e[e] * (length - np.nan_to_num(pos[rows])) / length,
                         0.0)
        return seeds, costs

    def _pair_values(self, mode, arows, cols, dist, cost_e, arc_w):
        """(values, sides, loops) from the hubs ``arows`` to the hubs ``cols`` of a cost (time
        or length: ``cost_e`` per edge, ``arc_w`` per arc), given ``dist`` (row per hub of
        ``arows``): the costs from its point to the end of every edge. Each b is reached on its
        cheaper side (its own on a tie); where b lies behind a on one of a's edges the ride goes
        once round the block, and loops[n] keeps, per such edge, (cost, predecessor edge) of
        the cheapest return to its end."""
        net = self.net
        edges, pos = self.sides[mode]
        ea, pa = edges[arows], pos[arows]
        best = np.full((len(arows), len(cols)), INF)
        side = np.zeros(best.shape, dtype=np.int8)
        loops: list[dict] = [{} for _ in arows]
        for s in (0, 1):
            eb = edges[cols, s]
            ok = eb >= 0
            e = np.maximum(eb, 0)
            pb = np.where(ok, pos[cols, s], 0.0)
            lb = net.length_m[e]
            end = cost_e[e] * (lb - pb) / lb
            val = dist[:, e] - end
            for t in (0, 1):
                back = ok & (eb == ea[:, t, None]) & (pb < pa[:, t, None] - _EPS)
                for n in np.flatnonzero(back.any(axis=1)):
                    edge = int(ea[n, t])
                    if edge not in loops[n]:
                        loops[n][edge] = self._loop_cost(mode, edge, dist[n], arc_w)
                    val[n] = np.where(back[n], loops[n][edge][0] - end, val[n])
            val[:, ~ok] = INF
            better = val < best
            best[better] = val[better]
            side[better] = s
        return best, side, loops

    def _loop_cost(self, mode, ea, dist_e, arc_w):
        """Cheapest return to the end of edge ea after leaving it: (cost, predecessor edge)."""
        indptr, src, arc = self.net.in_arcs(mode)
        preds, arcs = src[indptr[ea]:indptr[ea + 1]], arc[indptr[ea]:indptr[ea + 1]]
        if preds.size == 0:
            return INF, -1
        c = dist_e[preds] + arc_w[arcs]
        j = int(np.argmin(c))
        return float(c[j]), int(preds[j])

    def _apply_range(self, table: _RideTable, a: int) -> None:
        """Row a of R: T where the fastest path fits the best vehicle's range, else the exact
        constrained optimum (or inf). Pairs whose fastest path may not fit (time x top speed
        over the range) are ``pending`` until :meth:`_resolve`; with ``lazy_range`` they stay
        so, at their lower bound T, until a journey or a dock search uses them."""
        mode = table.mode
        legs = self._ride_legs.get(mode, {}).get(a, {})
        for key in [key for key in self._special if key[0] is mode and key[1] == a]:
            del self._special[key]
            legs.pop(key[2], None)  # a fastest ride's leg does not depend on the charge
        table.pending[a] = False
        soc = self.state.best_soc[mode][a]
        row = table.T[a].copy()
        budget = self.net.params[mode].range_m(soc) if soc >= 0 else 0.0
        if soc < 0 or budget <= 0:
            table.R[a] = INF
            return
        table.R[a] = row
        suspect = np.isfinite(row) & (row * table.vmax > budget + _EPS)
        table.pending[a] = suspect
        if not self.lazy_range:
            for b in np.flatnonzero(suspect):
                self._resolve(table, a, int(b))

    def _resolve(self, table: _RideTable, a: int, b: int) -> bool:
        """Settle a pending pair: T if the fastest path fits the range after all, inf if even
        the shortest does not, else the exact constrained optimum. True if R changed."""
        table.pending[a, b] = False
        mode = table.mode
        budget = self.net.params[mode].range_m(self.state.best_soc[mode][a])
        if self.path_length(table, a, b) <= budget + _EPS:
            return False
        self._ride_legs.get(mode, {}).get(a, {}).pop(b, None)
        if self._min_lengths(mode, a)[b] > budget + _EPS:
            table.R[a, b] = INF
            return True
        found = self._rcsp(mode, a, b, budget)
        table.R[a, b] = INF if found is None else found[0]
        if found is not None:
            self._special[(mode, a, b)] = found
        return True

    def path_length(self, table, a, b, *, fastest: bool = False) -> float:
        """Length (m) of the ride path from hub a to hub b: the range-constrained one where
        the fastest does not fit, or (``fastest``) always the fastest (kept with the table)."""
        if not fastest and (table.mode, a, b) in self._special:
            return self._metres(table.mode, a, b, self.fast_path(table, a, b))
        length = table.fast_len.get((a, b))
        if length is None:
            length = table.fast_len[(a, b)] = self._metres(
                table.mode, a, b, self.fast_path(table, a, b, fastest=True))
        return length

    def _metres(self, mode: Mode, a: int, b: int, edges) -> float:
        return self.net.ride_length(mode, edges, self.pos_on(mode, a, edges[0]),
                                    self.pos_on(mode, b, edges[-1]))

    def pos_on(self, mode: Mode, hub: int, edge: int) -> float:
        """Where ``hub`` is on ``edge``, one of its sides for ``mode``."""
        return side_pos(*self.sides[mode], hub, edge)

    def fast_path(self, table: _RideTable, a: int, b: int, *, fastest: bool = False):
        """Edge indices of the ride from hub a to hub b: the fastest (a's tree), unless the
        range binds and ``fastest`` is not set."""
        special = None if fastest else self._special.get((table.mode, a, b))
        if special is not None:
            return list(special[2])
        edges, pos = self.sides[table.mode]
        s = int(table.side[a, b])
        eb, pb = int(edges[b, s]), pos[b, s]
        end, tail = eb, []
        for t in (0, 1):
            if edges[a, t] == eb:
                if pb >= pos[a, t] - _EPS:
                    return [eb]
                end, tail = table.loops[a][eb][1], [eb]  # round the block back to it
        pred = table.tpred[table.src_of_hub[a]]
        path = [end]
        while pred[path[-1]] >= 0:
            path.append(int(pred[path[-1]]))
        path.reverse()
        return path + tail

    def _min_lengths(self, mode: Mode, a: int) -> np.ndarray:
        """Shortest ride length (m) from hub a to every hub, cached (lengths never change)."""
        key = (mode, a)
        if key not in self._min_len_rows:
            net = self.net
            graph = net.ride_length_graph(mode)
            seeds, costs = self._starts(mode, np.array([a]), net.length_m)
            dist = shortest_rows(graph, seeds, costs=costs)[0]
            cols = np.arange(self.k)
            vals = self._pair_values(mode, np.array([a]), cols, dist, net.length_m,
                                     graph.data)[0][0]
            vals[~np.array([self.state.offers(i, mode) for i in range(self.k)])] = INF
            self._min_len_rows[key] = vals
        return self._min_len_rows[key]

    def _rcsp(self, mode: Mode, a: int, b: int, budget_m: float):
        """Fastest ride a -> b of length <= budget: (time s, length m, edge path) or None.

        Exact A* labelling from both sides of a to either side of b: labels (time, length) at
        the end of an edge with Pareto dominance; reverse Dijkstra lower bounds on remaining
        time and length (the least over b's sides) prune the search; a label that reaches b
        queues its finished ride, which is the answer once nothing cheaper can follow."""
        net = self.net
        graph, lgraph = net.ride_graph(mode), net.ride_length_graph(mode)
        time_e = net.edge_time_s(mode)
        edges, pos = self.sides[mode]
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

    def prefetch_speeds(self, measured: np.ndarray) -> None:
        """Start growing every mode's tables for measured speeds the network will be given
        later (:meth:`Network.measured_speeds`), in a second thread, so that the rebuild
        after the speed update costs nothing here. A mode's are used only if its arc times are
        exactly the applied ones."""
        if not self.ride:
            return
        if self._pool is None:
            self._pool = _Prefetcher(self)
        if self._awaiting:  # an answer nobody took: drain it, keep in step
            self._receive()
        net = self.net
        jobs = [(mode, table.rows, net.arc_times(mode, measured), net.edge_time_s(mode, measured))
                for mode, table in self.ride.items()]
        if not self._pool.submit(jobs):
            self.close()  # no worker: these grow here, the next reading starts one anew
            return
        self._asked = {mode: (rows, arc_w) for mode, rows, arc_w, _ in jobs}
        self._awaiting = True

    def _receive(self) -> None:
        self._awaiting = False
        self._grown = self._pool.result() if self._pool is not None else None
        if self._grown is None:
            self.close()

    def _take_prefetched(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray):
        asked = self._asked.pop(mode, None)
        if asked is None:
            return None
        if self._awaiting:
            self._receive()
        grown = (self._grown or {}).pop(mode, None)
        if grown is None or not np.array_equal(asked[0], rows) \
                or not np.array_equal(asked[1], arc_w):
            return None
        return grown

    def close(self) -> None:
        """Stop the prefetch worker, if one was started."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None
        self._asked, self._awaiting, self._grown = {}, False, None

    # ---------------------------------------------------------------- freshness
    def refresh(self) -> None:
        """Bring precomputed tables up to date with hub state and live speeds."""
        for mode, table in self.ride.items():
            if table.speed_version != self.net.speed_version:
                self.ride[mode] = self._setup_ride(mode, table.rows)
                self._seen[mode] = self.state.version[mode].copy()
                self._seen_changes[mode] = self.state.changes[mode]
                continue
            if self.state.changes[mode] == self._seen_changes[mode]:
                continue  # no hub of the mode changed since the last look
            self._seen_changes[mode] = self.state.changes[mode]
            changed = np.flatnonzero(self.state.version[mode] != self._seen[mode])
            for a in changed:
                self._apply_range(table, int(a))
            self._seen[mode][changed] = self.state.version[mode][changed]

    # -------------------------------------------------------------------- query
    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        """The fastest ride from ``hub`` to another hub of ``mode`` with a free dock, within
        the range of a vehicle at ``soc``; None if there is none."""
        self.refresh()
        table = self.ride.get(mode)
        if table is None or table.src_of_hub[hub] < 0:
            return None
        budget = self.net.params[mode].range_m(soc)
        times = np.where(self.state.free_docks[mode] > 0, table.T[hub], INF)
        for b in np.argsort(times, kind="stable"):
            if not math.isfinite(times[b]):
                return None
            if table.pending[hub, b]:
                self._resolve(table, hub, int(b))
            if self.path_length(table, hub, int(b)) <= budget + _EPS:
                return self.ride_leg(mode, hub, int(b))
        return None

    # ------------------------------------------------------------ reconstruction
    def walk_leg(self, path, from_pos, to_pos, metres, from_hub, to_hub) -> Leg:
        """A walk over ``path`` whose planning length is ``metres``."""
        return Leg(Mode.WALK, tuple(self.net.edge_ids[e] for e in path), float(from_pos),
                   float(to_pos), self.net.walked_m(len(path), metres),
                   metres / self.walk_speed, 0.0, from_hub, to_hub)

    def ride_leg(self, mode: Mode, a: int, b: int) -> Leg:
        """The ride from hub a to hub b as the tables have it now (kept until row a or the
        mode's table is recomputed)."""
        legs = self._ride_legs[mode].setdefault(a, {})
        leg = legs.get(b)
        if leg is None:
            leg = legs[b] = self._make_ride_leg(mode, a, b)
        return leg

    def _make_ride_leg(self, mode: Mode, a: int, b: int) -> Leg:
        table = self.ride[mode]
        special = self._special.get((mode, a, b))
        if special is not None:
            time_s, metres, path = special
        else:
            path = self.fast_path(table, a, b)
            time_s = float(table.T[a, b])
            metres = self.path_length(table, a, b)
        net = self.net
        return Leg(mode, tuple(net.edge_ids[e] for e in path), self.pos_on(mode, a, path[0]),
                   self.pos_on(mode, b, path[-1]), metres, float(time_s),
                   net.params[mode].energy_wh(metres), self.hub_ids[a], self.hub_ids[b])


class HoldsTables:
    """The closed loop's calls of a router that holds :class:`HubTables` (``tables``): they go
    to the tables."""

    tables: HubTables

    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        return self.tables.nearest_dock(mode, hub, soc)

    def prefetch_speeds(self, measured: np.ndarray) -> None:
        self.tables.prefetch_speeds(measured)

    def close(self) -> None:
        self.tables.close()


class TablesOnDemand:
    """The closed loop's calls for a router that does not use the hub tables itself (the
    MILP, the full-graph Dijkstra): ``nearest_dock`` builds them on its first call."""

    net: Network
    state: HubState
    _tables: HubTables | None = None

    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        """As :meth:`HubTables.nearest_dock`: the fastest ride to a free dock in range."""
        if self._tables is None:
            self._tables = HubTables(self.net, self.state)
        return self._tables.nearest_dock(mode, hub, soc)

    def prefetch_speeds(self, measured: np.ndarray) -> None:
        """Nothing to grow ahead: each query builds its own graphs."""

    def close(self) -> None:
        if self._tables is not None:
            self._tables.close()


class _Prefetcher:
    """One thread that grows ride tables (:meth:`HubTables._grow`, which reads only what never
    changes) for the arc and edge times it is given, one job at a time. Its work is the
    compiled Dijkstra, which releases the GIL, so it runs on the other core while SUMO steps;
    being a thread, it forks nothing (it is safe in any process, a daemonic Dask worker's
    included) and ends with its process, however that dies. A job that fails or takes more
    than ``timeout_s`` is reported as None, and the tables grow in the caller."""

    def __init__(self, tables: HubTables, timeout_s: float = 120.0):
        from concurrent.futures import ThreadPoolExecutor

        self.tables = tables
        self.timeout_s = timeout_s
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="ehubsim-tables")
        self._job: Future | None = None

    def submit(self, jobs) -> bool:
        self._job = self._pool.submit(self._grow, jobs)
        return True

    def _grow(self, jobs) -> dict:
        return {mode: self.tables._grow(mode, rows, arc_w, cost_e)
                for mode, rows, arc_w, cost_e in jobs}

    def result(self):
        job, self._job = self._job, None
        try:
            return job.result(self.timeout_s) if job is not None else None
        except Exception:  # a timeout, or the job failed: the caller grows them itself
            log.warning("the table prefetch failed; the tables grow in the loop",
                        exc_info=True)
            return None

    def close(self) -> None:
        if self._job is not None:
            self._job.cancel()
        self._pool.shutdown(wait=False, cancel_futures=True)

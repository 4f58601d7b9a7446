"""Hub tables: what every hub-based router reads (the exact router and the study's heuristics).

Per layout, the walking tables (:mod:`.walking`: hub -> junction metres, the hub x hub walking
matrix W, walks between places); per vehicle mode s, one Dijkstra by time from every hub (from
both sides of its street where it is two-way: :func:`._legs.hub_sides`) over the mode's edge
graph gives the fastest hub x hub times T_s. The range of a pickup hub a (budget B_a = range of
its best-charged free vehicle) is applied per row in R_s: a pair whose fastest path fits keeps
T_s; one whose shortest path (by length) does not fit is cut; the few in between get an exact
resource-constrained shortest path (:mod:`.ranges`). Rows are recomputed when the hub's stock or
charge changes. When live speeds change, a mode's whole table is regrown, ahead, in a second
thread (:class:`Prefetch`). Eager tables wait for it. Lazy ones (the exact router's) do not:
until it lands every row is *stale*, R holds its free-flow times at the mode's pace (a lower
bound of any live ones), and a row is made exact only when a journey or a dock search would
use it (the query re-solves until every ride it takes is exact, so the journey is the one
eager tables give): copied from the worker if it has grown that row yet (it grows the rows
used most first), else grown here, only as far as the ride needs (a quarter beyond its lower
bound; the search's radius bounds the entries beyond it, which a later ride may grow
further). Legs are rebuilt from the trees.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from .._kernels import fastest_ride, ride_ranges, tree_path
from ..hubs import HubState
from ..journey import Leg
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ._common import _EPS, INF
from ._legs import hub_sides, side_pos
from .ranges import constrained_ride
from .shortest import THREADS, shortest_rows, tree_code
from .walking import WalkTables

log = logging.getLogger(__name__)

_CHUNK = 64  # sources per block: (block x edges) distances at a time


@dataclass
class _RideTable:
    """Precomputed riding data of one vehicle mode."""

    mode: Mode
    rows: np.ndarray        # hub indices offering the mode: the roots of the trees
    src_of_hub: np.ndarray  # hub index -> its row of tpred (-1 if not offered)
    loops: dict             # hub -> {side edge: (time, last edge) of the fastest return to it}
    tpred: np.ndarray       # (rows, edges) each hub's fastest tree: per edge, its predecessor
    #: as shortest.tree_code keeps it (its rank among the edge's predecessors)
    T: np.ndarray           # (k, k) fastest hub -> hub ride time, inf where impossible
    side: np.ndarray        # (k, k) the side (0 own edge, 1 the other) of b the fastest reaches
    R: np.ndarray           # (k, k) T with the range of each pickup hub's best vehicle applied
    pending: np.ndarray     # (k, k) bool: R still the lower bound T, the range not yet checked
    speed_version: int
    vmax: float
    #: a -> b -> (metres, edge indices, start and end position) of the fastest ride, as
    #: far as rides were asked for
    fastest: dict = field(default_factory=dict)
    #: rows grown on older speeds (lazy tables; R holds ``lower`` there), ``lower`` the times at
    #: free flow (no speed, no pace slower), and the edge times of the current speeds
    stale: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    lower: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    #: the mode's pace (every time scales with it), a hair under: ``lower`` x it bounds too
    scale: float = 1.0
    cost_e: np.ndarray = field(default_factory=lambda: np.zeros(0))
    #: how often each row was needed stale (halved at each reading): the worker's order
    uses: np.ndarray = field(default_factory=lambda: np.zeros(0))
    #: per row, how far (s) its search went (inf: all the way): T[a, b] is exact where it is
    #: at most radius[a] - endmax[b] (endmax: the most a hub's point lies short of its
    #: side's end, under the current speeds), and at least that elsewhere
    radius: np.ndarray = field(default_factory=lambda: np.zeros(0))
    endmax: np.ndarray = field(default_factory=lambda: np.zeros(0))
    growth: Growth | None = None  # the worker's growing of these speeds' rows, if any
    #: per row, the best vehicle's charge its ranges were applied with (nan: none yet): a stock
    #: change that leaves it (a vehicle docked below the best, a dock freed) leaves R as it is
    soc: np.ndarray = field(default_factory=lambda: np.zeros(0))


class Growth:
    """One mode's table as :meth:`HubTables._grow` grows it, its rows (positions in ``rows``)
    in ``order``, the first ``done`` of them finished: read by the loop while the prefetch
    worker is still at the rest."""

    def __init__(self, k: int, rows: np.ndarray, n_edges: int, order: np.ndarray | None = None,
                 threads: int = THREADS, dtype=np.int32):
        self.order = np.arange(rows.size) if order is None else order
        self.threads = threads  # the searches' threads (a worker nobody waits for takes one)
        self.rank = np.empty(rows.size, dtype=np.int64)
        self.rank[self.order] = np.arange(rows.size)
        self.T = np.full((k, k), INF)
        self.side = np.zeros((k, k), dtype=np.int8)
        self.loops: dict[int, dict] = {}
        self.trees = np.empty((rows.size, n_edges), dtype=dtype)  # (shortest.tree_code)
        self.done = 0
        self.cancelled = False  # its speeds were superseded: the worker stops after a block

    def has(self, i: int) -> bool:
        """Whether the row at position i of ``rows`` is grown."""
        return bool(self.rank[i] < self.done)

    def result(self):
        return self.T, self.side, self.loops, self.trees


class HubTables(WalkTables):
    """Hub-rooted walking and riding tables of one layout, kept fresh with the hub state.

    Parameters
    ----------
    network : the network, with live edge speeds (see :meth:`Network.update_speeds`).
    state : live hub state; stock, charge and holds are read from it at every refresh.
    """

    #: lazy: check ranges, and regrow rows after a speed change, only for the rides a journey
    #: or a dock search uses (the exact router's tables: :meth:`settle`)

    def __init__(self, network: Network, state: HubState, *, lazy: bool = False):
        self.state = state
        self.lazy = lazy
        WalkTables.__init__(
            self, network,
            np.array([network.edge_index[h.edge] for h in state.hubs], dtype=np.int64),
            np.array([h.pos_m for h in state.hubs], dtype=float), [h.id for h in state.hubs])
        self.sides = {m: hub_sides(network, self.h_edge, self.h_pos, m) for m in VEHICLE_MODES}
        self.ride: dict[Mode, _RideTable] = {}
        self._special: dict[tuple[Mode, int, int], tuple[float, float, tuple[int, ...]]] = {}
        self._special_of: dict[tuple[Mode, int], list[int]] = {}  # (mode, a) -> its b's
        self._ride_legs: dict[Mode, dict[int, dict[int, Leg]]] = {}  # mode -> a -> b -> leg
        self._min_len_rows: dict[tuple[Mode, int], np.ndarray] = {}
        #: per mode, what a tree keeps of each arc (the rank of its source among its target's
        #: predecessors) and of a node it does not reach: shortest.tree_code
        self.tree_code = {m: tree_code(*network.in_arcs(m)[::2]) for m in VEHICLE_MODES}
        self._prefetch = Prefetch()
        #: every mode's R in one (modes, k, k) array (in VEHICLE_MODES order): each table's R is
        #: a view of it, so the query kernel takes any mix of modes as one type
        self.R_all = np.full((len(VEHICLE_MODES), self.k, self.k), INF)
        for mode in VEHICLE_MODES:
            rows = np.array([i for i in range(self.k) if state.offers(i, mode)], dtype=np.int64)
            if rows.size:
                self.ride[mode] = self._setup_ride(mode, rows)
        self._changed = state.watch()  # hubs whose stock or charge changed since a refresh

    def prefetch_speeds(self, measured: np.ndarray,
                        pace: Mapping[Mode, float] | None = None) -> None:
        """Start growing every mode's tables for measured speeds (and paces) the network will
        be given later (:meth:`Network.update_speeds`), in a second thread, so that the
        rebuild after the speed update costs nothing here (:class:`Prefetch`)."""
        self._prefetch.ask(self, measured, pace, wait=not self.lazy)

    def close(self) -> None:
        """Stop the prefetch worker, if one was started."""
        self._prefetch.close()

    # ------------------------------------------------------------------- riding
    def _setup_ride(self, mode: Mode, rows: np.ndarray) -> _RideTable:
        net = self.net
        graph = net.ride_graph(mode)
        src_of_hub = np.full(self.k, -1, dtype=np.int64)
        src_of_hub[rows] = np.arange(rows.size)
        grown = self._prefetch.take(mode, rows, graph.data)
        T, side, loops, tpred = grown or self._grow(mode, rows, graph.data,
                                                    net.edge_time_s(mode))
        self._ride_legs[mode] = {}
        R = self.R_all[VEHICLE_MODES.index(mode)]
        R[:] = T
        table = _RideTable(mode, rows, src_of_hub, loops, tpred, T, side, R,
                           np.zeros((self.k, self.k), dtype=bool), net.speed_version,
                           net.top_speed_mps(mode))
        table.stale = np.zeros(self.k, dtype=bool)
        table.uses = np.zeros(self.k)
        table.radius = np.full(self.k, INF)
        table.endmax = np.zeros(self.k)
        table.soc = np.full(self.k, np.nan)
        if self.lazy and np.array_equal(graph.data, self._free_arcs(mode)):  # at free flow
            table.lower = T.copy()
        self._apply_ranges(table, rows)
        return table

    def _grow(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray, cost_e: np.ndarray,
              growth: Growth | None = None):
        """(T, side, loops, trees) of ``mode`` for the hubs ``rows`` under arc times ``arc_w``
        and edge times ``cost_e``: the fastest hub x hub times and the side of the street they
        reach, each hub's fastest return to its sides' edges, and the predecessor edges of the
        fastest tree from each hub (rooted at both its sides), grown into ``growth`` (in its
        order, block by block). Reads only what never changes (the net's topology, the hubs'
        places), so the prefetch worker runs it on its own copy of these tables."""
        g = self.net.ride_graph(mode)
        graph = sp.csr_matrix((arc_w, g.indices, g.indptr), shape=g.shape)
        seeds, costs = self._starts(mode, rows, cost_e)
        out = growth or Growth(self.k, rows, g.shape[0], dtype=self.tree_code[mode][0].dtype)
        for lo in range(0, rows.size, _CHUNK):
            if out.cancelled:
                break
            at = out.order[lo:lo + _CHUNK]
            whole = bool(at[-1] - at[0] == at.size - 1 and (np.diff(at) == 1).all())
            trees = out.trees[at[0]:at[-1] + 1] if whole else \
                np.empty((at.size, g.shape[0]), dtype=out.trees.dtype)
            self._grow_rows(mode, rows[at], rows, graph, seeds[at], costs[at], cost_e, out.T,
                            out.side, out.loops, trees, threads=out.threads)
            if not whole:
                out.trees[at] = trees
            out.T[rows[at], rows[at]] = INF
            out.done = lo + at.size
        return out.result()

    def _grow_rows(self, mode, arows, cols, graph, seeds, costs, cost_e, T, side, loops, trees,
                   limit: float = INF, threads: int = THREADS) -> np.ndarray:
        """The rows ``arows`` of T, side and loops, to the hubs ``cols``, from one Dijkstra per
        hub (started at ``seeds`` at ``costs``, as far as ``limit``) whose trees go to
        ``trees``; returns the distances."""
        dist, _ = shortest_rows(graph, seeds, trees, costs, limit, threads, self.tree_code[mode])
        vals, sides, back = self._pair_values(mode, arows, cols, dist, cost_e, graph.data)
        T[arows[:, None], cols] = vals
        side[arows[:, None], cols] = sides
        loops.update(zip(arows.tolist(), back, strict=True))
        return dist

    def _free_arcs(self, mode: Mode) -> np.ndarray:
        """Arc times at free flow: every edge at its fastest planning speed (a measured one
        may only be slower, bar edges whose limit is under the live floor), pace 1."""
        return self.net.arc_times(mode, np.full(self.net.n_edges, np.inf), 1.0)

    def _go_stale(self, table: _RideTable) -> None:
        """New speeds, lazily: every row stale, R at the free-flow lower bound."""
        mode, net = table.mode, self.net
        if table.lower.shape != table.T.shape:  # grown on live speeds: the free-flow times, once
            table.lower = self._grow(mode, table.rows, self._free_arcs(mode), net.edge_time_s(
                mode, np.full(net.n_edges, np.inf), 1.0))[0]
        rows = table.rows
        table.stale[rows] = True
        table.uses *= 0.5
        table.speed_version = net.speed_version
        table.scale = net.speeds.pace[mode] * (1.0 - 1e-12)
        table.cost_e = net.edge_time_s(mode)
        table.endmax = self._starts(mode, np.arange(self.k), table.cost_e)[1].max(axis=1)
        table.growth = self._prefetch.growth(mode, rows, net.ride_graph(mode).data)
        self._forget(mode)
        self._apply_ranges(table, rows)

    def _forget(self, mode: Mode) -> None:
        """Drop every leg, length and constrained ride kept for ``mode``'s rows."""
        self.ride[mode].fastest = {}
        self._ride_legs[mode] = {}
        self._special = {key: v for key, v in self._special.items() if key[0] is not mode}
        self._special_of = {key: v for key, v in self._special_of.items() if key[0] is not mode}

    def _adopt(self, table: _RideTable) -> None:
        """Take the whole table from the prefetch worker once it has grown every row for
        these speeds (it is not waited for)."""
        growth = table.growth
        if growth is None or growth.done < table.rows.size:
            return
        table.growth = None
        table.T, table.side, table.loops, table.tpred = growth.result()
        table.stale[:] = False
        table.radius[:] = INF
        self._forget(table.mode)
        self._apply_ranges(table, table.rows)

    def _fresh_row(self, table: _RideTable, a: int, b: int | None = None) -> None:
        """Make row a exact on the current speeds, all of it, or (given b) as far as the ride
        to b needs: the worker's row if it has grown it (the same values), else grown here as
        far as a quarter beyond the ride's lower bound (or half again the row's last search,
        if that was not far enough)."""
        mode = table.mode
        i = int(table.src_of_hub[a])
        growth = table.growth
        if table.stale[a]:
            table.uses[a] += 1
        if growth is not None and growth.has(i):
            table.T[a], table.side[a], table.tpred[i] = growth.T[a], growth.side[a], \
                growth.trees[i]
            table.loops[a] = growth.loops[a]
            table.radius[a] = INF
        else:
            limit = INF
            if b is not None:  # (at least a minute: hubs a few metres apart still get a row)
                limit = max(1.25 * (float(table.lower[a, b]) * table.scale
                                    + float(table.endmax[b])), 60.0)
                if not table.stale[a]:
                    limit = max(limit, 1.5 * float(table.radius[a]))
            arows = np.array([a])
            seeds, costs = self._starts(mode, arows, table.cost_e)
            dist = self._grow_rows(mode, arows, table.rows, self.net.ride_graph(mode), seeds,
                                   costs, table.cost_e, table.T, table.side, table.loops,
                                   table.tpred[i:i + 1], limit)
            # a search that ran out of nodes before its limit went all the way
            table.radius[a] = limit if np.any(np.isfinite(dist) & (dist > limit)) else INF
        table.T[a, a] = INF
        table.stale[a] = False
        table.fastest.pop(a, None)
        self._ride_legs[mode].pop(a, None)
        self._apply_ranges(table, [a])

    def settle(self, table: _RideTable, a: int, b: int) -> bool:
        """Make R[a, b] exact: grow row a (far enough) if it is stale or its search stopped
        short of b, check the range if it is pending. True if R[a, b] changed (a journey that
        used it must be solved again)."""
        before = table.R[a, b]
        while not self._exact(table, a, b):
            self._fresh_row(table, a, b)
        if table.pending[a, b]:
            self._resolve(table, a, b)
        return bool(table.R[a, b] != before)

    @staticmethod
    def _exact(table: _RideTable, a: int, b: int) -> bool:
        return not table.stale[a] and table.T[a, b] <= table.radius[a] - table.endmax[b]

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
            # a side that does not exist costs nothing here (it is inf below): inf - inf is no
            # value and numpy warned of it on every net with one-way streets for a mode
            end = np.where(ok, cost_e[e] * (lb - pb) / lb, 0.0)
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

    def _apply_ranges(self, table: _RideTable, rows) -> None:
        """Rows ``rows`` (ascending hub indices) of R: T where the fastest path fits the best
        vehicle's range, else the exact constrained optimum (or inf). Pairs whose fastest path
        may not fit (time x top speed over the range) are ``pending`` until :meth:`_resolve`;
        with ``lazy`` they stay so, at their lower bound T, until a journey or a dock search
        uses them. A stale row holds its lower bound, and a row whose search stopped short
        the bound its radius gives beyond it."""
        mode = table.mode
        rows = np.asarray(rows, dtype=np.int64)
        legs = self._ride_legs.get(mode, {})
        for a in rows.tolist():
            for b in self._special_of.pop((mode, a), ()):
                self._special.pop((mode, a, b), None)
                legs.get(a, {}).pop(b, None)  # a fastest ride's leg does not depend on charge
        p, soc = self.net.params[mode], self.state.best_soc[mode]
        ride_ranges(rows, table.T, table.lower, table.scale, table.stale, table.radius,
                    table.endmax, table.vmax, soc, p.reserve_soc, p.battery_wh,
                    p.energy_wh_per_km, _EPS, table.R, table.pending)
        table.soc[rows] = soc[rows]
        if not self.lazy:
            for i, b in np.argwhere(table.pending[rows]).tolist():
                self._resolve(table, int(rows[i]), int(b))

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
        found = constrained_ride(self.net, self.sides, mode, a, b, budget)
        table.R[a, b] = INF if found is None else found[0]
        if found is not None:
            self._special[(mode, a, b)] = found
            self._special_of.setdefault((mode, a), []).append(b)
        return True

    def path_length(self, table, a, b, *, fastest: bool = False) -> float:
        """Length (m) of the ride path from hub a to hub b: the range-constrained one where
        the fastest does not fit, or (``fastest``) always the fastest (kept with the table)."""
        special = None if fastest else self._special.get((table.mode, a, b))
        if special is not None:
            return self._metres(table.mode, a, b, special[2])
        return self._fastest(table, a, b)[0]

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
        return list(self._fastest(table, a, b)[1])

    def _fastest(self, table: _RideTable, a: int, b: int
                 ) -> tuple[float, tuple[int, ...], float, float]:
        """(metres, edge indices, start and end position) of the fastest ride from hub a to
        hub b, decoded from a's tree once while the row stands (a journey's range check and
        its leg both ask)."""
        row = table.fastest.setdefault(a, {})
        hit = row.get(b)
        if hit is None:
            mode, net = table.mode, self.net
            edges, pos = self.sides[mode]
            found, metres, ok, start, end = fastest_ride(
                table.tpred[table.src_of_hub[a]], self.tree_code[mode][1], *net.in_arcs(mode),
                net.ride_length_graph(mode).data, net.length_m, edges, pos, a, b,
                int(table.side[a, b]), _EPS)
            if ok:
                hit = row[b] = (float(metres), tuple(found.tolist()), float(start), float(end))
            else:  # b behind a on a's edge: round the block back to it
                eb = int(found[0])
                back = table.loops[a][eb][1]
                path = (eb,) if back < 0 else (*tree_path(
                    table.tpred[table.src_of_hub[a]], self.tree_code[mode][1],
                    *net.in_arcs(mode), back)[0].tolist(), eb)
                start, end = self.pos_on(mode, a, path[0]), self.pos_on(mode, b, path[-1])
                hit = row[b] = (net.ride_length(mode, path, start, end), path, start, end)
        return hit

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

    # ---------------------------------------------------------------- freshness
    def refresh(self) -> None:
        """Bring precomputed tables up to date with hub state and live speeds."""
        for mode, table in self.ride.items():
            if table.speed_version != self.net.speed_version:
                if self.lazy:
                    self._go_stale(table)
                    self._adopt(table)
                else:
                    self.ride[mode] = self._setup_ride(mode, table.rows)
                self._changed[mode].clear()  # every row had its ranges applied
                continue
            if table.growth is not None:
                self._adopt(table)
            changed = self._changed[mode]
            if changed:
                soc, applied = self.state.best_soc[mode], table.soc
                rows = [a for a in sorted(changed) if soc[a] != applied[a]]
                if rows:
                    self._apply_ranges(table, rows)
                changed.clear()

    # -------------------------------------------------------------------- query
    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        """The fastest ride from ``hub`` to another hub of ``mode`` with a free dock, within
        the range of a vehicle at ``soc``; None if there is none."""
        self.refresh()
        table = self.ride.get(mode)
        if table is None or table.src_of_hub[hub] < 0:
            return None
        if table.stale[hub] or table.radius[hub] < INF:
            self._fresh_row(table, hub)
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
            start, end = self.pos_on(mode, a, path[0]), self.pos_on(mode, b, path[-1])
        else:
            metres, path, start, end = self._fastest(table, a, b)
            time_s = float(table.T[a, b])
        net, ids = self.net, self.net.edge_ids
        return Leg(mode, tuple([ids[e] for e in path]), start, end, metres, float(time_s),
                   net.params[mode].energy_wh(metres), self.hub_ids[a], self.hub_ids[b])


class HoldsTables:
    """The closed loop's calls of a router that holds :class:`HubTables` (``tables``): they go
    to the tables."""

    tables: HubTables

    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        return self.tables.nearest_dock(mode, hub, soc)

    def prefetch_speeds(self, measured: np.ndarray,
                        pace: Mapping[Mode, float] | None = None) -> None:
        self.tables.prefetch_speeds(measured, pace)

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

    def prefetch_speeds(self, measured: np.ndarray,
                        pace: Mapping[Mode, float] | None = None) -> None:
        """Nothing to grow ahead: each query builds its own graphs."""

    def close(self) -> None:
        if self._tables is not None:
            self._tables.close()


class Prefetch:
    """The speed readings handed to the worker (:class:`_Prefetcher`, made on the first) and
    what it grew for them; the tables take a mode's only if its arc times are exactly the ones
    applied."""

    def __init__(self):
        self._pool: _Prefetcher | None = None
        self._asked: dict[Mode, tuple[np.ndarray, np.ndarray]] = {}  # sent to the worker
        self._growing: dict[Mode, Growth] = {}  # what it grows them into
        self._awaiting = False  # its answer not yet read
        self._grown: dict | None = None  # its answer: mode -> what HubTables._grow gives

    def ask(self, tables: HubTables, measured: np.ndarray,
            pace: Mapping[Mode, float] | None = None, *, wait: bool = True) -> None:
        """Start growing every mode's tables of ``tables`` for speeds (and paces; None: the
        current ones) the network will be given later (:meth:`Network.update_speeds`).
        Unless ``wait``, a worker still at the last job drops it after its current block
        (rows for speeds that no longer apply are of no use once these do), and this one
        follows: at the city (1,000 hubs) a job takes longer than the readings are apart."""
        if not tables.ride:
            return
        if self._awaiting and not wait and self._pool is not None and not self._pool.done():
            for growth in self._growing.values():
                growth.cancelled = True  # its rows grown so far stay readable
        elif self._awaiting:  # an answer nobody took: drain it, keep in step
            self._receive()  # (a failed one closes the worker)
        if self._pool is None:
            self._pool = _Prefetcher(tables)
        if not wait:
            self._grown = None  # lazy tables take their rows from the growths
        net = tables.net
        pace = pace or {}
        jobs = [(mode, table.rows, net.arc_times(mode, measured, pace.get(mode)),
                 net.edge_time_s(mode, measured, pace.get(mode)),
                 # the rows needed most often first (the order changes no value)
                 Growth(tables.k, table.rows, net.n_edges,
                        np.argsort(-table.uses[table.rows], kind="stable"),
                        THREADS if wait else 1, tables.tree_code[mode][0].dtype))
                for mode, table in tables.ride.items()]
        if not self._pool.submit(jobs):
            self.close()  # no worker: these grow in the loop, the next reading starts one anew
            return
        self._asked = {mode: (rows, arc_w) for mode, rows, arc_w, _, _ in jobs}
        self._growing = {job[0]: job[-1] for job in jobs}
        self._awaiting = True

    def growth(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray) -> Growth | None:
        """What the worker grows (or grew) ``mode``'s rows into, if it was asked for these
        rows and arc times; None if not (or it failed: then it is closed). The tables read its
        rows as they are done and, once all are, make its arrays their own (``_adopt``): the
        worker never writes a Growth again after its job, and a new job gets a new one."""
        asked = self._asked.get(mode)
        if self._awaiting and self._pool is not None and self._pool.done():
            self._receive()  # a failed job closes the worker, a finished one waits to be taken
        if asked is None or mode not in self._growing or not np.array_equal(asked[0], rows) \
                or not np.array_equal(asked[1], arc_w):
            return None
        return self._growing[mode]

    def _receive(self) -> None:
        self._awaiting = False
        self._grown = self._pool.result() if self._pool is not None else None
        if self._grown is None:
            self.close()

    def take(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray):
        """What the worker grew for ``mode`` if it was asked for these rows and arc times
        (waited for)."""
        asked = self._asked.pop(mode, None)
        self._growing.pop(mode, None)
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
        """Stop the worker, if one was started."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None
        self._asked, self._growing, self._awaiting, self._grown = {}, {}, False, None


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

    def done(self) -> bool:
        return self._job is None or self._job.done()

    def submit(self, jobs) -> bool:
        self._job = self._pool.submit(self._grow, jobs)
        return True

    def _grow(self, jobs) -> dict:
        return {mode: self.tables._grow(mode, rows, arc_w, cost_e, growth)
                for mode, rows, arc_w, cost_e, growth in jobs}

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

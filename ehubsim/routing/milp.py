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
D. Nothing is taken from the exact router.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass

import highspy
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from ..errors import SolverError
from ..hubs import HubState
from ..journey import Journey, Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s

INF = math.inf

_STATUS = {
    highspy.HighsModelStatus.kOptimal: Status.OK,
    highspy.HighsModelStatus.kInfeasible: Status.NO_JOURNEY,
    highspy.HighsModelStatus.kTimeLimit: Status.TIME_LIMIT,
    highspy.HighsModelStatus.kIterationLimit: Status.TIME_LIMIT,
    highspy.HighsModelStatus.kInterrupt: Status.TIME_LIMIT,
}


@dataclass
class LayerGraph:
    """One leg's graph: arcs with times and lengths, and where hubs, O and D sit in it.

    ``edge`` names the SUMO edge each arc travels on (for rebuilding legs); walking graphs set
    ``hub``, ``origin`` and ``dest``; riding graphs set ``dep``, ``arr`` and ``budget_m``.
    Node arrays hold -1 where a hub has no such node.
    """

    mode: Mode
    n: int
    src: np.ndarray
    dst: np.ndarray
    time_s: np.ndarray
    length_m: np.ndarray
    edge: np.ndarray
    hub: np.ndarray | None = None
    origin: int = -1
    dest: int = -1
    dep: np.ndarray | None = None
    arr: np.ndarray | None = None
    budget_m: np.ndarray | None = None

    def csr(self, weight, reverse=False) -> sp.csr_matrix:
        a, b = (self.dst, self.src) if reverse else (self.src, self.dst)
        order = np.lexsort((weight, b, a))
        a, b, w = a[order], b[order], weight[order]
        keep = np.ones(len(a), dtype=bool)
        keep[1:] = (a[1:] != a[:-1]) | (b[1:] != b[:-1])
        return sp.csr_matrix((w[keep] + 1e-12, (a[keep], b[keep])), shape=(self.n, self.n))


def _fits(pred, sink, src, dst, cost, n_arc, arc_copy, arc_local, live, walk, t_kind) -> bool:
    """Whether the relaxed shortest path (energy rows dropped) keeps every rental's budget."""
    nodes = [sink]
    while pred[nodes[-1]] >= 0:
        nodes.append(int(pred[nodes[-1]]))
    nodes.reverse()
    on_path = np.isin(src, nodes) & np.isin(dst, nodes)
    best: dict[tuple[int, int], int] = {}
    for c in np.flatnonzero(on_path):
        key = (int(src[c]), int(dst[c]))
        if key not in best or cost[c] < cost[best[key]]:
            best[key] = c
    used: dict[int, float] = {}
    budget: dict[int, float] = {}
    for u, v in itertools.pairwise(nodes):
        c = best[(u, v)]
        if c < n_arc:
            ci = int(arc_copy[c])
            graph = live[ci][1]
            if graph is not walk:
                used[ci] = used.get(ci, 0.0) + float(graph.length_m[arc_local[c]])
        else:
            enters = t_kind[c - n_arc][0]
            if enters is not None:
                ci, h = enters
                budget[ci] = float(live[ci][1].budget_m[h])
    return all(used[ci] <= budget.get(ci, 0.0) + 1e-9 for ci in used)


def _flow_path(used, src, dst, origin: int, sink: int) -> list[int]:
    """The origin -> sink path of a unit flow, each used arc followed at most once; zero-cost
    cycles the optimum may carry (hubs at one spot) are cut out, which keeps cost and budgets."""
    out: dict[int, list[int]] = {}
    for c in used:
        out.setdefault(int(src[c]), []).append(int(c))
    node, path, seen = origin, [], {origin: 0}
    while node != sink:
        if not out.get(node):
            raise SolverError("HiGHS returned a flow that does not reach the destination")
        c = out[node].pop()
        node = int(dst[c])
        if node in seen:  # a cycle back to a node of the path: drop it
            del path[seen[node]:]
            seen = {n: i for n, i in seen.items() if i <= seen[node]}
        else:
            path.append(c)
            seen[node] = len(path)
    return path


def solve_layered(walk: LayerGraph, rides: dict[Mode, LayerGraph], net: Network,
                  prefs: Preferences, *, upper_bound: float = INF, time_limit_s: float = 60.0,
                  incumbent=None):
    """Solve the layered MILP; returns (status, cost, legs as arc paths, solve info).

    ``legs`` is a list of (LayerGraph, [arc indices in travel order]) in journey order.
    ``incumbent()``, called only when the relaxation's optimum breaks a battery budget, gives
    the cost of some feasible journey: a tighter upper bound than walking."""
    L = prefs.max_transitions + 1
    modes = [m for m in VEHICLE_MODES if m in rides and prefs.allows(m)]
    copies: list[tuple[int, LayerGraph]] = []
    for layer in range(L):
        if layer == 0 or layer >= 2:
            copies.append((layer, walk))
        if 1 <= layer <= L - 2:
            copies.extend((layer, rides[m]) for m in modes)

    # ---------------------------------------------------------- columns
    live = [(layer, g) for layer, g in copies if g is walk or
            ((g.dep >= 0).any() and (g.arr >= 0).any())]
    offsets, n_nodes = {}, 0
    for layer, graph in live:
        offsets[(layer, id(graph))] = n_nodes
        n_nodes += graph.n
    sink = n_nodes
    n_nodes += 1
    src, dst, cost, copy_of, arc_of = [], [], [], [], []
    for copy_idx, (layer, graph) in enumerate(live):
        off = offsets[(layer, id(graph))]
        src.append(graph.src + off)
        dst.append(graph.dst + off)
        cost.append(prefs.factor(graph.mode) * graph.time_s)
        copy_of.append(np.full(graph.src.size, copy_idx))
        arc_of.append(np.arange(graph.src.size))
    n_arc = sum(x.size for x in src)
    t_src, t_dst, t_cost, t_kind = [], [], [], []  # kind: (entered copy, hub) / (left copy, hub)
    keys = {(layer, id(g)): i for i, (layer, g) in enumerate(live)}

    def add(a, b, c, enters=None, leaves=None):
        t_src.append(a)
        t_dst.append(b)
        t_cost.append(c)
        t_kind.append((enters, leaves))

    for ci, (layer, graph) in enumerate(live):
        off = offsets[(layer, id(graph))]
        if graph is walk:
            add(off + walk.dest, sink, 0.0)
            for m in modes:
                nxt = keys.get((layer + 1, id(rides[m])))
                if nxt is None:
                    continue
                for h in np.flatnonzero(rides[m].dep >= 0):
                    add(off + walk.hub[h], offsets[(layer + 1, id(rides[m]))] + rides[m].dep[h],
                        change_time_s(net, Mode.WALK, m), enters=(nxt, h))
            continue
        nxt_walk = (layer + 1, id(walk))
        for h in np.flatnonzero(graph.arr >= 0):
            a = off + graph.arr[h]
            if nxt_walk in offsets:
                add(a, offsets[nxt_walk] + walk.hub[h],
                    change_time_s(net, graph.mode, Mode.WALK), leaves=(ci, h))
            for m in modes:
                nxt = keys.get((layer + 1, id(rides[m])))
                if m is graph.mode or nxt is None or rides[m].dep[h] < 0:
                    continue
                add(a, offsets[(layer + 1, id(rides[m]))] + rides[m].dep[h],
                    change_time_s(net, graph.mode, m), enters=(nxt, h), leaves=(ci, h))
    src = np.concatenate([*src, np.array(t_src, dtype=np.int64)])
    dst = np.concatenate([*dst, np.array(t_dst, dtype=np.int64)])
    cost = np.concatenate([*cost, np.array(t_cost, dtype=float)])
    origin_row = offsets[(0, id(walk))] + walk.origin

    # ------------------------------------- exact preprocessing by bounds (see module doc)
    g = sp.csr_matrix((cost + 1e-12, (src, dst)), shape=(n_nodes, n_nodes))
    d_from, pred = dijkstra(g, indices=origin_row, return_predecessors=True)
    d_to = dijkstra(g.T.tocsr(), indices=sink)
    walk_only = d_from[offsets[(0, id(walk))] + walk.dest]
    ub = min(upper_bound, float(walk_only))
    arc_copy = np.concatenate(copy_of) if copy_of else np.zeros(0, dtype=np.int64)
    arc_local = np.concatenate(arc_of) if arc_of else np.zeros(0, dtype=np.int64)
    if np.isfinite(d_from[sink]) and _fits(pred, sink, src, dst, cost, n_arc, arc_copy,
                                           arc_local, live, walk, t_kind):
        # the relaxation's own optimum keeps every battery budget: it is an optimal journey,
        # so its cost bounds the MILP from above as tightly as from below
        ub = min(ub, float(d_from[sink]))
    elif incumbent is not None and np.isfinite(d_from[sink]):
        ub = min(ub, float(incumbent()))
    keep = d_from[src] + cost + d_to[dst] <= ub * (1 + 1e-9) + 1e-6
    cols = np.flatnonzero(keep)
    new_index = np.full(src.size, -1)
    new_index[cols] = np.arange(cols.size)
    src, dst, cost = src[cols], dst[cols], cost[cols]
    n_cols = cols.size

    # ---------------------------------------------------------- rows
    rows_i, rows_j, rows_v = [dst, src], [np.arange(n_cols)] * 2, [np.ones(n_cols),
                                                                  -np.ones(n_cols)]
    lower = np.zeros(n_nodes)
    upper = np.zeros(n_nodes)
    lower[origin_row] = upper[origin_row] = -1.0
    lower[sink] = upper[sink] = 1.0
    extra_lo, extra_hi = [], []
    r = n_nodes
    enter: dict[int, dict[int, list[int]]] = {}
    leave: dict[int, dict[int, list[int]]] = {}
    for t, (enters, leaves) in enumerate(t_kind):
        col = new_index[n_arc + t]
        if col < 0:
            continue
        if enters is not None:
            enter.setdefault(enters[0], {}).setdefault(enters[1], []).append(col)
        if leaves is not None:
            leave.setdefault(leaves[0], {}).setdefault(leaves[1], []).append(col)
    kept_arcs = cols[cols < n_arc]
    for ci, (_, graph) in enumerate(live):
        if graph is walk:
            continue
        mine = kept_arcs[arc_copy[kept_arcs] == ci]
        ent = enter.get(ci, {})
        idx = [new_index[mine]]
        val = [graph.length_m[arc_local[mine]]]
        for h, cs in ent.items():
            idx.append(np.array(cs))
            val.append(np.full(len(cs), -graph.budget_m[h]))
        idx = np.concatenate(idx)
        if idx.size:
            rows_i.append(np.full(idx.size, r))
            rows_j.append(idx)
            rows_v.append(np.concatenate(val))
            extra_lo.append(-INF)
            extra_hi.append(0.0)
            r += 1
        for h, cs in ent.items():
            out = leave.get(ci, {}).get(h)
            if out:
                both = np.array(cs + out)
                rows_i.append(np.full(both.size, r))
                rows_j.append(both)
                rows_v.append(np.ones(both.size))
                extra_lo.append(-INF)
                extra_hi.append(1.0)
                r += 1
    A = sp.csc_matrix((np.concatenate(rows_v), (np.concatenate(rows_i),
                                                np.concatenate(rows_j))), shape=(r, n_cols))
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n_cols, r
    lp.col_cost_ = cost
    lp.col_lower_ = np.zeros(n_cols)
    lp.col_upper_ = np.ones(n_cols)
    lp.row_lower_ = np.concatenate([lower, extra_lo])
    lp.row_upper_ = np.concatenate([upper, extra_hi])
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = A.indptr
    lp.a_matrix_.index_ = A.indices
    lp.a_matrix_.value_ = A.data
    lp.integrality_ = [highspy.HighsVarType.kInteger] * n_cols
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("time_limit", float(time_limit_s))
    h.setOptionValue("mip_rel_gap", 1e-9)
    h.setOptionValue("random_seed", 0)
    h.setOptionValue("threads", 1)
    if h.passModel(lp) != highspy.HighsStatus.kOk:
        raise SolverError("HiGHS rejected the model")
    h.run()
    model_status = h.getModelStatus()
    status = _STATUS.get(model_status)
    info = {"columns": n_cols, "columns_before_bounds": int(keep.size), "rows": r,
            "upper_bound": ub, "relaxed_lower_bound": float(d_from[sink])}
    if status is None:
        raise SolverError(f"HiGHS: {h.modelStatusToString(model_status)}")
    if status is not Status.OK:
        return status, INF, [], info
    x = np.asarray(h.getSolution().col_value) > 0.5
    objective = float(h.getInfo().objective_function_value)
    path = _flow_path(np.flatnonzero(x), src, dst, origin_row, sink)
    legs, current = [], None
    for c in path:
        orig = cols[c]
        if orig >= n_arc:
            current = None
            continue
        copy_idx, arc = int(arc_copy[orig]), int(arc_local[orig])
        graph = live[copy_idx][1]
        if current is None or current[0] != copy_idx:
            current = (copy_idx, graph, [])
            legs.append(current)
        current[2].append(arc)
    return status, objective, [(g, arcs) for _, g, arcs in legs], info


class MilpRouter:
    """The model solved as a MILP with HiGHS on the full network: an exact, independent check
    of the exact router, and the place to add constraints (money, energy objectives)."""

    name = "milp"
    exact = True

    def __init__(self, network: Network, state: HubState, *, time_limit_s: float = 60.0):
        self.net = network
        self.state = state
        self.time_limit_s = time_limit_s
        self._reduced = None
        self.incumbent_calls = 0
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
        walk = self.walk_graph(origin, destination)
        rides = {m: g for m in VEHICLE_MODES if prefs.allows(m)
                 and (g := self.ride_graph(m)) is not None}
        status, cost, legs, _ = solve_layered(walk, rides, self.net, prefs,
                                              upper_bound=upper_bound,
                                              time_limit_s=self.time_limit_s,
                                              incumbent=lambda: self._incumbent(origin,
                                                                                destination,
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
        """Cost of a feasible journey from the study's reduced MILP (a valid upper bound)."""
        from .reduction import ReducedMilpRouter

        if self._reduced is None:
            self._reduced = ReducedMilpRouter(self.net, self.state)
        journey = self._reduced.route(origin, destination, prefs)
        self.incumbent_calls += 1
        return journey.cost if journey.ok else INF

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

"""The layered MILP that the full-network MILP and the study's reduced MILP both solve.

A journey is one unit of flow through copies of leg graphs (:class:`LayerGraph`): walking
copies and one riding copy per allowed vehicle mode and leg, joined at hubs by mode-change arcs.
:func:`solve_layered` builds the model from the graphs it is given (the full network for
``milp``, the k + 2 node graph for ``milp-reduced``), prunes arcs by exact lower bounds and
solves it with HiGHS; the formulation is in :mod:`.milp`.
"""

from __future__ import annotations

import itertools
import logging
import math
import os
from dataclasses import dataclass, field

import highspy
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from ..errors import SolverError
from ..hubs import HubState
from ..journey import Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s, hub_sides, side_pos

log = logging.getLogger("ehubsim")

INF = math.inf

_STATUS = {
    highspy.HighsModelStatus.kOptimal: Status.OK,
    highspy.HighsModelStatus.kInfeasible: Status.NO_JOURNEY,
    highspy.HighsModelStatus.kTimeLimit: Status.TIME_LIMIT,
    highspy.HighsModelStatus.kIterationLimit: Status.TIME_LIMIT,
    highspy.HighsModelStatus.kInterrupt: Status.TIME_LIMIT,
}


_NONE = np.zeros(0, dtype=np.int64)  # a node array of a kind of graph that has none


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
    hub: np.ndarray = field(default_factory=lambda: _NONE)
    origin: int = -1
    dest: int = -1
    dep: np.ndarray = field(default_factory=lambda: _NONE)
    arr: np.ndarray = field(default_factory=lambda: _NONE)
    budget_m: np.ndarray = field(default_factory=lambda: np.zeros(0))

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
    for c in np.flatnonzero(on_path).tolist():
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
    node, seen = origin, {origin: 0}
    path: list[int] = []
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
                  incumbent=None, prune: bool = True, solver: str = "highs",
                  per_edge: bool = False):
    """Solve the layered MILP; returns (status, cost, legs as arc paths, solve info).

    ``per_edge``: the study's per-edge formulation instead (:mod:`.milp`, "Per-edge"): one copy
    of the walking graph and of each mode's, the changes between them at hubs counted against
    T_max by a row of their own.

    ``legs`` is a list of (LayerGraph, [arc indices in travel order]) in journey order.
    ``incumbent()``, called only when the relaxation's optimum breaks a battery budget, gives
    the cost of some feasible journey: a tighter upper bound than walking. ``prune=False``
    keeps every arc (no bound is applied): the model as the study solved it, for timing.
    ``solver="cbc"`` solves the same model with COIN-OR CBC (the binary PuLP ships), read from
    the MPS file HiGHS writes, for the study's solver comparison."""
    L = prefs.max_transitions + 1
    modes = [m for m in VEHICLE_MODES if m in rides and prefs.allows(m)]
    copies: list[tuple[int, LayerGraph]] = []
    for layer in range(L):
        if layer == 0 or layer >= 2:
            copies.append((layer, walk))
        if 1 <= layer <= L - 2:
            copies.extend((layer, rides[m]) for m in modes)
    step = 1  # a change leads to the next layer's copy; per edge, to the one copy of a mode
    if per_edge:
        copies = [(0, walk), *((0, rides[m]) for m in modes)] if L >= 3 else [(0, walk)]
        step = 0

    # ---------------------------------------------------------- columns
    live = [(layer, g) for layer, g in copies if g is walk or
            ((g.dep >= 0).any() and (g.arr >= 0).any())]
    offsets, n_nodes = {}, 0
    for layer, graph in live:
        offsets[(layer, id(graph))] = n_nodes
        n_nodes += graph.n
    sink = n_nodes
    n_nodes += 1
    src_l: list[np.ndarray] = []
    dst_l: list[np.ndarray] = []
    cost_l: list[np.ndarray] = []
    copy_of: list[np.ndarray] = []
    arc_of: list[np.ndarray] = []
    for copy_idx, (layer, graph) in enumerate(live):
        off = offsets[(layer, id(graph))]
        src_l.append(graph.src + off)
        dst_l.append(graph.dst + off)
        cost_l.append(prefs.factor(graph.mode) * graph.time_s)
        copy_of.append(np.full(graph.src.size, copy_idx))
        arc_of.append(np.arange(graph.src.size))
    n_arc = sum(x.size for x in src_l)
    t_src: list[int] = []
    t_dst: list[int] = []
    t_cost: list[float] = []
    t_kind: list[tuple] = []  # (entered copy, hub) / (left copy, hub)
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
                nxt = keys.get((layer + step, id(rides[m])))
                if nxt is None:
                    continue
                for h in np.flatnonzero(rides[m].dep >= 0).tolist():
                    add(off + walk.hub[h], offsets[(layer + step, id(rides[m]))]
                        + rides[m].dep[h], change_time_s(net, Mode.WALK, m), enters=(nxt, h))
            continue
        nxt_walk = (layer + step, id(walk))
        for h in np.flatnonzero(graph.arr >= 0).tolist():
            a = off + graph.arr[h]
            if nxt_walk in offsets:
                add(a, offsets[nxt_walk] + walk.hub[h],
                    change_time_s(net, graph.mode, Mode.WALK), leaves=(ci, h))
            for m in modes:
                nxt = keys.get((layer + step, id(rides[m])))
                if m is graph.mode or nxt is None or rides[m].dep[h] < 0:
                    continue
                add(a, offsets[(layer + step, id(rides[m]))] + rides[m].dep[h],
                    change_time_s(net, graph.mode, m), enters=(nxt, h), leaves=(ci, h))
    src = np.concatenate([*src_l, np.array(t_src, dtype=np.int64)])
    dst = np.concatenate([*dst_l, np.array(t_dst, dtype=np.int64)])
    cost = np.concatenate([*cost_l, np.array(t_cost, dtype=float)])
    origin_row = offsets[(0, id(walk))] + walk.origin

    # ------------------------------------- exact preprocessing by bounds (see module doc)
    g = sp.csr_matrix((cost + 1e-12, (src, dst)), shape=(n_nodes, n_nodes))
    d_from, pred = dijkstra(g, indices=origin_row, return_predecessors=True)
    d_to = dijkstra(g.T.tocsr(), indices=sink)
    walk_only = d_from[offsets[(0, id(walk))] + walk.dest]
    ub = min(upper_bound, float(walk_only)) if prune else INF
    arc_copy = np.concatenate(copy_of) if copy_of else np.zeros(0, dtype=np.int64)
    arc_local = np.concatenate(arc_of) if arc_of else np.zeros(0, dtype=np.int64)
    if prune and not per_edge and np.isfinite(d_from[sink]) and _fits(
            pred, sink, src, dst, cost, n_arc, arc_copy, arc_local, live, walk, t_kind):
        # the relaxation's own optimum keeps every battery budget: it is an optimal journey,
        # so its cost bounds the MILP from above as tightly as from below
        ub = min(ub, float(d_from[sink]))
    elif prune and incumbent is not None and np.isfinite(d_from[sink]):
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
    extra_lo: list[float] = []
    extra_hi: list[float] = []
    r = n_nodes
    enter: dict[int, dict[int, list[int]]] = {}
    leave: dict[int, dict[int, list[int]]] = {}
    for t, (enters, leaves) in enumerate(t_kind):
        col = int(new_index[n_arc + t])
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
        idx_l = [new_index[mine]]
        val = [graph.length_m[arc_local[mine]]]
        for h, cs in ent.items():
            idx_l.append(np.array(cs))
            val.append(np.full(len(cs), -graph.budget_m[h]))
        idx = np.concatenate(idx_l)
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
    if per_edge:  # T_max: the changes made, at most
        is_change = np.array([k != (None, None) for k in t_kind], dtype=bool)  # not D -> sink
        changes = new_index[n_arc:][is_change & (new_index[n_arc:] >= 0)]
        if changes.size:
            rows_i.append(np.full(changes.size, r))
            rows_j.append(changes)
            rows_v.append(np.ones(changes.size))
            extra_lo.append(-INF)
            extra_hi.append(float(prefs.max_transitions))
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
    hs = new_highs(time_limit_s, 1e-9)
    if hs.passModel(lp) != highspy.HighsStatus.kOk:
        raise SolverError("HiGHS rejected the model")
    info = {"columns": n_cols, "columns_before_bounds": int(keep.size), "rows": r,
            "upper_bound": ub, "relaxed_lower_bound": float(d_from[sink]), "solver": solver}
    if solver == "cbc":
        status, objective, x = _solve_cbc(hs, n_cols, time_limit_s)
        if status is not Status.OK:
            return status, INF, [], info
    else:
        hs.run()
        model_status = hs.getModelStatus()
        found = _STATUS.get(model_status)
        if found is None:
            raise SolverError(f"HiGHS: {hs.modelStatusToString(model_status)}")
        status = found
        if status is not Status.OK:
            return status, INF, [], info
        x = np.asarray(hs.getSolution().col_value) > 0.5
        objective = float(hs.getInfo().objective_function_value)
    path = _flow_path(np.flatnonzero(x), src, dst, origin_row, sink)
    legs: list[tuple[int, LayerGraph, list[int]]] = []
    current: tuple[int, LayerGraph, list[int]] | None = None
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


def _solve_cbc(h: highspy.Highs, n_cols: int, time_limit_s: float):
    """(status, objective, x > 0.5) of the model in ``h`` solved by CBC."""
    import subprocess
    import tempfile

    try:  # the CBC binary PuLP installs with its "cbc" extra
        import cbcbox
    except ImportError:
        raise SolverError("CBC needs the 'cbc' extra (pip install 'ehubsim[cbc]')") from None
    cbc = cbcbox.cbc_bin_path()
    with tempfile.TemporaryDirectory() as tmp:
        mps, sol = os.path.join(tmp, "model.mps"), os.path.join(tmp, "model.sol")
        h.writeModel(mps)
        try:
            subprocess.run([cbc, mps, "-sec", str(time_limit_s), "-ratio", "1e-9", "-solve",
                            "-solution", sol], capture_output=True, check=False,
                           timeout=time_limit_s + 60)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise SolverError(f"CBC did not run: {exc}") from None
        if not os.path.isfile(sol):
            raise SolverError("CBC wrote no solution")
        with open(sol) as fh:
            head = fh.readline()
            values = np.zeros(n_cols)
            for line in fh:
                parts = line.split()
                if len(parts) >= 3 and parts[1].startswith("c"):
                    values[int(parts[1][1:])] = float(parts[2])
    first = head.lower()
    if first.startswith("optimal"):
        return Status.OK, float(head.rsplit(maxsplit=1)[-1]), values > 0.5
    if "infeasible" in first:
        return Status.NO_JOURNEY, INF, None
    return Status.TIME_LIMIT, INF, None


def new_highs(time_limit_s: float, mip_rel_gap: float) -> highspy.Highs:
    """A HiGHS instance for one MILP: deterministic (seed 0, one thread), with these limits,
    that prints nothing unless ehubsim logs at INFO (``-v``), through its own option (HiGHS
    1.16 writes nothing before its options are set)."""
    verbose = log.isEnabledFor(logging.INFO)
    h = highspy.Highs()
    h.setOptionValue("output_flag", verbose)
    h.setOptionValue("time_limit", float(time_limit_s))
    h.setOptionValue("mip_rel_gap", float(mip_rel_gap))
    h.setOptionValue("random_seed", 0)
    h.setOptionValue("threads", 1)
    return h


class FullGraphs:
    """The leg graphs of the full network for one layout: one walking graph per query (with
    its origin and destination) and one riding graph per vehicle mode (with the live stock,
    docks and budgets), and the legs of a path through them. The MILP (``milp``) layers them;
    the study's modified Dijkstra (``paper``) searches them as one graph."""

    def __init__(self, network: Network, state: HubState):
        self.net = network
        self.state = state
        self.k = len(state.hubs)
        self.h_edge = np.array([network.edge_index[h.edge] for h in state.hubs], dtype=np.int64)
        self.h_pos = np.array([h.pos_m for h in state.hubs], dtype=float)
        u, v, cost = network.walk_arcs()
        self._walk_base = (u, v, cost, network.walk_arc_m, network.walk_arc_edge)
        self.sides = {m: hub_sides(network, self.h_edge, self.h_pos, m) for m in VEHICLE_MODES}

    def walk_graph(self, o: Place, d: Place) -> LayerGraph:
        net, k = self.net, self.k
        J = net.n_walk_nodes
        u, v, cost, metres, pair_edge = self._walk_base
        hub = J + np.arange(k)
        step_m = net.walk_edge_m  # each arc along (part of) an edge costs it more
        origin, dest = J + k, J + k + 1
        src, dst, lens, edges = [u, v], [v, u], [metres, metres], [pair_edge, pair_edge]
        costs = [cost, cost]  # planning metres: the base arcs' are the net's
        he, hp = self.h_edge, self.h_pos
        hl = net.length_m[he]
        for a, b in ((hub, net.walk_from[he]), (net.walk_from[he], hub)):
            src.append(a)
            dst.append(b)
            lens.append(hp)
            costs.append(hp + step_m)
            edges.append(he)
        for a, b in ((hub, net.walk_to[he]), (net.walk_to[he], hub)):
            src.append(a)
            dst.append(b)
            lens.append(hl - hp)
            costs.append(hl - hp + step_m)
            edges.append(he)
        extra = []  # (src, dst, length, edge) along one edge
        for i in range(k):
            for j in range(k):
                if i != j and he[i] == he[j]:
                    extra.append((hub[i], hub[j], abs(hp[i] - hp[j]), he[i]))
        eo, ed = net.edge_index[o.edge], net.edge_index[d.edge]
        extra += [(origin, int(net.walk_from[eo]), o.pos_m, eo),
                  (origin, int(net.walk_to[eo]), net.length_m[eo] - o.pos_m, eo),
                  (int(net.walk_from[ed]), dest, d.pos_m, ed),
                  (int(net.walk_to[ed]), dest, net.length_m[ed] - d.pos_m, ed)]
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
        costs.append(ex[:, 2] + step_m)
        edges.append(ex[:, 3].astype(np.int64))
        return LayerGraph(Mode.WALK, J + k + 2, np.concatenate(src).astype(np.int64),
                          np.concatenate(dst).astype(np.int64),
                          np.concatenate(costs) / net.params[Mode.WALK].plan_speed_mps,
                          np.concatenate(lens),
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
        pick = offered & state.pickable(mode) & (budget > 0)
        drop = offered & state.droppable(mode)
        dep = np.where(pick, E + np.arange(k), -1)
        arr = np.where(drop, E + k + np.arange(k), -1)
        src, dst, tim, lens, edges = [coo.row], [coo.col], [coo.data], [lgraph.data], \
            [coo.col]
        he, hp = self.sides[mode]  # (k, 2): both sides of a two-way street
        extra = []
        for a in np.flatnonzero(pick):
            for ea, pa in zip(he[a], hp[a], strict=True):
                if ea >= 0:
                    rest = net.length_m[ea] - pa
                    extra.append((dep[a], ea, rest / speed[ea], rest, ea))
        for b in np.flatnonzero(drop):  # across the junction and on to the hub's position
            for eb, pb in zip(he[b], hp[b], strict=True):
                for n in range(indptr[eb], indptr[eb + 1]) if eb >= 0 else ():
                    extra.append((int(pred[n]), arr[b], via_s[arc[n]] + pb / speed[eb],
                                  via_m[arc[n]] + pb, eb))
        for a in np.flatnonzero(pick):
            for b in np.flatnonzero(drop):
                for (ea, pa), (eb, pb) in itertools.product(zip(he[a], hp[a], strict=True),
                                                            zip(he[b], hp[b], strict=True)):
                    if a != b and ea >= 0 and ea == eb and pb >= pa:
                        extra.append((dep[a], arr[b], (pb - pa) / speed[ea], pb - pa, ea))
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

    def legs(self, legs, origin: Place, destination: Place) -> list[Leg]:
        """Legs from [(LayerGraph, [arc indices in travel order])] in journey order."""
        out = []
        ids = self.net.edge_ids
        hub_ids = [h.id for h in self.state.hubs]
        k = self.k
        for graph, arcs in legs:
            arcs = np.array(arcs)
            seq = [int(e) for e in graph.edge[arcs] if e >= 0]  # -1: across a junction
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
                sides = self.sides[graph.mode]
                out.append(Leg(graph.mode, tuple(ids[e] for e in edges),
                               side_pos(*sides, a, edges[0]), side_pos(*sides, b, edges[-1]),
                               dist, secs,
                               self.net.params[graph.mode].energy_wh(dist), hub_ids[a],
                               hub_ids[b]))
        return out

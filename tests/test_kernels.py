"""The compiled kernels against the numpy / scipy formulations they replace."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from ehubsim._kernels import exact_query, layered_query, pairwise_sum, tree_path
from ehubsim.modes import Mode, ModeParams
from ehubsim.routing.exact import ExactRouter
from ehubsim.routing.shortest import route_via_exits, shortest_rows, tree_code


@pytest.mark.parametrize("mode", [Mode.WALK, Mode.EBIKE, Mode.ECAR])
def test_compiled_dijkstra_equals_scipy_distances_and_trees(dublin_net, grid_net, mode):
    for net in (grid_net, dublin_net):
        graph = net.ride_graph(mode) if mode is not Mode.WALK else net.ride_length_graph(
            Mode.EBIKE)
        rng = np.random.default_rng(5)
        sources = rng.choice(graph.shape[0], min(40, graph.shape[0]), replace=False)
        dist, pred = shortest_rows(graph, sources)
        want, want_pred = dijkstra(graph, directed=True, indices=sources,
                                   return_predecessors=True)
        assert np.array_equal(dist, want)
        assert np.array_equal(pred, want_pred)


def test_compiled_dijkstra_from_two_seeds_equals_scipy_from_a_super_source(dublin_net):
    # both sides of a street at once: scipy from a new node joined to the two seeds by arcs
    # of their start costs gives the same distances (the super source's own column dropped)
    graph = dublin_net.ride_graph(Mode.EBIKE)
    n = graph.shape[0]
    rng = np.random.default_rng(8)
    seeds = rng.choice(n, (20, 2), replace=False)
    seeds[::4, 1] = -1  # a one-sided hub
    costs = rng.uniform(0.0, 30.0, seeds.shape)
    dist, pred = shortest_rows(graph, seeds, costs=costs)
    for r in range(seeds.shape[0]):
        ok = seeds[r] >= 0
        extra = sp.csr_matrix((costs[r][ok] + 1e-300, (np.zeros(ok.sum(), dtype=int),
                                                       seeds[r][ok] + 1)), shape=(n + 1, n + 1))
        big = extra + sp.csr_matrix((graph.data, graph.indices + 1,
                                     np.concatenate([[0], graph.indptr])), shape=(n + 1, n + 1))
        want = dijkstra(big, directed=True, indices=0)[1:]
        assert np.allclose(dist[r], want, rtol=0, atol=1e-9)
        for s in seeds[r][ok]:  # a seed is a root unless the other reaches it cheaper
            assert pred[r, s] == -9999 or dist[r, s] < costs[r][seeds[r] == s][0]
        reached = np.isfinite(dist[r]) & (pred[r] >= 0)
        w = np.asarray(graph[pred[r][reached], np.flatnonzero(reached)]).ravel()
        assert np.allclose(dist[r][pred[r][reached]] + w, dist[r][reached], atol=1e-9)


def _product(x, m, ready_from, scale, drop):
    """One layer's min-plus product over every hub, numpy's first argmin."""
    tot = x[:, None] + m
    val = tot.min(axis=0)
    arg = np.where(np.isfinite(val), tot.argmin(axis=0), -1)
    val = val * scale
    if drop is not None:
        val[~drop] = np.inf
    return val, arg, np.where(arg >= 0, ready_from[arg], -1)


def _plain_layered(wo_c, wd_c, rides, walk_s, pick, drop, alpha, aw, change, tmax, best):
    """The exact router's layered programme with every hub in every product and no bound:
    (cost, [(hub, arrival mode), ...]) of the first best journey, steps None if none beats
    ``best``."""
    k, n_modes = len(wo_c), len(rides) + 1
    arr, par, final = {0: wo_c}, {}, None
    for t in range(tmax):
        order = [m for m in range(1, n_modes) if m in arr] + ([0] if 0 in arr else [])

        def ready_for(s, order=order, arr=arr):
            r, rf = np.full(k, np.inf), np.full(k, -1)
            for m in order:
                if m != s:
                    c = arr[m] + change[m, s]
                    better = c < r
                    r[better], rf[better] = c[better], m
            return r, rf

        new = {}
        if t + 1 <= tmax - 1:
            for s in range(1, n_modes):
                r, rf = ready_for(s)
                r[~pick[s - 1]] = np.inf
                new[s] = _product(r / alpha[s - 1], rides[s - 1], rf, alpha[s - 1], drop[s - 1])
        r, rf = ready_for(0)
        if np.isfinite(r).any():
            c = r + wd_c
            h = int(np.argmin(c))
            if c[h] < best:
                best, final = c[h], (t, h, int(rf[h]))
            if t + 1 <= tmax - 2:
                new[0] = _product(r / aw, walk_s, rf, aw, None)
        new = {m: v for m, v in new.items() if np.isfinite(v[0]).any()}
        if not new:
            break
        arr = {m: v[0] for m, v in new.items()}
        par.update({(t + 1, m): (v[1], v[2]) for m, v in new.items()})
    if final is None:
        return best, None
    t, h, m = final
    steps = [(h, m)]
    for layer in range(t, 0, -1):
        hubs, modes = par[layer, m]
        h, m = int(hubs[h]), int(modes[h])
        steps.append((h, m))
    return best, steps[::-1]


def test_the_bounded_layered_query_is_the_plain_programme_ties_and_all():
    # the kernel skips hubs that cannot beat the best journey known or found as it goes, and
    # takes rows cheapest first: it must still return the same cost, and the same journey
    # among equally cheap ones, as the programme over every hub (small integer costs: ties)
    rng = np.random.default_rng(13)
    for _ in range(1500):
        k = int(rng.choice([1, 2, 5, 12, 40, 90]))
        n_rides = int(rng.integers(1, 4))
        scale = float(rng.choice([1.0, 7.5]))

        def costs(shape, p_inf, hi, scale=scale):
            c = rng.integers(0, hi, shape).astype(float) * scale
            c[rng.random(shape) < p_inf] = np.inf
            return c

        rides = tuple(costs((k, k), 0.2, 4) for _ in range(n_rides))
        walk_s = costs((k, k), 0.1, 6)
        wo_c, wd_c = costs(k, 0.15, 30), costs(k, 0.15, 30)
        pick = rng.random((n_rides, k)) < 0.8
        drop = rng.random((n_rides, k)) < 0.8
        alpha = rng.choice([0.5, 1.0, 1.5, 2.0], n_rides)
        aw = float(rng.choice([1.0, 1.2]))
        change = rng.integers(0, 3, (n_rides + 1, n_rides + 1)).astype(float) * scale
        tmax = int(rng.integers(0, 7))
        best = float(np.min(wo_c + wd_c)) if rng.random() < 0.8 else float(
            rng.integers(0, 12) * scale)
        args = (wo_c, wd_c, rides, walk_s, pick, drop, alpha, aw, change, tmax, best)
        par = (np.full((tmax + 1, n_rides + 1, k), -7, dtype=np.int64),
               np.full((tmax + 1, n_rides + 1, k), -7, dtype=np.int64))
        # the kernel takes every table in one array and the query's modes in it (a spare
        # table first, so that the indices are not 0..S-1)
        stacked = np.stack([np.zeros((k, k)), *rides])
        cost, layer, hub, mode = layered_query(
            wo_c, wd_c, stacked, np.arange(1, n_rides + 1, dtype=np.int64), *args[3:], *par)
        want_cost, want_steps = _plain_layered(*args)
        assert cost == want_cost
        if want_steps is None:
            assert layer == -1
            continue
        steps = ExactRouter._steps(layer, hub, mode, par, range(n_rides + 1))
        assert steps == want_steps


def test_the_query_set_up_in_the_kernel_is_the_numpy_set_up():
    # exact_query scales the walks, bounds walk-only and masks pickups and drop-offs from the
    # hub state's arrays itself: the same bits as the numpy it replaced, with the lower bound
    # taken over the hubs either place reaches (a hub neither reaches gave numpy a NaN)
    rng = np.random.default_rng(21)
    for _ in range(400):
        k = int(rng.choice([1, 3, 17, 60]))
        n_tables = 3
        ride_of = np.sort(rng.choice(n_tables, int(rng.integers(1, 4)), replace=False))
        rides = rng.uniform(0, 900, (n_tables, k, k))
        rides[rng.random(rides.shape) < 0.2] = np.inf
        walk_s = rng.uniform(0, 2000, (k, k))
        wo, wd = rng.uniform(0, 3000, k), rng.uniform(0, 3000, k)
        wo[rng.random(k) < 0.2] = np.inf
        wd[rng.random(k) < 0.2] = np.inf
        arrays = (np.where(rng.random((n_tables, k)) < 0.3, -1.0, rng.random((n_tables, k))),
                  rng.integers(0, 3, (n_tables, k)), rng.random((n_tables, k)) < 0.2,
                  rng.random((n_tables, k)) < 0.2)
        alpha = rng.choice([0.5, 1.0, 2.0], ride_of.size)
        aw, ws = float(rng.choice([1.0, 1.3])), float(rng.choice([1.2, 1.39]))
        change = rng.uniform(0, 60, (ride_of.size + 1, ride_of.size + 1))
        tmax = int(rng.integers(0, 6))
        shape = (tmax + 1, ride_of.size + 1, k)
        par = (np.zeros(shape, dtype=np.int64), np.zeros(shape, dtype=np.int64))
        got = exact_query(wo, wd, aw, ws, rides, ride_of, walk_s, arrays, alpha, change, tmax,
                          *par)
        pick = np.stack([(arrays[0][r] >= 0) & ~arrays[2][r] for r in ride_of])
        drop = np.stack([(arrays[1][r] > 0) & ~arrays[3][r] for r in ride_of])
        best = aw * float((wo + wd).min()) / ws
        want_par = (np.zeros(shape, dtype=np.int64), np.zeros(shape, dtype=np.int64))
        want = layered_query(aw * wo / ws, aw * wd / ws, rides, ride_of, walk_s, pick, drop,
                             alpha, aw, change, tmax, best, *want_par)
        assert got[:4] == want and got[4] == best
        reach = np.isfinite(wo) | np.isfinite(wd)
        assert got[5] == aw * float(np.abs(wo[reach] - wd[reach]).max(initial=0.0)) / ws
        assert np.array_equal(par[0], want_par[0]) and np.array_equal(par[1], want_par[1])


def test_the_compiled_point_to_point_search_finds_scipys_shortest_walk(dublin_net):
    """direct_walk against scipy's all-junction Dijkstra from both ends of the origin edge."""
    from ehubsim.hubs import HubState
    from ehubsim.routing.tables import HubTables

    net = dublin_net
    tables = HubTables(net, HubState([], net.params))
    rng = np.random.default_rng(8)
    walk = np.flatnonzero(net.main_component[Mode.WALK])
    for _ in range(60):
        eo, ed = (int(x) for x in rng.choice(walk, 2, replace=False))
        po, pd = (float(rng.uniform(0, net.length_m[e])) for e in (eo, ed))
        metres, path = tables.direct_walk((eo, po), (ed, pd), np.inf)
        starts = [net.from_node[eo], net.to_node[eo]]
        dist = dijkstra(tables._walk_graph, directed=True, indices=starts)
        want = min(c + dist[i, end] + e for i, c in enumerate((po, net.length_m[eo] - po))
                   for end, e in ((net.from_node[ed], pd), (net.to_node[ed],
                                                           net.length_m[ed] - pd)))
        assert np.isclose(metres, want, rtol=0, atol=1e-6)
        # the path is a walk of that length: consecutive edges meet at a junction
        ends = [{int(net.from_node[e]), int(net.to_node[e])} for e in path]
        assert all(a & b for a, b in itertools.pairwise(ends))
        assert path[0] == eo and path[-1] == ed
        if len(path) > 1:
            first = (ends[0] & ends[1]).pop()
            last = (ends[-1] & ends[-2]).pop()
            start = po if first == net.from_node[eo] else net.length_m[eo] - po
            end = pd if last == net.from_node[ed] else net.length_m[ed] - pd
            inner = sum(float(net.length_m[e]) for e in path[1:-1])
            assert np.isclose(start + inner + end, metres, rtol=0, atol=1e-6)
        # a limit below the walk finds nothing cheaper than the limit
        short, _ = tables.direct_walk((eo, po), (ed, pd), want * 0.5)
        assert short >= want - 1e-6 or not np.isfinite(short)


def test_kept_walks_answer_every_limit_as_a_fresh_search_would(dublin_net):
    """direct_walk keeps its answers per pair of places: asked again with limits in any
    order, it is the shortest walk wherever that is within the limit, and never reports one
    within the limit where none is (a miss kept for a small limit must not answer a larger one)."""
    from ehubsim.hubs import HubState
    from ehubsim.routing.tables import HubTables

    net = dublin_net
    tables = HubTables(net, HubState([], net.params))
    fresh = HubTables(net, HubState([], net.params))
    rng = np.random.default_rng(11)
    walk = np.flatnonzero(net.main_component[Mode.WALK])
    for _ in range(40):
        eo, ed = (int(x) for x in rng.choice(walk, 2, replace=False))
        if rng.random() < 0.2:
            ed = eo  # both on one edge: the walk along it is the start
        po, pd = (float(rng.uniform(0, net.length_m[e])) for e in (eo, ed))
        want, _, _ = fresh._search_walk((eo, po), (ed, pd), np.inf)
        for limit in rng.permutation([0.3, 0.9, 1.0 + 1e-9, 2.0, np.inf]) * want:
            metres, path = tables.direct_walk((eo, po), (ed, pd), limit)
            if want <= limit:
                assert np.isclose(metres, want, rtol=0, atol=1e-6)
                assert path[0] == eo and path[-1] == ed
            else:
                assert metres > limit


@pytest.mark.parametrize("mode", [Mode.EBIKE, Mode.ECAR])
def test_a_route_via_other_exits_is_the_fastest_that_avoids_the_blocked_arc(dublin_net, mode):
    """route_via_exits against scipy's Dijkstra toward the target on the reversed ride graph
    with the blocked arc taken out: the same cost, a route that is a chain of arcs, leaves by
    one of the exits and never takes the blocked arc."""
    net = dublin_net
    graph = net.ride_graph(mode)
    rng = np.random.default_rng(11)
    ok = np.flatnonzero(net.main_component[mode])
    checked = 0
    while checked < 40:
        here, target = (int(x) for x in rng.choice(ok, 2, replace=False))
        out = graph.indices[graph.indptr[here]:graph.indptr[here + 1]].tolist()
        if len(out) < 2:
            continue
        blocked, exits = out[0], out[1:]
        rest = [here, blocked, target]
        path = route_via_exits(net, mode, rest, exits)
        back = graph.T.tocsr(copy=True)
        lo, hi = back.indptr[blocked], back.indptr[blocked + 1]
        back.data[lo:hi][back.indices[lo:hi] == here] = np.inf
        dist = dijkstra(back, indices=target)
        want = min(graph[here, e] + dist[e] for e in exits)
        if not np.isfinite(want):
            assert path is None
            continue
        checked += 1
        assert path[0] == here and path[1] in exits and path[-1] == target
        arcs = list(itertools.pairwise(path))
        assert (here, blocked) not in arcs
        assert np.isclose(sum(graph[a, b] for a, b in arcs), want, rtol=1e-12, atol=1e-9)


def test_a_search_with_a_limit_is_exact_within_it(dublin_net):
    """Stopped once the nearest node left is beyond the limit: every distance up to it is the
    full search's (and its tree), every other node is farther."""
    graph = dublin_net.ride_graph(Mode.EBIKE)
    sources = np.random.default_rng(9).choice(graph.shape[0], 12, replace=False)
    full, full_pred = shortest_rows(graph, sources)
    for limit in (30.0, 200.0, 600.0):
        dist, pred = shortest_rows(graph, sources, limit=limit)
        near = full <= limit
        assert near.any() and (~near).any()
        assert np.array_equal(dist[near], full[near]) and np.array_equal(pred[near],
                                                                         full_pred[near])
        assert (dist[~near] > limit).all()  # tentative, or not reached (inf)


@pytest.mark.parametrize("mode", [Mode.EBIKE, Mode.ECAR])
def test_trees_kept_as_ranks_decode_to_scipys(dublin_net, mode):
    """A ride table's tree keeps, per edge, its predecessor's rank among the edge's (one byte
    on a street net): decoded through the net's in-arcs it is scipy's tree, node for node."""
    graph = dublin_net.ride_graph(mode)
    indptr, src, order = dublin_net.in_arcs(mode)
    code = tree_code(indptr, order)
    assert code[0].dtype == np.uint8 and code[1] == 255
    sources = np.random.default_rng(4).choice(graph.shape[0], 30, replace=False)
    _, ranks = shortest_rows(graph, sources, np.empty((30, graph.shape[0]), np.uint8),
                             code=code)
    _, want = dijkstra(graph, directed=True, indices=sources, return_predecessors=True)
    reached = ranks != code[1]
    assert np.array_equal(reached, want >= 0)
    v = np.nonzero(reached)[1]
    assert np.array_equal(src[indptr[v] + ranks[reached]], want[reached])
    ends = [np.random.default_rng(r).permutation(np.nonzero(reached[r])[0])[:5]
            for r in range(30)]
    assert sum(e.size for e in ends) > 100
    for r in range(30):  # a ride's edges, decoded by the compiled walk, are scipy's path
        for end in ends[r]:
            path = [int(end)]
            while want[r, path[-1]] >= 0:
                path.append(int(want[r, path[-1]]))
            edges, arcs = tree_path(ranks[r], code[1], indptr, src, order, end)
            assert edges.tolist() == path[::-1]
            assert np.array_equal(arcs, dublin_net.arc_positions(mode, path[::-1]))


def test_the_compiled_sum_has_numpys_bits():
    rng = np.random.default_rng(17)
    for n in [*range(0, 300), 511, 512, 1000, 1031, 4099]:
        a = rng.uniform(0, 300, n) * rng.choice([1e-3, 1.0, 1e3], n)
        assert pairwise_sum(a, 0, n) == a.sum()
        assert pairwise_sum(a, 3, max(n - 3, 0)) == a[3:].sum()


def _fastest_by_tree_walk(net, tables, table, a, b):
    """The fastest ride as HubTables had it before one compiled call made it: (metres, edges,
    b lies behind a on a's edge)."""
    mode = table.mode
    edges, pos = tables.sides[mode]
    indptr, src, at = net.in_arcs(mode)
    tree, none = table.tpred[table.src_of_hub[a]], tables.tree_code[mode][1]
    s = int(table.side[a, b])
    eb, pb = int(edges[b, s]), pos[b, s]
    path, behind = None, False
    for t in (0, 1):
        if edges[a, t] == eb:
            behind = pb < pos[a, t] - 1e-9
            path = (*tree_path(tree, none, indptr, src, at, table.loops[a][eb][1])[0].tolist(),
                    eb) if behind else (eb,)
            break
    if path is None:
        path = tuple(tree_path(tree, none, indptr, src, at, eb)[0].tolist())
    metres = net.ride_length(mode, path, tables.pos_on(mode, a, path[0]),
                             tables.pos_on(mode, b, path[-1]))
    return metres, path, behind


def test_a_fastest_ride_decoded_in_one_call_is_the_tree_walk_and_its_length(dublin_net):
    """HubTables._fastest decodes a ride's edges and metres in one compiled call: the same as
    walking the tree to b's side (round the block when b lies behind a on a's edge) and
    measuring the path with Network.ride_length, bit for bit."""
    from ehubsim.hubs import HubState, load_layout
    from ehubsim.routing.tables import HubTables

    from .conftest import ROOT

    net = dublin_net
    state = HubState(load_layout(ROOT / "hub_layouts" / "dublin_bikes_100.yaml", net),
                     net.params)
    tables = HubTables(net, state)
    kinds = {"along one edge": 0, "round the block": 0, "over junctions": 0}
    for mode in (Mode.EBIKE, Mode.ESCOOTER, Mode.ECAR):
        table = tables.ride[mode]
        edges = tables.sides[mode][0]
        finite = np.isfinite(table.T)
        same = finite & (edges[:, None, 0] == edges[None, :, 0])  # hubs on one edge
        pairs = np.argwhere(finite)
        some = pairs[np.random.default_rng(2).permutation(len(pairs))[:300]]
        for a, b in [*some.tolist(), *np.argwhere(same).tolist()]:
            metres, path, behind = _fastest_by_tree_walk(net, tables, table, a, b)
            got = tables._fastest(table, a, b)
            assert got == (metres, path, tables.pos_on(mode, a, path[0]),
                           tables.pos_on(mode, b, path[-1]))
            kinds["round the block" if behind else "along one edge" if len(path) == 1
                  else "over junctions"] += 1
    assert all(kinds.values()), kinds


def test_a_tree_code_widens_where_a_node_has_many_predecessors():
    """A node with 300 predecessors: ranks up to 299 do not fit a byte, so two are used."""
    n = 302
    rows = np.concatenate([np.arange(300), [300]])  # 0..299 -> 301, and 300 -> 0
    cols = np.concatenate([np.full(300, 301), [0]])
    graph = sp.csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    order = np.argsort(cols, kind="stable")
    indptr = np.concatenate([[0], np.cumsum(np.bincount(cols, minlength=n))])
    code = tree_code(indptr, order)
    assert code[0].dtype == np.uint16 and code[1] == 65535
    _, ranks = shortest_rows(graph, [300], np.empty((1, n), np.uint16), code=code)
    src = rows[order]
    assert src[indptr[301] + ranks[0, 301]] == 0 and src[indptr[0] + ranks[0, 0]] == 300
    assert tree_path(ranks[0], code[1], indptr, src, order, 301)[0].tolist() == [300, 0, 301]


def _ranges_numpy(rows, T, lower, scale, stale, radius, endmax, vmax, budget, eps):
    """HubTables._apply_ranges as numpy had it: (R rows, pending rows)."""
    T = T[rows]
    R = T.copy()
    suspect = np.isfinite(T) & (T * vmax > budget[:, None] + eps)
    st = stale[rows]
    R[st] = lower[rows[st]] * scale
    suspect[st] = False
    short = ~st & (radius[rows] < np.inf)
    bound = radius[rows[short], None] - endmax
    far = ~(T[short] <= bound)
    R[short] = np.where(far, np.maximum(lower[rows[short]] * scale, bound), R[short])
    suspect[short] &= ~far
    dead = ~(budget > 0)
    R[dead] = np.inf
    suspect[dead] = False
    return R, suspect


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_compiled_ranges_equal_numpys(seed):
    """Rows stale, short (a search that stopped at its radius), dead (no charge) and plain,
    with unreachable pairs: the compiled pass writes the numpy version's R and pending."""
    from ehubsim._kernels import ride_ranges

    rng = np.random.default_rng(seed)
    k = 40
    T = rng.uniform(10.0, 900.0, (k, k))
    T[rng.random((k, k)) < 0.1] = np.inf
    lower = T * rng.uniform(0.5, 1.0, (k, k))
    stale = rng.random(k) < 0.3
    radius = np.where(rng.random(k) < 0.4, rng.uniform(100.0, 600.0, k), np.inf)
    endmax = rng.uniform(0.0, 20.0, k)
    rows = np.sort(rng.choice(k, 25, replace=False))
    best_soc = rng.uniform(0.0, 1.0, k)
    best_soc[::7] = -1.0  # no vehicle
    best_soc[1::9] = 0.05  # under the reserve
    reserve, battery, wh_per_km = 0.1, 400.0, 12.0
    params = ModeParams(6.0, wh_per_km, battery, "bicycle", 0.0, 0.0, reserve, 0.0)
    budget = np.array([params.range_m(x) if x >= 0 else 0.0 for x in best_soc[rows].tolist()])
    R = np.full((k, k), -1.0)
    pending = np.zeros((k, k), dtype=bool)
    ride_ranges(rows, T, lower, 0.97, stale, radius, endmax, 8.0, best_soc, reserve, battery,
                wh_per_km, 1e-9, R, pending)
    want_R, want_p = _ranges_numpy(rows, T, lower, 0.97, stale, radius, endmax, 8.0, budget,
                                   1e-9)
    assert np.array_equal(R[rows], want_R) and np.array_equal(pending[rows], want_p)
    assert pending[rows].any() and np.isinf(R[rows]).any()
    others = np.setdiff1d(np.arange(k), rows)
    assert (R[others] == -1.0).all()  # rows not asked for are left alone

"""Compiled kernels (numba): min-plus products (the inner loops of the placement labels, the
router's query) and Dijkstra searches.

A min-plus product over a few hundred hubs for a few hundred O-D pairs is millions of
additions; numpy would allocate a (pairs x rows x hubs) temporary for it, a compiled loop
needs none and skips every row whose partial cost already reaches the pair's bound.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

INF = math.inf


@njit(cache=True, nogil=True)
def minplus(x, tx, rows, m, tm, bound, out, tout):  # pragma: no cover - compiled
    """out[q, b] = min over a in ``rows`` with x[q, a] < bound[q] of x[q, a] + m[a, b], and
    tout[q, b] = tx[q, a*] + tm[a*, b] of the first minimising a (the time beside the cost)."""
    n_pairs, k = out.shape
    for q in range(n_pairs):
        o = out[q]
        to = tout[q]
        for b in range(k):
            o[b] = INF
            to[b] = INF
        lim = bound[q]
        for a in rows:
            c = x[q, a]
            if c >= lim:
                continue
            t = tx[q, a]
            ma = m[a]
            tma = tm[a]
            for b in range(k):
                v = c + ma[b]
                if v < o[b]:
                    o[b] = v
                    to[b] = t + tma[b]


@njit(cache=True, nogil=True)
def pair_gains(start, tstart, mid, tmid, end, tend, cur, tcur, walk, twalk, weight, kind,
               allowed, out):  # pragma: no cover - compiled
    """Objective gain of opening both hubs a and b, from one-rental journeys a -> b only:
    out[a, b] = sum over pairs q of weight[q] * (value(new) - value(current)), where new is
    the cheapest over modes s of start[s, q, a] + mid[s, a, b] + end[s, q, b] when that is
    below the pair's current cost. ``kind``: 0 cost saved, 1 vehicle share, 2 time saved."""
    n_modes, n_pairs, k = start.shape
    out[:, :] = 0.0
    for q in range(n_pairs):
        c0 = cur[q]
        used = c0 < walk[q] - 1e-9
        if kind == 0:
            v0 = walk[q] - c0
        elif kind == 1:
            v0 = 1.0 if used else 0.0
        else:
            v0 = twalk[q] - tcur[q] if used else 0.0
        for a in range(k):
            if not allowed[a]:
                continue
            reach = INF
            for s in range(n_modes):
                reach = min(reach, start[s, q, a])
            if reach >= c0:
                continue
            for b in range(k):
                if not allowed[b]:
                    continue
                best = INF
                best_t = INF
                for s in range(n_modes):
                    c = start[s, q, a] + mid[s, a, b] + end[s, q, b]
                    if c < best:
                        best = c
                        best_t = tstart[s, q, a] + tmid[s, a, b] + tend[s, q, b]
                if best < c0 - 1e-9:
                    if kind == 0:
                        g = walk[q] - best
                    elif kind == 1:
                        g = 1.0
                    else:
                        g = twalk[q] - best_t
                    out[a, b] += weight[q] * (g - v0)


SLACK = 1e-6  # s: a bound from a journey found is raised by this, far above rounding


@njit(cache=True, nogil=True)
def minplus_rows(x, rows, lo, hi, m, out, arg, cols, n_cols):  # pragma: no cover - compiled
    """out[b] = min(out[b], x[a] + m[a, b]) for a in rows[lo:hi] (any order) and b in
    cols[:n_cols] (every b when n_cols is m's width); arg[b] the smallest minimising a, so
    that the rows may come cheapest first and still give numpy's first argmin."""
    k = out.shape[0]
    for i in range(lo, hi):
        a = rows[i]
        c = x[a]
        ma = m[a]
        if n_cols == k:
            for b in range(k):
                v = c + ma[b]
                if v < out[b] or (v == out[b] and a < arg[b]):
                    out[b] = v
                    arg[b] = a
        else:
            for j in range(n_cols):
                b = cols[j]
                v = c + ma[b]
                if v < out[b] or (v == out[b] and a < arg[b]):
                    out[b] = v
                    arg[b] = a


@njit(cache=True, nogil=True)
def _expand(ready, x, m, bound, lb, out, arg, scale, end, drop, use_end, cols, n_cols
            ):  # pragma: no cover - compiled
    """One layer's min-plus product out = x (x) m over the hubs with ready + lb < bound (lb: a
    lower bound on what follows), cheapest first. With ``use_end``, after 4, 8, 16, ... rows
    the journeys that end at the arrivals found so far (out * scale + end, where ``drop``)
    tighten the bound, and the rows left that cannot beat it are skipped. Returns the bound."""
    k = out.shape[0]
    for b in range(k):
        out[b] = INF
        arg[b] = -1
    n = 0
    for b in range(k):
        if ready[b] + lb < bound:
            n += 1
    if n == 0:
        return bound
    rows = np.empty(n, dtype=np.int64)
    key = np.empty(n)
    n = 0
    for b in range(k):
        if ready[b] + lb < bound:
            rows[n] = b
            key[n] = ready[b]
            n += 1
    rows = rows[np.argsort(key, kind="mergesort")]
    lo = 0
    step = 4
    while lo < n and ready[rows[lo]] + lb < bound:
        hi = min(n, lo + step)
        while hi > lo + 1 and ready[rows[hi - 1]] + lb >= bound:
            hi -= 1
        minplus_rows(x, rows, lo, hi, m, out, arg, cols, n_cols)
        lo = hi
        step *= 2
        if use_end:
            for j in range(n_cols):
                b = cols[j] if n_cols < k else j
                if drop[b]:
                    c = out[b] * scale + end[b]
                    if c + SLACK < bound:
                        bound = c + SLACK
    return bound


@njit(cache=True, nogil=True)
def layered_query(wo_c, wd_c, rides, ride_of, walk_s, pick, drop, alpha, aw, change, tmax,
                  best, par_hub, par_mode):  # pragma: no cover - compiled
    """The exact router's layered programme for one query (``routing/exact.py`` documents
    it). Mode 0 is walking, 1..S the vehicle modes whose R tables are ``rides[ride_of[s - 1]]``
    (one (modes, k, k) array and the query's modes in it, so that every mix of modes is one
    compiled function, not one per number of modes); ``change``
    (S+1, S+1) the change times. Parents go to ``par_hub``/``par_mode`` (layer, mode, hub).
    Returns (best cost, layer, hub, arrival mode) of the best hub journey, layer -1 if none
    beats ``best`` (the walk-only bound). Arithmetic and tie-breaking are those of the plain
    programme (``tests/test_kernels.py`` holds it in numpy): sums scaled by 1/alpha, firsts win
    ties, modes visited vehicles first. Only the work differs: a hub enters a product only if
    it can still beat ``bound``, the best journey known (raised by SLACK) or found while the
    ride products run; every journey ends with a change to walking and a walk, at least
    ``lb``; the last ride goes only to hubs from which the walk left can beat the bound."""
    n_modes = len(ride_of) + 1
    k = wo_c.shape[0]
    arr = np.full((n_modes, k), INF)
    have = np.zeros(n_modes, dtype=np.bool_)
    arr[0] = wo_c
    have[0] = True
    new = np.empty((n_modes, k))
    got = np.zeros(n_modes, dtype=np.bool_)
    ready = np.empty(k)
    ready_from = np.empty(k, dtype=np.int64)
    x = np.empty(k)
    val = np.empty(k)
    arg = np.empty(k, dtype=np.int64)
    end = np.empty(k)
    cols = np.empty(k, dtype=np.int64)
    f_layer, f_hub, f_mode = -1, -1, -1
    order = np.empty(n_modes, dtype=np.int64)
    lb = INF
    for m in range(1, n_modes):
        lb = min(lb, change[m, 0])
    w_min = INF
    for b in range(k):
        w_min = min(w_min, wd_c[b])
    lb = max(0.0, lb + w_min - SLACK)
    bound = best
    for t in range(tmax):
        # the order the plain programme visits arrival modes: layer 0 walking; later, the
        # vehicle modes then walking
        n_order = 0
        for m in range(1, n_modes):
            if have[m]:
                order[n_order] = m
                n_order += 1
        if have[0]:
            order[n_order] = 0
            n_order += 1
        got[:] = False
        if t + 1 <= tmax - 1:
            for s in range(1, n_modes):
                for b in range(k):
                    ready[b] = INF
                    ready_from[b] = -1
                for i in range(n_order):
                    m = order[i]
                    if m == s:
                        continue
                    ch = change[m, s]
                    for b in range(k):
                        c = arr[m, b] + ch
                        if c < ready[b]:
                            ready[b] = c
                            ready_from[b] = m
                a_s = alpha[s - 1]
                r_min = INF
                for b in range(k):
                    if not pick[s - 1, b]:
                        ready[b] = INF
                    x[b] = ready[b] / a_s
                    end[b] = change[s, 0] + wd_c[b]
                    r_min = min(r_min, ready[b])
                n_cols = k
                lb_s = lb
                if t + 1 == tmax - 1:  # the last ride: the walk to the destination follows
                    n_cols = 0
                    lb_s = INF
                    for b in range(k):
                        if drop[s - 1, b] and r_min + end[b] - SLACK < bound:
                            cols[n_cols] = b
                            n_cols += 1
                            lb_s = min(lb_s, end[b])
                    if n_cols == 0:
                        continue
                    lb_s = max(0.0, lb_s - SLACK)
                bound = _expand(ready, x, rides[ride_of[s - 1]], bound, lb_s, val, arg, a_s, end,
                                drop[s - 1], True, cols, n_cols)
                useful = False
                for b in range(k):
                    val[b] *= a_s
                    if not drop[s - 1, b]:
                        val[b] = INF
                    if val[b] + lb < bound:
                        useful = True
                if not useful:
                    continue
                got[s] = True
                for b in range(k):
                    new[s, b] = val[b]
                    par_hub[t + 1, s, b] = arg[b]
                    par_mode[t + 1, s, b] = ready_from[arg[b]] if arg[b] >= 0 else -1
        for b in range(k):
            ready[b] = INF
            ready_from[b] = -1
        for i in range(n_order):
            m = order[i]
            if m == 0:
                continue
            ch = change[m, 0]
            for b in range(k):
                c = arr[m, b] + ch
                if c < ready[b]:
                    ready[b] = c
                    ready_from[b] = m
        finite = False
        h = -1
        h_cost = INF
        for b in range(k):
            if ready[b] < INF:
                finite = True
            c = ready[b] + wd_c[b]
            if c < h_cost:
                h_cost = c
                h = b
        if finite:
            if h >= 0 and h_cost < best:
                best = h_cost
                f_layer, f_hub, f_mode = t, h, ready_from[h]
                bound = min(bound, best)
            if t + 1 <= tmax - 2:
                for b in range(k):
                    x[b] = ready[b] / aw
                bound = _expand(ready, x, walk_s, bound, lb, val, arg, aw, end, drop[0], False,
                                cols, k)
                useful = False
                for b in range(k):
                    val[b] *= aw
                    if val[b] + lb < bound:
                        useful = True
                if useful:
                    got[0] = True
                    for b in range(k):
                        new[0, b] = val[b]
                        par_hub[t + 1, 0, b] = arg[b]
                        par_mode[t + 1, 0, b] = ready_from[arg[b]] if arg[b] >= 0 else -1
        any_new = False
        for m in range(n_modes):
            if got[m]:
                any_new = True
        if not any_new:
            break
        for m in range(n_modes):
            have[m] = got[m]
            if got[m]:
                for b in range(k):
                    arr[m, b] = new[m, b]
    return best, f_layer, f_hub, f_mode


@njit(cache=True, nogil=True)
def exact_query(wo, wd, aw, ws, rides, ride_of, walk_s, hub_arrays, alpha, change, tmax, par_hub,
                par_mode):  # pragma: no cover - compiled
    """One query of the exact router from what it holds, in one call: the walks between the
    places and every hub (``wo``, ``wd``, metres), the hub state's (vehicle mode, hub) arrays
    (``HubState.query_arrays``: best charge, free docks, no pickup, no drop-off; rows as in
    ``rides``) and the query's modes in them
    (``ride_of``). Returns (best cost, layer, hub, arrival mode) of :func:`layered_query`, the
    walk-only upper bound via a hub and its lower bound max |wo - wd| over the hubs either place
    reaches (both as costs). The
    arithmetic is numpy's in ``routing/exact.py`` before this kernel: aw * w / ws per hub."""
    best_soc, free_docks, no_pick, no_drop = hub_arrays
    k = wo.shape[0]
    n = ride_of.shape[0]
    wo_c = np.empty(k)
    wd_c = np.empty(k)
    via = INF
    far = 0.0
    for b in range(k):
        wo_c[b] = aw * wo[b] / ws
        wd_c[b] = aw * wd[b] / ws
        via = min(via, wo[b] + wd[b])
        if wo[b] < INF or wd[b] < INF:  # a hub neither place walks to bounds nothing
            far = max(far, abs(wo[b] - wd[b]))
    best = aw * via / ws
    pick = np.empty((n, k), dtype=np.bool_)
    drop = np.empty((n, k), dtype=np.bool_)
    for s in range(n):
        r = ride_of[s]
        for b in range(k):
            pick[s, b] = best_soc[r, b] >= 0 and not no_pick[r, b]
            drop[s, b] = free_docks[r, b] > 0 and not no_drop[r, b]
    cost, layer, hub, mode = layered_query(wo_c, wd_c, rides, ride_of, walk_s, pick, drop, alpha,
                                           aw, change, tmax, best, par_hub, par_mode)
    return cost, layer, hub, mode, best, aw * far / ws


@njit(cache=True, nogil=True)
def dijkstra_rows(indptr, indices, data, seeds, seed_cost, dist, pred, limit, code, none
                  ):  # pragma: no cover - compiled
    """One Dijkstra per row of ``seeds`` over a CSR graph (4-ary heap, lazy deletion): dist[r]
    and pred[r] from the seeds of row r (negative: none), each starting at its ``seed_cost``;
    pred[r, v] is ``code[j]`` of the arc j that reached v (``none`` where unreached and at the
    seeds): with each arc's source node as its code and -9999 as none, scipy's trees. With one
    seed per row at cost 0 the distances and trees equal scipy's ``csgraph.dijkstra``
    (improvement only when strictly better). A search stops once the nearest node left is
    beyond ``limit``: dist is then exact where it is at most ``limit`` (and every other node is
    farther). The heap is written out here and in :func:`search_between`: as inlined helper
    functions it ran 30 % slower."""
    heap_d = np.empty(indices.shape[0] + seeds.shape[1])
    heap_v = np.empty(indices.shape[0] + seeds.shape[1], dtype=np.int32)
    for r in range(seeds.shape[0]):
        d = dist[r]
        p = pred[r]
        d[:] = INF
        p[:] = none
        size = 0
        for t in range(seeds.shape[1]):  # the seeds: a heap of few entries, kept sorted
            s = seeds[r, t]
            if s < 0 or seed_cost[r, t] >= d[s]:
                continue
            d[s] = seed_cost[r, t]
            i = size
            size += 1
            while i > 0 and heap_d[i - 1] > d[s]:
                heap_d[i] = heap_d[i - 1]
                heap_v[i] = heap_v[i - 1]
                i -= 1
            heap_d[i] = d[s]
            heap_v[i] = s
        while size > 0:
            du = heap_d[0]
            u = heap_v[0]
            if du > limit:
                break
            size -= 1
            if size > 0:  # sift the last entry down from the root
                last_d = heap_d[size]
                last_v = heap_v[size]
                i = 0
                while True:
                    c = 4 * i + 1
                    if c >= size:
                        break
                    best, best_d = c, heap_d[c]
                    for cc in range(c + 1, min(c + 4, size)):
                        if heap_d[cc] < best_d:
                            best, best_d = cc, heap_d[cc]
                    if best_d < last_d:
                        heap_d[i] = best_d
                        heap_v[i] = heap_v[best]
                        i = best
                    else:
                        break
                heap_d[i] = last_d
                heap_v[i] = last_v
            if du > d[u]:  # a stale entry: u was settled cheaper
                continue
            for j in range(indptr[u], indptr[u + 1]):
                v = indices[j]
                nd = du + data[j]
                if nd < d[v]:
                    d[v] = nd
                    p[v] = code[j]
                    i = size
                    size += 1
                    while i > 0:
                        parent = (i - 1) // 4
                        if heap_d[parent] > nd:
                            heap_d[i] = heap_d[parent]
                            heap_v[i] = heap_v[parent]
                            i = parent
                        else:
                            break
                    heap_d[i] = nd
                    heap_v[i] = v


@njit(cache=True, nogil=True)
def search_between(indptr, indices, data, starts, start_cost, ends, end_cost, best, limit, dist,
                   pred, heap_d, heap_v):  # pragma: no cover - compiled
    """The cheapest way from a few starts to a few ends of a CSR graph: a Dijkstra from the
    ``starts`` (each at its ``start_cost``: a walk from the two junctions of the origin's edge at
    its offset, a ride from the edges a lane leads to) that stops once nothing cheaper than
    ``best`` (a way known already) or within ``limit`` can follow; reaching ``ends[e]`` costs
    ``end_cost[e]`` more. Returns (cost, e of the end used, -1 if none beat ``best``); ``pred``
    holds the tree (-1 at the starts). The heaps need room for every start and every arc."""
    for v in range(dist.shape[0]):
        dist[v] = INF
        pred[v] = -1
    size = 0
    for i in range(starts.shape[0]):
        s = starts[i]
        c = start_cost[i]
        if c < dist[s]:
            dist[s] = c
            j = size
            size += 1
            while j > 0 and heap_d[(j - 1) // 4] > c:
                heap_d[j] = heap_d[(j - 1) // 4]
                heap_v[j] = heap_v[(j - 1) // 4]
                j = (j - 1) // 4
            heap_d[j] = c
            heap_v[j] = s
    found = -1
    while size > 0:
        du = heap_d[0]
        u = heap_v[0]
        size -= 1
        if size > 0:
            last_d = heap_d[size]
            last_v = heap_v[size]
            i = 0
            while True:
                c = 4 * i + 1
                if c >= size:
                    break
                b, b_d = c, heap_d[c]
                for cc in range(c + 1, min(c + 4, size)):
                    if heap_d[cc] < b_d:
                        b, b_d = cc, heap_d[cc]
                if b_d < last_d:
                    heap_d[i] = b_d
                    heap_v[i] = heap_v[b]
                    i = b
                else:
                    break
            heap_d[i] = last_d
            heap_v[i] = last_v
        if du > dist[u]:
            continue
        if du >= best - 1e-9 or du > limit:
            break
        for e in range(ends.shape[0]):
            if u == ends[e] and du + end_cost[e] < best - 1e-9:
                best = du + end_cost[e]
                found = e
        for j in range(indptr[u], indptr[u + 1]):
            v = indices[j]
            nd = du + data[j]
            if nd < dist[v]:
                dist[v] = nd
                pred[v] = u
                i = size
                size += 1
                while i > 0:
                    parent = (i - 1) // 4
                    if heap_d[parent] > nd:
                        heap_d[i] = heap_d[parent]
                        heap_v[i] = heap_v[parent]
                        i = parent
                    else:
                        break
                heap_d[i] = nd
                heap_v[i] = v
    return best, found


@njit(cache=True, nogil=True)
def ride_ranges(rows, T, lower, scale, stale, radius, endmax, vmax, best_soc, reserve_soc,
                battery_wh, wh_per_km, eps, R, pending):  # pragma: no cover - compiled
    """Rows ``rows`` of a ride table's R and pending (``HubTables._apply_ranges`` says what
    they hold), one pass over each row, the range of the hub's best vehicle (``best_soc``, -1
    if none) as ``ModeParams.range_m`` gives it: the numpy version's twenty array operations
    cost ~100 us in the loop for the one row a pickup changes (each meets cold caches after
    a SUMO step), where this takes a few."""
    k = T.shape[1]
    for i in range(rows.shape[0]):
        a = rows[i]
        soc = best_soc[a]
        if soc < 0:
            budget = 0.0
        elif wh_per_km <= 0:
            budget = INF
        else:
            budget = max((soc - reserve_soc) * battery_wh, 0.0) / wh_per_km * 1000.0
        dead = not budget > 0.0
        for b in range(k):
            t = T[a, b]
            if dead:
                val, sus = INF, False
            elif stale[a]:  # its bound until the row is grown on these speeds
                val, sus = lower[a, b] * scale, False
            else:
                val = t
                sus = math.isfinite(t) and t * vmax > budget + eps
                if radius[a] < INF:  # beyond the search: the bound it gives
                    bound = radius[a] - endmax[b]
                    if not t <= bound:
                        val, sus = max(lower[a, b] * scale, bound), False
            R[a, b] = val
            pending[a, b] = sus


@njit(cache=True, nogil=True)
def tree_path(pred, none, indptr, src, at, end):  # pragma: no cover - compiled
    """(edges, arcs) from a tree's root to ``end``, root first: ``pred[e]`` is the rank of e's
    predecessor among the arcs into e (``src[indptr[e]:indptr[e + 1]]``, at arc positions
    ``at[...]``; ``Network.in_arcs``, ``shortest.tree_code``), ``none`` at the root; ``arcs``
    the positions of the arcs between consecutive edges. The Python walk and the arcs' search
    took ~60 us a ride leg, most of its making in the closed loop, which regrows rows after
    every speed reading."""
    n = 1
    e = end
    while pred[e] != none:
        e = src[indptr[e] + pred[e]]
        n += 1
    out = np.empty(n, dtype=np.int64)
    arcs = np.empty(n - 1, dtype=np.int64)
    e = end
    out[n - 1] = e
    for i in range(n - 2, -1, -1):
        j = indptr[e] + pred[e]
        arcs[i] = at[j]
        e = src[j]
        out[i] = e
    return out, arcs


@njit(cache=True, nogil=True)
def _block_sum(a, lo, n):  # pragma: no cover - compiled
    """numpy's sum of at most 128 float64: eight partial sums, then the rest in turn."""
    if n < 8:
        res = -0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r = np.empty(8)
    for j in range(8):
        r[j] = a[lo + j]
    i = 8
    while i < n - n % 8:
        for j in range(8):
            r[j] += a[lo + i + j]
        i += 8
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True, nogil=True)
def pairwise_sum(a, lo, n):  # pragma: no cover - compiled
    """a[lo:lo + n].sum() as numpy sums float64 (pairwise: halves, cut at a multiple of 8,
    down to blocks of 128): the same bits, so that a length summed here is the one numpy gave
    (``tests/test_kernels.py`` compares them). The halves go through a stack: a recursive
    kernel that numba caches crashes when loaded from the cache (numba issue 6061)."""
    if n <= 128:
        return _block_sum(a, lo, n)
    seg_lo = np.empty(192, dtype=np.int64)  # (lo, n, combine?) to do, last first
    seg_n = np.empty(192, dtype=np.int64)
    vals = np.empty(96)
    top, n_vals = 1, 0
    seg_lo[0], seg_n[0] = lo, n
    while top > 0:
        top -= 1
        s_lo, s_n = seg_lo[top], seg_n[top]
        if s_n < 0:  # the two halves are done: add them
            n_vals -= 1
            vals[n_vals - 1] = vals[n_vals - 1] + vals[n_vals]
        elif s_n <= 128:
            vals[n_vals] = _block_sum(a, s_lo, s_n)
            n_vals += 1
        else:
            n2 = s_n // 2
            n2 -= n2 % 8
            seg_lo[top], seg_n[top] = 0, -1
            seg_lo[top + 1], seg_n[top + 1] = s_lo + n2, s_n - n2
            seg_lo[top + 2], seg_n[top + 2] = s_lo, n2
            top += 3
    return vals[0]


@njit(cache=True, nogil=True)
def _side_pos(edges, pos, hub, edge):  # pragma: no cover - compiled
    return pos[hub, 0] if edges[hub, 0] == edge else pos[hub, 1]


@njit(cache=True, nogil=True)
def fastest_ride(pred, none, indptr, src, at, arc_m, length_m, edges, pos, a, b, s, eps
                 ):  # pragma: no cover - compiled
    """(edges, metres, found, from_pos, to_pos) of the fastest ride from hub a to side ``s``
    of hub b along a's tree (:func:`tree_path`; ``edges``/``pos`` the hubs' sides, ``arc_m``
    the metres across each junction arc), and where on its first and last edge it starts and
    ends: a ride along one edge when b lies ahead of a on it; found False when b lies behind a
    on a's edge (the ride goes round the block: the caller's). The metres are
    ``Network.ride_length``'s, in its order of operations."""
    eb = edges[b, s]
    for t in range(2):
        if edges[a, t] == eb:
            one = np.empty(1, dtype=np.int64)
            one[0] = eb
            from_pos, to_pos = _side_pos(edges, pos, a, eb), _side_pos(edges, pos, b, eb)
            return one, to_pos - from_pos, pos[b, s] >= pos[a, t] - eps, from_pos, to_pos
    path, arcs = tree_path(pred, none, indptr, src, at, eb)
    first, last = path[0], path[path.shape[0] - 1]
    from_pos = _side_pos(edges, pos, a, first)
    to_pos = _side_pos(edges, pos, b, last)
    if path.shape[0] == 1:
        return path, to_pos - from_pos, True, from_pos, to_pos
    gathered = np.empty(arcs.shape[0])
    for i in range(arcs.shape[0]):
        gathered[i] = arc_m[arcs[i]]
    across = pairwise_sum(gathered, 0, gathered.shape[0])
    return (path, length_m[first] - from_pos + across - (length_m[last] - to_pos), True,
            from_pos, to_pos)

"""Compiled min-plus kernels (numba): the inner loops of the placement labels.

A min-plus product over a few hundred hubs for a few hundred O-D pairs is millions of
additions; numpy would allocate a (pairs x rows x hubs) temporary for it, a compiled loop
needs none and skips every row whose partial cost already reaches the pair's bound.
"""

from __future__ import annotations

import math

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

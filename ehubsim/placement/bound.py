"""The placement MILP for journeys with one rental (walk - ride - walk; the study's T_max = 2):
its optimum is the best set of sites for that case, and a bound for the greedy restricted to it.

    max  sum_q sum_(a,b) v_qab x_qab
    s.t. sum_(a,b) x_qab <= 1                 for every pair q (one journey each)
         sum_b x_qab <= y_a,  sum_a x_qab <= y_b   for every pair q and hub (both ends open)
         sum_h y_h <= k + |fixed|,  y_h = 1 for the fixed hubs,  y binary,  0 <= x <= 1

with an option (a, b) only where riding from a to b (the cheapest mode) is cheaper than walking.
v_qab is the pair's objective value of that journey: for ``cost`` and ``vehicle_share`` the
traveller's own choice (the cheapest journey) is the one that maximises it, so the MILP is exact;
for ``time_saved`` the MILP may pick a journey the traveller would not (cheaper in time, dearer
in cost) and is an upper bound only.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import highspy
import numpy as np

from ..errors import SolverError
from ..modes import Mode
from ..routing.layered import new_highs
from .problem import INF, PlacementProblem

_EPS = 1e-9


@dataclass
class Bound:
    open: np.ndarray      # (k,) the MILP's sites (fixed included)
    objective: float      # its one-rental objective (weighted mean, as the problem's score)
    bound: float          # the best bound HiGHS proved (= objective when optimal)
    optimal: bool
    options: int          # x columns
    seconds: float
    kind: str = "MILP"    # or "LP": lp_bound's relaxation (its open sites: y rounded)


def one_rental_options(problem: PlacementProblem):
    """(pair, a, b, value) of every one-rental journey cheaper than walking."""
    aw = problem.prefs.factor(Mode.WALK)
    w = problem.weight / problem.weight.sum()
    qs, as_, bs, vals = [], [], [], []
    for q in range(len(problem.pairs)):
        best_c = np.full((problem.k, problem.k), INF)
        best_t = np.full((problem.k, problem.k), INF)
        for m in problem.modes:
            start = np.where(problem.pick[m], aw * problem.wo_t[q]
                             + problem.change[(Mode.WALK, m)], INF)
            end = np.where(problem.drop[m], aw * problem.wd_t[q]
                           + problem.change[(m, Mode.WALK)], INF)
            c = start[:, None] + problem.leg_c[m] + end[None, :]
            t = (problem.wo_t[q] + problem.change[(Mode.WALK, m)])[:, None] + problem.leg_t[m] \
                + (problem.wd_t[q] + problem.change[(m, Mode.WALK)])[None, :]
            better = c < best_c
            best_c[better], best_t[better] = c[better], t[better]
        a, b = np.nonzero(best_c < problem.walk_c[q] - _EPS)
        if problem.kind == 0:
            v = problem.walk_c[q] - best_c[a, b]
        elif problem.kind == 1:
            v = np.ones(a.size)
        else:
            v = problem.walk_t[q] - best_t[a, b]
        keep = v > _EPS
        qs.append(np.full(int(keep.sum()), q))
        as_.append(a[keep])
        bs.append(b[keep])
        vals.append(w[q] * v[keep])
    return (np.concatenate(qs), np.concatenate(as_), np.concatenate(bs), np.concatenate(vals))


def one_rental_score(problem: PlacementProblem, open_: np.ndarray, options=None) -> float:
    """The one-rental objective of a set of sites: each pair takes its best open option."""
    q, a, b, v = one_rental_options(problem) if options is None else options
    ok = open_[a] & open_[b]
    best = np.zeros(len(problem.pairs))
    np.maximum.at(best, q[ok], v[ok])
    return float(best.sum())


def solve_bound(problem: PlacementProblem, k: int, *, time_limit_s: float = 600.0,
                max_options: int = 2_000_000, options=None) -> Bound | None:
    """The one-rental placement MILP solved by HiGHS; None if it has more than
    ``max_options`` journey columns (too large to be worth building). ``options``: those of
    :func:`one_rental_options`, if made already."""
    t0 = time.perf_counter()
    options = one_rental_options(problem) if options is None else options
    q, a, b, v = options
    if q.size > max_options:
        return None
    form = _StrongForm(problem, k, time_limit_s)
    form.add(q, a, b, v)
    h, n_y = form.h, problem.k
    h.changeColsIntegrality(n_y, np.arange(n_y, dtype=np.int32),
                            np.full(n_y, highspy.HighsVarType.kInteger))
    h.run()
    status = h.getModelStatus()
    if status not in (highspy.HighsModelStatus.kOptimal, highspy.HighsModelStatus.kTimeLimit):
        raise SolverError(f"HiGHS: {h.modelStatusToString(status)}")
    y = np.asarray(h.getSolution().col_value)[:n_y] > 0.5
    # every site open bounds any k of them; HiGHS stopped before its root LP reports a dual
    # bound that means nothing (seen: 338,892 for an objective of 617)
    every = one_rental_score(problem, np.ones(n_y, dtype=bool), options)
    dual = float(h.getInfo().mip_dual_bound)
    return Bound(y, one_rental_score(problem, y, options),
                 min(dual, every) if np.isfinite(dual) else every,
                 status == highspy.HighsModelStatus.kOptimal, int(q.size),
                 time.perf_counter() - t0)


def lp_bound(problem: PlacementProblem, k: int, *, time_limit_s: float = 600.0,
             options=None, per_pair: int = 5) -> Bound:
    """A bound for placements too large for the MILP: the LP relaxation of its strong form,
    solved by column generation (each round, every pair's ``per_pair`` journey columns of
    largest positive reduced cost enter the LP, which HiGHS re-solves from its last basis), so
    the LP holds a small part of the columns. At every round the LP's value plus, per pair,
    its best positive reduced cost bounds the full LP (each pair takes at most one journey),
    so a round cut short by ``time_limit_s`` still gives a bound; the smallest is kept, and
    never above every site open. ``open``: the k sites the LP opens most (y rounded),
    ``optimal``: the full LP was solved (its bound, not a MILP optimum)."""
    t0 = time.perf_counter()
    options = one_rental_options(problem) if options is None else options
    q, a, b, v = options
    n_y = problem.k
    every = one_rental_score(problem, np.ones(n_y, dtype=bool), options)
    if q.size == 0:
        return Bound(problem.fixed.copy(), 0.0, 0.0, True, 0, time.perf_counter() - t0,
                     kind="LP")
    starts = np.flatnonzero(np.r_[True, q[1:] != q[:-1]])  # options come grouped by pair
    lp = _StrongForm(problem, k, max(time_limit_s, 1.0))
    best_bound, solved, entered = every, False, 0
    new = _best_per_pair(q, v, np.ones(q.size, dtype=bool), per_pair)
    while True:
        lp.add(q[new], a[new], b[new], v[new])
        entered += new.size
        if not lp.solve(max(time_limit_s - (time.perf_counter() - t0), 1e-3)):
            break  # the time limit fell inside HiGHS: the last round's bound stands
        rc = v - lp.lam_q[q] - lp.lam_pick[q * n_y + a] - lp.lam_drop[q * n_y + b]
        best = np.maximum.reduceat(rc, starts)
        best_bound = min(best_bound, lp.value + float(np.maximum(best, 0.0).sum()))
        positive = rc > 1e-9
        if not positive.any():
            solved = True
            break
        if time.perf_counter() - t0 > time_limit_s:
            break
        new = _best_per_pair(q, rc, positive, per_pair)
    pick = problem.fixed.copy()
    free = np.flatnonzero(problem.candidate)
    pick[free[np.argsort(-lp.y[free], kind="stable")[:k]]] = True
    return Bound(pick, one_rental_score(problem, pick, options), best_bound, solved, entered,
                 time.perf_counter() - t0, kind="LP")


def _best_per_pair(q: np.ndarray, score: np.ndarray, mask: np.ndarray, m: int) -> np.ndarray:
    """Indices of the ``m`` options of largest ``score`` of each pair, among ``mask``."""
    idx = np.flatnonzero(mask)
    order = idx[np.lexsort((-score[idx], q[idx]))]
    qs = q[order]
    first = np.flatnonzero(np.r_[True, qs[1:] != qs[:-1]])
    rank = np.arange(qs.size) - np.repeat(first, np.diff(np.r_[first, qs.size]))
    return order[rank < m]


class _StrongForm:
    """The one-rental model's strong form in HiGHS (the module's text), y (the sites) its
    first columns, grown a batch of journey columns at a time: a pair row each
    (sum x <= 1), a (pair, hub) pickup and drop-off row where a column needs one
    (sum_b x_qab - y_a <= 0, sum_a x_qab - y_b <= 0: with one journey a pair these hold
    exactly where x_qab <= y_a, y_b do, and their LP relaxation is far tighter), the budget
    (sum y <= k). :func:`solve_bound` makes the y integer; :meth:`solve` solves the LP and
    gives its duals as dense (pairs x hubs) arrays, 0 where a row is absent (it would be
    slack)."""

    def __init__(self, problem: PlacementProblem, k: int, time_limit_s: float):
        self.n_q, self.n_y = len(problem.pairs), problem.k
        self.h = h = new_highs(time_limit_s, 1e-7)
        h.changeObjectiveSense(highspy.ObjSense.kMaximize)
        n_y = self.n_y
        h.addCols(n_y, np.zeros(n_y), problem.fixed.astype(float), np.ones(n_y), 0,
                  np.zeros(n_y + 1, dtype=np.int32), np.zeros(0, dtype=np.int32),
                  np.zeros(0))
        cand = np.flatnonzero(problem.candidate).astype(np.int32)
        h.addRow(-INF, float(k), cand.size, cand, np.ones(cand.size))  # row 0: the budget
        h.addRows(self.n_q, np.full(self.n_q, -INF), np.ones(self.n_q), 0,
                  np.zeros(self.n_q + 1, dtype=np.int32), np.zeros(0, dtype=np.int32),
                  np.zeros(0))  # rows 1..n_q: the pairs
        self.rows = 1 + self.n_q
        self.pick_row = np.full(self.n_q * n_y, -1, dtype=np.int64)
        self.drop_row = np.full(self.n_q * n_y, -1, dtype=np.int64)
        self.value = 0.0

    def _rows_for(self, keys: np.ndarray, table: np.ndarray) -> np.ndarray:
        fresh = np.unique(keys[table[keys] < 0])
        if fresh.size:
            n = fresh.size
            table[fresh] = self.rows + np.arange(n)
            self.h.addRows(n, np.full(n, -INF), np.zeros(n), n,
                           np.arange(n, dtype=np.int32), (fresh % self.n_y).astype(np.int32),
                           -np.ones(n))
            self.rows += n
        return table[keys]

    def add(self, q, a, b, v) -> None:
        n = q.size
        if n == 0:
            return
        pick = self._rows_for(q * self.n_y + a, self.pick_row)
        drop = self._rows_for(q * self.n_y + b, self.drop_row)
        index = np.stack([1 + q, pick, drop], axis=1).ravel().astype(np.int32)
        self.h.addCols(n, v.astype(float), np.zeros(n), np.ones(n), 3 * n,
                       (3 * np.arange(n)).astype(np.int32), index, np.ones(3 * n))

    def solve(self, time_limit_s: float) -> bool:
        """Re-solve from the last basis; False if HiGHS stopped at the time limit."""
        h = self.h
        h.setOptionValue("time_limit", float(time_limit_s))
        h.run()
        status = h.getModelStatus()
        if status == highspy.HighsModelStatus.kTimeLimit:
            return False
        if status != highspy.HighsModelStatus.kOptimal:
            raise SolverError(f"HiGHS, placement LP: {h.modelStatusToString(status)}")
        sol = h.getSolution()
        # a column's reduced cost is its cost minus A' times HiGHS's row duals (checked in
        # the tests: none positive once the LP over every column is solved)
        dual = np.asarray(sol.row_dual)
        self.lam_q = dual[1:1 + self.n_q]
        self.lam_pick = np.where(self.pick_row >= 0, dual[np.maximum(self.pick_row, 0)], 0.0)
        self.lam_drop = np.where(self.drop_row >= 0, dual[np.maximum(self.drop_row, 0)], 0.0)
        self.value = float(h.getInfo().objective_function_value)
        self.y = np.asarray(sol.col_value)[:self.n_y]
        return True

"""The placement MILP for journeys with one rental (walk - ride - walk; the study's T_max = 2):
its optimum is the best set of sites for that case, and a bound for the greedy restricted to it.

    max  sum_q sum_(a,b) v_qab x_qab
    s.t. sum_(a,b) x_qab <= 1                 for every pair q (one journey each)
         x_qab <= y_a,  x_qab <= y_b          (both ends open)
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
import scipy.sparse as sp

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
    n_x, n_y, n_q = q.size, problem.k, len(problem.pairs)
    if n_x > max_options:
        return None
    # columns: x (n_x) then y (n_y); rows: one per pair, two per option, the budget
    xi = np.arange(n_x)
    rows = np.concatenate([q, n_q + 2 * xi, n_q + 2 * xi, n_q + 2 * xi + 1, n_q + 2 * xi + 1,
                           np.full(n_y, n_q + 2 * n_x)])
    cols = np.concatenate([xi, xi, n_x + a, xi, n_x + b, n_x + np.arange(n_y)])
    vals = np.concatenate([np.ones(n_x), np.ones(n_x), -np.ones(n_x), np.ones(n_x),
                           -np.ones(n_x), problem.candidate.astype(float)])
    n_rows = n_q + 2 * n_x + 1
    A = sp.csc_matrix((vals, (rows, cols)), shape=(n_rows, n_x + n_y))
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n_x + n_y, n_rows
    lp.sense_ = highspy.ObjSense.kMaximize
    lp.col_cost_ = np.concatenate([v, np.zeros(n_y)])
    lp.col_lower_ = np.concatenate([np.zeros(n_x), problem.fixed.astype(float)])
    lp.col_upper_ = np.ones(n_x + n_y)
    lp.row_lower_ = np.full(n_rows, -INF)
    lp.row_upper_ = np.concatenate([np.ones(n_q), np.zeros(2 * n_x), [float(k)]])
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = A.indptr
    lp.a_matrix_.index_ = A.indices
    lp.a_matrix_.value_ = A.data
    lp.integrality_ = [highspy.HighsVarType.kContinuous] * n_x + \
        [highspy.HighsVarType.kInteger] * n_y
    h = new_highs(time_limit_s, 1e-7)
    if h.passModel(lp) != highspy.HighsStatus.kOk:
        raise SolverError("HiGHS rejected the placement model")
    h.run()
    status = h.getModelStatus()
    if status not in (highspy.HighsModelStatus.kOptimal, highspy.HighsModelStatus.kTimeLimit):
        raise SolverError(f"HiGHS: {h.modelStatusToString(status)}")
    y = np.asarray(h.getSolution().col_value)[n_x:] > 0.5
    info = h.getInfo()
    return Bound(y, one_rental_score(problem, y, options), float(info.mip_dual_bound),
                 status == highspy.HighsModelStatus.kOptimal, n_x, time.perf_counter() - t0)

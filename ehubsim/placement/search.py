"""Choosing k sites: greedy on exact gains, then 1-swap local search; leave-one-out values.

Every step labels the current set once (:meth:`PlacementProblem.labels`), which gives the exact
gain of opening each closed candidate, so the greedy takes the best of exact gains, not of
stale bounds. (CELF's lazy re-evaluation is sound only for gains that shrink as the set grows;
here they do not: one hub alone carries no ride, its partner makes it worth something.) Where no
single site gains, two sites are opened together: the pair with the largest one-rental gain.
The swap phase removes each chosen site in turn, labels the rest, and pairs the removal with
the best site to open instead; the best improving swap is made until none improves.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .._kernels import pair_gains
from ..modes import Mode
from .problem import INF, PlacementError, PlacementProblem

log = logging.getLogger(__name__)
_TOL = 1e-9


@dataclass
class Step:
    """One row of ``chosen.csv``."""

    step: int
    action: str        # fixed | greedy | pair | swap
    hub: str
    removed: str
    objective: float
    gain: float
    vehicle_share: float
    mean_cost_s: float


@dataclass
class Placement:
    problem: PlacementProblem
    chosen: list[int]                 # hub indices, in the order they were chosen (no fixed)
    steps: list[Step] = field(default_factory=list)
    objective: float = 0.0
    seconds: float = 0.0
    note: str = ""

    @property
    def open(self) -> np.ndarray:
        mask = self.problem.fixed.copy()
        mask[self.chosen] = True
        return mask

    @property
    def ids(self) -> list[str]:
        hubs = self.problem.hubs
        return [hubs[i].id for i in np.flatnonzero(self.problem.fixed)] + \
            [hubs[i].id for i in self.chosen]


def record_step(problem, steps, action, hub, removed, labels, gain) -> None:
    """Append the step (action, hub, removed) and the figures of its labelling to ``steps``."""
    s = problem.summary(labels)
    steps.append(Step(len(steps), action, hub, removed, s["objective"], gain,
                      s["vehicle_share"], s["mean_cost_s"]))


def greedy(problem: PlacementProblem, k: int, *, swap: bool = True,
           progress: Callable[[str], None] | None = None) -> Placement:
    """Choose ``k`` candidates (besides the fixed hubs) greedily, then improve by swaps."""
    n_cand = int(problem.candidate.sum())
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
        raise PlacementError("k must be a whole number >= 1", field="--k", value=k)
    if k > n_cand:
        raise PlacementError(f"k is larger than the {n_cand} candidate sites", field="--k",
                             value=k)
    t0 = time.perf_counter()
    hubs = problem.hubs
    open_ = problem.fixed.copy()
    chosen: list[int] = []
    steps: list[Step] = []
    labels = problem.labels(open_)
    for i in np.flatnonzero(problem.fixed):
        record_step(problem, steps, "fixed", hubs[i].id, "", labels, 0.0)
    if not problem.fixed.any():
        record_step(problem, steps, "start", "", "", labels, 0.0)
    note = ""
    while len(chosen) < k:
        gains = problem.gains(labels)
        h = int(np.argmax(gains))
        if gains[h] <= _TOL and k - len(chosen) >= 2:
            pair, gain = best_pair(problem, labels)
            if pair is not None and gain > _TOL:
                before = problem.score(labels)
                for a in pair:
                    open_[a] = True
                    chosen.append(a)
                labels = problem.labels(open_)
                record_step(problem, steps, "pair", f"{hubs[pair[0]].id}+{hubs[pair[1]].id}", "",
                        labels, problem.score(labels) - before)
                continue
        if gains[h] <= _TOL:
            note = (f"stopped at {len(chosen)} of {k} sites: no further site improves the "
                    "objective")
            break
        open_[h] = True
        chosen.append(h)
        labels = problem.labels(open_)
        record_step(problem, steps, "greedy", hubs[h].id, "", labels, float(gains[h]))
        if progress:
            progress(f"greedy {len(chosen)}/{k}: {hubs[h].id} +{gains[h]:.4g}")
    placement = Placement(problem, chosen, steps, problem.score(labels), 0.0, note)
    if swap:
        improve(placement, progress)
    placement.seconds = time.perf_counter() - t0
    return placement


def improve(placement: Placement, progress: Callable[[str], None] | None = None, *,
            deadline_s: float | None = None) -> Placement:
    """Best-improvement 1-swaps (one chosen site out, one closed candidate in) until none
    improves the objective; each swap is a ``swap`` step. Fixed hubs never leave. With
    ``deadline_s``, the swaps stop once that many seconds have passed (the best swap found so
    far is made if it improves): a better placement, not always a local optimum (a city's
    round of swaps relabels every pair once per chosen site)."""
    problem = placement.problem
    hubs = problem.hubs
    open_, chosen, steps = placement.open, placement.chosen, placement.steps
    labels = problem.labels(open_)
    t0 = time.perf_counter()
    late = False
    while not late:
        base = problem.score(labels)
        best: tuple[float, int | None, int | None] = (_TOL * max(1.0, abs(base)), None, None)
        for i in chosen:
            without = open_.copy()
            without[i] = False
            lab = problem.labels(without)
            gains = problem.gains(lab)
            gains[i] = -INF
            gains[~problem.candidate] = -INF
            j = int(np.argmax(gains))
            delta = problem.score(lab) + gains[j] - base
            if delta > best[0]:
                best = (delta, i, j)
            if deadline_s is not None and time.perf_counter() - t0 > deadline_s:
                late = True
                placement.note = (placement.note + "; " if placement.note else "") + \
                    f"swaps stopped at their {deadline_s:g} s budget"
                break
        _, out, into = best
        if out is None or into is None:
            break
        i, j = out, into
        open_[i], open_[j] = False, True
        chosen[chosen.index(i)] = j
        labels = problem.labels(open_)
        record_step(problem, steps, "swap", hubs[j].id, hubs[i].id, labels,
                problem.score(labels) - base)
        if progress:
            progress(f"swap {hubs[i].id} -> {hubs[j].id} +{problem.score(labels) - base:.4g}")
    placement.objective = problem.score(labels)
    return placement


def best_pair(problem: PlacementProblem, labels) -> tuple[tuple[int, int] | None, float]:
    """The two closed candidates whose opening together gains most by one-rental journeys
    (walk - ride from one to the other - walk), and that gain."""
    modes = problem.modes
    if not modes:
        return None, 0.0
    aw = problem.prefs.factor(Mode.WALK)
    start = np.stack([np.where(problem.pick[m], aw * problem.wo_t
                               + problem.change[(Mode.WALK, m)], INF) for m in modes])
    tstart = np.stack([problem.wo_t + problem.change[(Mode.WALK, m)] for m in modes])
    end = np.stack([np.where(problem.drop[m], aw * problem.wd_t
                             + problem.change[(m, Mode.WALK)], INF) for m in modes])
    tend = np.stack([problem.wd_t + problem.change[(m, Mode.WALK)] for m in modes])
    mid = np.stack([problem.leg_c[m] for m in modes])
    tmid = np.stack([problem.leg_t[m] for m in modes])
    allowed = problem.candidate & ~labels.open
    out = np.zeros((problem.k, problem.k))
    pair_gains(start, tstart, mid, tmid, end, tend, labels.cost, labels.time, problem.walk_c,
               problem.walk_t, problem.weight / problem.weight.sum(), problem.kind, allowed,
               out)
    a, b = np.unravel_index(int(np.argmax(out)), out.shape)
    return (int(a), int(b)), float(out[a, b])


def leave_one_out(problem: PlacementProblem, open_: np.ndarray) -> list[dict]:
    """Per open hub: the objective with it minus without it (the rest open), sorted by value,
    least valuable first."""
    base = problem.evaluate(open_)
    rows = []
    for i in np.flatnonzero(open_):
        without = open_.copy()
        without[i] = False
        s = problem.summary(problem.labels(without))
        rows.append({"hub": problem.hubs[i].id, "value": base - s["objective"],
                     "objective_with": base, "objective_without": s["objective"],
                     "vehicle_share_without": s["vehicle_share"],
                     "mean_cost_s_without": s["mean_cost_s"],
                     "mean_time_s_without": s["mean_time_s"]})
    rows.sort(key=lambda r: (r["value"], r["hub"]))
    return rows

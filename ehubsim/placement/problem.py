"""The placement problem: which hubs to open, judged by the exact router's journeys.

All candidate sites (and the fixed hubs) share one set of
:class:`~ehubsim.routing.tables.HubTables`, built once. For a set A of open hubs, the exact
router's model (``docs/MODEL.md``) restricted to A is solved for every O-D pair at once by
forward and backward labels over the hubs:

- F[l][m][h]: the cheapest way from the origin to hub h (any hub, open or not) arriving in mode m
  after l hub-to-hub legs, every hub before h open;
- B[r][m][h]: the cheapest way on from hub h, having arrived in mode m, to the destination with
  at most r more hub-to-hub legs, every hub after h open.

A journey with L hub-to-hub legs makes L + 1 mode changes, so L <= T_max - 1. The cost of a pair
with A open is the smaller of walking and min over open h, l, m of F[l][m][h] + B[L-l][m][h];
the same expression at a hub h that is not open is the best journey that opens h as well and
passes it once. A journey never needs to pass a hub twice (the loop between the two passes costs
time and changes, and one change at the hub does what the two did), so that expression is the
exact cost with h added: one labelling gives every candidate's exact gain.
"""

from __future__ import annotations

import copy
import enum
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._kernels import minplus
from ..demand import ODPair
from ..errors import InputError
from ..hubs import Hub, HubState
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..preferences import Preferences
from ..routing._legs import change_time_s
from ..routing.tables import HubTables

log = logging.getLogger(__name__)
INF = math.inf
_EPS = 1e-9


class PlacementError(InputError):
    """A placement cannot be set up as asked (k, candidates, O-D pairs, objective)."""


class Objective(str, enum.Enum):
    """What the placement maximises over the O-D pairs (weighted):

    - ``cost``: generalised cost saved against walking, seconds per traveller;
    - ``vehicle_share``: the share of travellers whose best journey rides a vehicle;
    - ``time_saved``: travel time saved against walking by the journeys the travellers choose
      (by generalised cost), seconds per traveller."""

    COST = "cost"
    VEHICLE_SHARE = "vehicle_share"
    TIME_SAVED = "time_saved"

    def __str__(self) -> str:
        return self.value

    @classmethod
    def parse(cls, text, field: str = "--objective") -> Objective:
        try:
            return cls(text)
        except ValueError:
            raise PlacementError(f"unknown objective; expected one of "
                                 f"{[o.value for o in cls]}", field=field, value=text) from None


_KIND = {Objective.COST: 0, Objective.VEHICLE_SHARE: 1, Objective.TIME_SAVED: 2}


@dataclass
class Labels:
    """The journeys of every pair for one set of open hubs."""

    open: np.ndarray   # (k,) bool
    cost: np.ndarray   # (P,) best cost (walking where no hub journey is cheaper)
    time: np.ndarray   # (P,) its travel time
    via: np.ndarray    # (P, k) best cost of a journey through hub h (h opened if closed)
    via_t: np.ndarray  # (P, k) its travel time


class PlacementProblem:
    """Fixed hubs, candidate sites and weighted O-D pairs on a network, for one profile.

    Parameters
    ----------
    network : the network (free-flow car speeds unless set otherwise).
    candidates : the hubs that may be opened, with the modes and fleet each would get.
    pairs : O-D pairs; invalid ones and ones walking cannot connect are left out (logged).
    prefs : the travellers' profile (factors, bans, T_max).
    weights : one non-negative weight per pair of ``pairs`` (default 1 each).
    fixed : hubs that are open whatever is chosen.
    objective : see :class:`Objective`.
    """

    def __init__(self, network: Network, candidates: Sequence[Hub], pairs: Sequence[ODPair],
                 prefs: Preferences, *, weights: Sequence[float] | None = None,
                 fixed: Sequence[Hub] = (), objective: Objective | str = Objective.COST):
        self.net = network
        self.objective = Objective.parse(objective) if isinstance(objective, str) \
            else objective
        self.kind = _KIND[self.objective]
        self.prefs = prefs
        ids = [h.id for h in fixed]
        clash = sorted({h.id for h in candidates} & set(ids))
        if clash:
            raise PlacementError("a candidate has the id of a fixed hub", field="--candidates",
                                 value=clash[0])
        if prefs.max_transitions < 2:
            raise PlacementError("with fewer than 2 mode changes no journey uses a hub",
                                 field="max_transitions", value=prefs.max_transitions)
        self.hubs = [*fixed, *candidates]
        self.k = len(self.hubs)
        self.fixed = np.zeros(self.k, dtype=bool)
        self.fixed[:len(fixed)] = True
        self.candidate = ~self.fixed
        weights = [1.0] * len(pairs) if weights is None else list(weights)
        if len(weights) != len(pairs):
            raise PlacementError("one weight per O-D pair", field="--weights",
                                 value=len(weights))
        self.state = HubState(self.hubs, network.params)
        self.tables = HubTables(network, self.state)
        self._set_pairs(pairs, weights)
        self._set_legs()

    # ----------------------------------------------------------------- set-up
    def _set_pairs(self, pairs, weights) -> None:
        net, tables = self.net, self.tables
        keep, metres, self.left_out = [], [], []
        for pair, w in zip(pairs, weights, strict=True):
            if not pair.valid:
                self.left_out.append((pair.id, pair.reason))
                continue
            eo, ed = net.edge_index[pair.origin.edge], net.edge_index[pair.destination.edge]
            m, _ = tables.direct_walk((eo, pair.origin.pos_m), (ed, pair.destination.pos_m),
                                      INF)
            if not math.isfinite(m):
                self.left_out.append((pair.id, "walking cannot connect origin and destination"))
                continue
            keep.append((pair, w))
            metres.append(m)
        if not keep:
            raise PlacementError("no O-D pair can be walked, nothing to place hubs for",
                                 field="--od", value=len(pairs))
        for rid, why in self.left_out:
            log.warning("O-D pair %s left out: %s", rid, why)
        self.pairs = [p for p, _ in keep]
        self.weight = np.array([w for _, w in keep], dtype=float)
        if self.weight.sum() <= 0:
            raise PlacementError("the O-D weights sum to zero", field="--weights",
                                 value=float(self.weight.sum()))
        ws = tables.walk_speed
        aw = self.prefs.factor(Mode.WALK)
        self.walk_t = np.array(metres) / ws
        self.walk_c = aw * self.walk_t
        o_edges = np.array([net.edge_index[p.origin.edge] for p in self.pairs])
        d_edges = np.array([net.edge_index[p.destination.edge] for p in self.pairs])
        self.wo_t = tables.walk_to_places(o_edges, np.array([p.origin.pos_m for p in self.pairs],
                                                            dtype=float)) / ws
        self.wd_t = tables.walk_to_places(d_edges, np.array([p.destination.pos_m
                                                             for p in self.pairs],
                                                            dtype=float)) / ws

    def _set_legs(self) -> None:
        """Per vehicle mode the ride legs (cost = factor x time) and the masks where a
        vehicle can be taken (a charged vehicle) and left (a free dock); the walk legs."""
        prefs, tables, net = self.prefs, self.tables, self.net
        self.modes = [m for m in VEHICLE_MODES if m in tables.ride and prefs.allows(m)]
        self.leg_t = {m: np.ascontiguousarray(tables.ride[m].R) for m in self.modes}
        self.leg_t[Mode.WALK] = np.ascontiguousarray(tables._W_s)
        self.leg_c = {m: self.leg_t[m] * prefs.factor(m) for m in self.leg_t}
        self.leg_t_T = {m: np.ascontiguousarray(v.T) for m, v in self.leg_t.items()}
        self.leg_c_T = {m: np.ascontiguousarray(v.T) for m, v in self.leg_c.items()}
        self.pick = {m: self.state.best_soc[m] >= 0 for m in self.modes}
        self.drop = {m: self.state.free_docks[m] > 0 for m in self.modes}
        self.pick[Mode.WALK] = self.drop[Mode.WALK] = np.ones(self.k, dtype=bool)
        self.change = {(a, b): change_time_s(net, a, b) for a in (Mode.WALK, *self.modes)
                       for b in (Mode.WALK, *self.modes) if a is not b}
        self.legs_max = self.prefs.max_transitions - 1

    # ----------------------------------------------------------------- labels
    def _product(self, x, tx, rows, m, transpose=False):
        """Min-plus of the (cost, time) labels ``x``, ``tx`` over ``rows`` with mode m's legs
        (``transpose``: legs into the rows, for the backward labels)."""
        out = np.empty_like(x)
        tout = np.empty_like(x)
        mc = (self.leg_c_T if transpose else self.leg_c)[m]
        mt = (self.leg_t_T if transpose else self.leg_t)[m]
        minplus(x, tx, rows.astype(np.int64), mc, mt, self.walk_c, out, tout)
        return out, tout

    def labels(self, open_: np.ndarray) -> Labels:
        """The best journey of every pair with the hubs of ``open_`` open, and through each
        hub (see the module's docstring)."""
        open_ = np.asarray(open_, dtype=bool)
        modes = (Mode.WALK, *self.modes)
        aw = self.prefs.factor(Mode.WALK)
        L = self.legs_max
        fwd = {(0, Mode.WALK): (aw * self.wo_t, self.wo_t.copy())}
        for leg in range(1, L + 1):
            for s in modes:
                ready = _best_of([(c + self.change[(m, s)], t + self.change[(m, s)])
                                  for (lv, m), (c, t) in fwd.items() if lv == leg - 1
                                  and m is not s])
                rows = np.flatnonzero(open_ & self.pick[s])
                if ready is None or rows.size == 0:
                    continue
                c, t = self._product(*ready, rows, s)
                if s is not Mode.WALK:
                    c[:, ~self.drop[s]] = INF
                fwd[(leg, s)] = (c, t)
        back: dict = {}  # at most r more legs: (r, m) -> (cost, time)
        exact = {}
        for s in self.modes:  # r = 0: leave the vehicle, walk to the destination
            ch = self.change[(s, Mode.WALK)]
            exact[s] = (aw * self.wd_t + ch, self.wd_t + ch)
        for m in modes:
            back[(0, m)] = exact.get(m, (np.full_like(self.wd_t, INF),) * 2)
        for r in range(1, L + 1):
            onward = {}
            for s in modes:
                if s not in exact:
                    continue
                cols = np.flatnonzero(open_ & self.drop[s])
                if cols.size == 0:
                    continue
                c, t = self._product(*exact[s], cols, s, transpose=True)
                c[:, ~self.pick[s]] = INF
                onward[s] = (c, t)
            exact = {}
            for m in modes:
                got = _best_of([(c + self.change[(m, s)], t + self.change[(m, s)])
                                for s, (c, t) in onward.items() if s is not m])
                if got is not None:
                    exact[m] = got
                    back[(r, m)] = _best_of([back[(r - 1, m)], got])
                else:
                    back[(r, m)] = back[(r - 1, m)]
        via = _best_of([(c + back[(L - leg, m)][0], t + back[(L - leg, m)][1])
                        for (leg, m), (c, t) in fwd.items()])
        if via is None:  # fwd holds the walk from the origin at least
            raise RuntimeError("no journey kind to label")
        at_open = np.where(open_[None, :], via[0], INF)
        h = np.argmin(at_open, axis=1) if self.k else np.zeros(len(self.pairs), dtype=int)
        rows = np.arange(len(self.pairs))
        best_c, best_t = at_open[rows, h], via[1][rows, h]
        use = best_c < self.walk_c - _EPS
        cost = np.where(use, best_c, self.walk_c)
        time = np.where(use, best_t, self.walk_t)
        return Labels(open_.copy(), cost, time, via[0], via[1])

    # -------------------------------------------------------------- objective
    def values(self, cost: np.ndarray, time: np.ndarray) -> np.ndarray:
        """Per pair (or per pair x hub) objective value of journeys of this cost and time."""
        walk_c = self.walk_c.reshape((-1,) + (1,) * (cost.ndim - 1))
        walk_t = self.walk_t.reshape(walk_c.shape)
        use = cost < walk_c - _EPS
        if self.kind == 0:
            return np.where(use, walk_c - cost, 0.0)
        if self.kind == 1:
            return use.astype(float)
        return np.where(use, walk_t - time, 0.0)

    def score(self, labels: Labels) -> float:
        """The objective of a labelling: weighted mean over the pairs."""
        return float(self.weight @ self.values(labels.cost, labels.time)) / self.weight.sum()

    def gains(self, labels: Labels) -> np.ndarray:
        """(k,) the objective's exact change when each closed hub opens (-inf for open ones)."""
        better = labels.via < labels.cost[:, None] - _EPS
        new_c = np.where(better, labels.via, labels.cost[:, None])
        new_t = np.where(better, labels.via_t, labels.time[:, None])
        delta = self.values(new_c, new_t) - self.values(labels.cost, labels.time)[:, None]
        out = (self.weight @ delta) / self.weight.sum()
        out[labels.open] = -INF
        return out

    def evaluate(self, open_: np.ndarray) -> float:
        return self.score(self.labels(open_))

    def summary(self, labels: Labels) -> dict:
        """Plain figures of a labelling: objective, vehicle share, mean cost and time."""
        w = self.weight / self.weight.sum()
        use = labels.cost < self.walk_c - _EPS
        return {"objective": float(self.score(labels)), "vehicle_share": float(w @ use),
                "mean_cost_s": float(w @ labels.cost), "mean_time_s": float(w @ labels.time)}

    def restricted(self, max_transitions: int) -> PlacementProblem:
        """The same problem (sharing its tables) for journeys of at most ``max_transitions``
        mode changes: 2 is the one-rental case of the bound."""
        if max_transitions == self.prefs.max_transitions:
            return self
        out = copy.copy(self)
        out.prefs = Preferences(dict(self.prefs.alpha), self.prefs.banned, max_transitions)
        out.legs_max = max_transitions - 1
        return out

    def mask(self, ids: Sequence[str]) -> np.ndarray:
        index = {h.id: i for i, h in enumerate(self.hubs)}
        out = np.zeros(self.k, dtype=bool)
        out[[index[i] for i in ids]] = True
        return out


def _best_of(items) -> tuple[np.ndarray, np.ndarray] | None:
    """Elementwise cheapest of (cost, time) pairs of equal shape (ties: the first); None if
    there are none."""
    best = None
    for c, t in items:
        if best is None:
            best = (c.copy(), t.copy())
            continue
        better = c < best[0]
        best[0][better] = c[better]
        best[1][better] = t[better]
    return best

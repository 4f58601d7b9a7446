"""The exact router: the optimum of the model in ``docs/MODEL.md``.

Every journey is an alternation of hubs: origin -walk-> h1 -(ride | walk)-> h2 ... -walk->
destination, with a mode change at each hub. The precompute is the :mod:`.tables` (hub to
junction walking distances, hub x hub walking matrix W, hub x hub ride times R_s with the range
of each pickup hub's best vehicle applied).

Query: a layered dynamic programme over the number of mode changes t = 0..T_max. Arrival costs
at hubs per mode are vectors; a ride is a min-plus product of the vector with T_s, a walk between
hubs one with W. Rows that cannot beat the best journey known are pruned, and the rides found
while a product runs tighten that bound (``_kernels.layered_query``, set up from the walks and
the hub state's arrays inside ``_kernels.exact_query``: one compiled call per solve). Bans, alpha,
docks (free-dock mask on arrivals) and stock (mask on pickups) are applied per query. Walk-only is
always a candidate; its exact distance is computed only when the triangle-inequality lower bound
max_h |w(o,h) - w(h,d)| does not rule it out.

A vehicle-to-vehicle change at a hub offering both counts one transition; re-renting the same mode
at the same hub (a battery swap) is dock + zero-length walk + unlock, two transitions.
"""

from __future__ import annotations

import itertools
import math
import time

import numpy as np

from .._kernels import exact_query
from ..journey import Journey, Leg, Place, Status
from ..modes import VEHICLE_MODES, Mode
from ..preferences import Preferences
from ._legs import change_time_s
from .base import found, invalid_query
from .tables import HoldsTables, HubTables

INF = math.inf
_EPS = 1e-9


class ExactRouter(HoldsTables):
    """Exact multi-modal router over a hub layout: the query over the :class:`HubTables` it
    holds (``tables``; the study's heuristics may share them).

    Parameters
    ----------
    network : the network, with live edge speeds (see :meth:`Network.update_speeds`).
    state : live hub state; the router reads stock, charge and holds from it on every query.
    """

    name = "exact"
    exact = True

    def __init__(self, network, state):
        self.net, self.state = network, state
        # a ride's range is checked when a journey would use it
        self.tables = HubTables(network, state, lazy=True)
        #: per (modes, T_max): the kernel's mode indices, the change times and the parent
        #: buffers (each solve writes the parents it reads back)
        self._fixed: dict[tuple, tuple] = {}

    def route(self, origin: Place, destination: Place, prefs: Preferences) -> Journey:
        """The optimal journey from ``origin`` to ``destination`` for ``prefs``.

        A place off the walking network, or beyond its edge, gives ``Status.INVALID``."""
        t_start = time.perf_counter()
        t = self.tables
        bad = invalid_query(self.net, origin, destination, self.name, self.exact)
        if bad is not None:
            return bad
        t.refresh()
        net = self.net
        eo, ed = net.edge_index[origin.edge], net.edge_index[destination.edge]
        wo, wd = t.place_walk(eo, origin.pos_m), t.place_walk(ed, destination.pos_m)
        aw = prefs.factor(Mode.WALK)
        ws = t.walk_speed
        k = t.k
        modes = [m for m in VEHICLE_MODES if m in t.ride and prefs.allows(m)]
        tmax = prefs.max_transitions

        best, walk_lb = INF, 0.0  # the walk-only bounds: via a hub, and from below
        final = None  # (cost, steps): steps are (hub, arrival mode), first to last
        if k and modes:
            fixed = self._fixed.get((tuple(modes), tmax))
            if fixed is None:  # what the query's modes and T_max make (kept)
                every = (Mode.WALK, *modes)
                fixed = self._fixed[(tuple(modes), tmax)] = (
                    every, np.array([VEHICLE_MODES.index(m) for m in modes], dtype=np.int64),
                    np.array([[change_time_s(net, a, b) for b in every] for a in every]),
                    (np.empty((tmax + 1, len(every), k), dtype=np.int64),
                     np.empty((tmax + 1, len(every), k), dtype=np.int64)))
            every, ride_of, change, par = fixed
            alphas = np.array([prefs.factor(m) for m in modes])
            while True:  # rides still at a lower bound (stale rows, unchecked ranges) are
                # made exact, then the query is solved again: lower bounds elsewhere keep the
                # journey found optimal
                cost, layer, hub, mode, best, walk_lb = exact_query(
                    wo, wd, aw, ws, t.R_all, ride_of, t._W_s, self.state.query_arrays, alphas,
                    change, tmax, par[0], par[1])
                if layer < 0:
                    break
                steps = self._steps(layer, hub, mode, par, every)
                if not any(t.settle(t.ride[m2], h1, h2)
                           for (h1, _), (h2, m2) in itertools.pairwise(steps)
                           if m2 is not Mode.WALK):
                    best = cost
                    final = (cost, steps)
                    break
        elif k:  # walking only: the bound on its length
            best = aw * float((wo + wd).min()) / ws
        # walk-only, unless the lower bound rules it out
        walk_only = None
        if final is None or walk_lb < best:
            limit = best * ws / aw + 1e-6  # best: the best journey, or the via-hub walk bound
            metres, path = t.direct_walk((eo, origin.pos_m), (ed, destination.pos_m), limit)
            if path is not None and (final is None or aw * metres / ws <= best + _EPS):
                walk_only = (metres, path)
        solve_ms = (time.perf_counter() - t_start) * 1e3
        if walk_only is not None:
            metres, path = float(walk_only[0]), walk_only[1]
            leg = Leg(Mode.WALK, tuple(net.edge_ids[e] for e in path), origin.pos_m,
                      destination.pos_m, net.walked_m(len(path), metres), metres / ws)
            return found(net, (leg,), aw * leg.time_s, self.name, True, t_start)
        if final is None:
            return Journey(Status.NO_JOURNEY, algorithm=self.name, solve_ms=solve_ms,
                           reason="no walk or hub journey connects origin and destination")
        return found(net, self._legs(final[1], origin, destination, eo, ed), final[0],
                     self.name, True, t_start)

    @staticmethod
    def _steps(layer: int, hub: int, mode: int, par, every) -> list[tuple[int, Mode]]:
        """(hub, arrival mode) of a journey's hubs, first to last, from the kernel's parents."""
        steps = [(hub, every[mode])]
        while layer > 0:
            hub, mode = int(par[0][layer, mode, hub]), int(par[1][layer, mode, hub])
            steps.append((hub, every[mode]))
            layer -= 1
        return steps[::-1]

    def _legs(self, steps, origin: Place, destination: Place, eo: int, ed: int) -> list[Leg]:
        t = self.tables
        legs: list[Leg] = [t.place_leg(steps[0][0], eo, origin.pos_m, toward_hub=True)]
        for (h1, _), (h2, m2) in itertools.pairwise(steps):
            legs.append(t.hub_leg(h1, h2) if m2 is Mode.WALK else t.ride_leg(m2, h1, h2))
        legs.append(t.place_leg(steps[-1][0], ed, destination.pos_m, toward_hub=False))
        return legs


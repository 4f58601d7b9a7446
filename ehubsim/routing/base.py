"""What every router is: the :class:`Router` protocol, and the check of a query's places."""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Mapping
from typing import Protocol, runtime_checkable

import numpy as np

from ..journey import Journey, Leg, Place, Status
from ..modes import Mode
from ..network import Network
from ..preferences import Preferences
from ._legs import change_time_s


@runtime_checkable
class Router(Protocol):
    """A routing algorithm over a network and a live hub state (``make_router`` builds one).

    ``route`` answers one query; the closed loop also calls ``nearest_dock`` (a rider at a full
    hub rides on), ``prefetch_speeds`` (measured edge speeds that will be applied later; a
    router may start work on them) and ``close`` (release workers)."""

    name: str
    exact: bool

    def route(self, origin: Place, destination: Place, prefs: Preferences) -> Journey:
        """The best journey this algorithm finds; ``Status.INVALID`` for a bad place."""
        ...

    def nearest_dock(self, mode: Mode, hub: int, soc: float) -> Leg | None:
        """The fastest ride from hub index ``hub`` to another hub of ``mode`` with a free dock,
        within the range of a vehicle at ``soc``; None if there is none."""
        ...

    def prefetch_speeds(self, measured: np.ndarray,
                        pace: Mapping[Mode, float] | None = None) -> None: ...

    def close(self) -> None: ...


def place_problem(net: Network, place: Place, what: str, mode: Mode = Mode.WALK) -> str:
    """Why ``place`` cannot start or end a leg of ``mode`` on ``net`` ('' if it can)."""
    idx = net.index_of(place.edge) if isinstance(place.edge, str) else None
    if idx is None:
        return f"unknown {what} edge {place.edge!r}"
    if not net.allows[mode][idx]:
        return (f"{what} edge {place.edge!r} does not allow {mode} "
                f"(vClass {net.params[mode].vclass})")
    length = float(net.length_m[idx])
    pos = place.pos_m
    if isinstance(pos, bool) or not isinstance(pos, (int, float)) or not math.isfinite(pos) \
            or not 0.0 <= pos <= length:
        return f"{what} position {pos!r} is outside edge {place.edge!r} (length {length:.2f} m)"
    return ""


def invalid_query(net: Network, origin: Place, destination: Place, algorithm: str,
                  exact: bool) -> Journey | None:
    """An ``INVALID`` journey naming the first bad place, or None if both can be walked."""
    eo, ed, po, pd = origin.edge, destination.edge, origin.pos_m, destination.pos_m
    if type(eo) is str and type(ed) is str and type(po) is float and type(pd) is float:
        length = net.walk_length_m  # places on walkable edges, within them: nothing more
        lo, ld = length.get(eo), length.get(ed)
        if lo is not None and ld is not None and 0.0 <= po <= lo and 0.0 <= pd <= ld:
            return None
    for place, what in ((origin, "origin"), (destination, "destination")):
        why = place_problem(net, place, what)
        if why:
            return Journey(Status.INVALID, algorithm=algorithm, exact=exact, reason=why)
    return None


def found(net: Network, legs, cost: float, name: str, exact: bool, t0: float, *,
          reason: str = "") -> Journey:
    """The journey a router found: its legs, its cost, its travel time (the legs' and the mode
    changes' between them, docking and unlocking) and the time since ``t0`` (perf_counter);
    every router ends a successful query here."""
    legs = tuple(legs)
    travel = sum(leg.time_s for leg in legs) + sum(
        change_time_s(net, a.mode, b.mode) for a, b in itertools.pairwise(legs))
    return Journey(Status.OK, legs, cost, travel, name, exact,
                   (time.perf_counter() - t0) * 1e3, reason=reason)

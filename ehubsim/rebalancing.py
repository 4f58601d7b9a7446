"""Rebalancing: which vehicles an operator's vans move between hubs, planned each interval.

A scenario's ``policies: {rebalancing: {...}}`` (checked by :func:`parse_rebalancing`)::

    rebalancing:
      vans: 2              # vans in SUMO's traffic (a delivery vType)
      capacity: 12         # vehicles a van carries
      interval_s: 600      # moves are planned this often
      strategy: optimal    # threshold | optimal
      depot: HUB_ID        # where the vans start (default: the first hub)
      handling_s: 20       # per vehicle loaded, unloaded or swapped
      low: 0.2             # a hub mode below this fill (expected at the interval's end) receives
      high: 0.8            # ... above this one gives, each to the target fill
      target: 0.5
      modes: [ebike, escooter]   # what vans carry (not e-cars: a car is driven, not loaded)
      swap: false          # vans also swap the batteries of vehicles below swap_below
      swap_below: 0.5

Both strategies move the same vehicles - from hub modes expected above ``high`` down to
``target``, to those expected below ``low`` up to it - and differ in who sends to whom:
``threshold`` fills the neediest hub from its nearest giver first (greedy), ``optimal`` solves
the min-cost transport problem on driving times (networkx's network simplex), which moves as
many vehicles as the givers and receivers allow at the least total driving time. This module is
plain Python; :mod:`ehubsim.loop.vans` drives the vans in SUMO.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from .errors import ScenarioError
from .modes import Mode

STRATEGIES = ("threshold", "optimal")
CARRIED = (Mode.EBIKE, Mode.ESCOOTER)  #: the modes a van may carry


@dataclass(frozen=True)
class Rebalancing:
    """The operator's vans (see the module's docstring for each key)."""

    vans: int = 2
    capacity: int = 12
    interval_s: float = 600.0
    strategy: str = "optimal"
    depot: str | None = None
    handling_s: float = 20.0
    low: float = 0.2
    high: float = 0.8
    target: float = 0.5
    modes: tuple[Mode, ...] = CARRIED
    swap: bool = False
    swap_below: float = 0.5


_NUMBERS = {"vans": (1, True), "capacity": (1, True), "interval_s": (1, False),
            "handling_s": (0, False), "low": (0, False), "high": (0, False),
            "target": (0, False), "swap_below": (0, False)}


def parse_rebalancing(doc, path=None, where: str = "policies.rebalancing"
                      ) -> Rebalancing | None:
    """A ``rebalancing:`` mapping as :class:`Rebalancing` (None: no vans), every key checked."""
    if doc is None or doc is False:
        return None
    if isinstance(doc, Rebalancing):
        return doc
    if not isinstance(doc, Mapping):
        raise ScenarioError("must be a mapping of rebalancing settings, or none", file=path,
                            field=where, value=doc)
    keys = set(Rebalancing.__dataclass_fields__)
    unknown = set(doc) - keys
    if unknown:
        key = sorted(map(str, unknown))[0]
        raise ScenarioError(f"unknown key; expected some of {sorted(keys)}", file=path,
                            field=f"{where}.{key}", value=key)
    out: dict = {}
    for key, (minimum, integer) in _NUMBERS.items():
        if key not in doc:
            continue
        v = doc[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or v < minimum or (integer and v != int(v)):
            raise ScenarioError(f"must be a {'whole ' if integer else ''}number >= {minimum}",
                                file=path, field=f"{where}.{key}", value=v)
        if key in ("low", "high", "target", "swap_below") and v > 1:
            raise ScenarioError("must be a fill share in [0, 1]", file=path,
                                field=f"{where}.{key}", value=v)
        out[key] = int(v) if integer else float(v)
    if "strategy" in doc:
        if doc["strategy"] not in STRATEGIES:
            raise ScenarioError(f"must be one of {list(STRATEGIES)}", file=path,
                                field=f"{where}.strategy", value=doc["strategy"])
        out["strategy"] = doc["strategy"]
    if "depot" in doc:
        if doc["depot"] is not None and (isinstance(doc["depot"], bool)
                                         or not isinstance(doc["depot"], (str, int))):
            raise ScenarioError("must be a hub id", file=path, field=f"{where}.depot",
                                value=doc["depot"])
        out["depot"] = None if doc["depot"] is None else str(doc["depot"])
    if "swap" in doc:
        if not isinstance(doc["swap"], bool):
            raise ScenarioError("must be true or false", file=path, field=f"{where}.swap",
                                value=doc["swap"])
        out["swap"] = doc["swap"]
    if "modes" in doc:
        names = doc["modes"]
        if not isinstance(names, list) or not names:
            raise ScenarioError(f"must be a non-empty list of {[m.value for m in CARRIED]}",
                                file=path, field=f"{where}.modes", value=names)
        modes = []
        for name in names:
            mode = Mode.parse(str(name), file=path, field=f"{where}.modes", error=ScenarioError)
            if mode not in CARRIED:
                raise ScenarioError(f"a van carries {[m.value for m in CARRIED]} (an e-car is "
                                    "driven, not loaded)", file=path, field=f"{where}.modes",
                                    value=name)
            if mode not in modes:
                modes.append(mode)
        out["modes"] = tuple(modes)
    reb = Rebalancing(**out)
    if not reb.low <= reb.target <= reb.high:
        raise ScenarioError("must hold low <= target <= high", file=path,
                            field=f"{where}.target",
                            value={"low": reb.low, "target": reb.target, "high": reb.high})
    return reb


@dataclass(frozen=True)
class Move:
    """``count`` vehicles of ``mode`` from hub index ``src`` to hub index ``dst``."""

    src: int
    dst: int
    mode: Mode
    count: int


def imbalance(expected: float, capacity: int, reb: Rebalancing) -> int:
    """What a hub mode gives (> 0) or needs (< 0), expecting ``expected`` vehicles at the
    interval's end with ``capacity`` docks: down or up to the target fill, past the thresholds
    only."""
    if capacity <= 0:
        return 0
    fill = expected / capacity
    goal = reb.target * capacity
    if fill > reb.high:
        return max(0, math.floor(expected - goal))
    if fill < reb.low:
        return -max(0, math.ceil(goal - expected))
    return 0


def plan_moves(strategy: str, mode: Mode, give: Mapping[int, int], need: Mapping[int, int],
               cost: Callable[[int, int], float]) -> list[Move]:
    """The moves of one mode: ``give`` (hub -> vehicles it can spare), ``need`` (hub ->
    vehicles it lacks), ``cost(a, b)`` the driving time from a to b (inf: unreachable)."""
    givers = sorted(h for h, n in give.items() if n > 0)
    takers = sorted(h for h, n in need.items() if n > 0)
    if not givers or not takers:
        return []
    if strategy == "threshold":
        return _greedy(mode, give, need, givers, takers, cost)
    return _transport(mode, give, need, givers, takers, cost)


def _greedy(mode, give, need, givers, takers, cost) -> list[Move]:
    left = {h: int(give[h]) for h in givers}
    moves = []
    for b in sorted(takers, key=lambda h: (-need[h], h)):  # the neediest first
        want = int(need[b])
        for a in sorted(givers, key=lambda h: (cost(h, b), h)):
            if want <= 0:
                break
            if left[a] <= 0 or not math.isfinite(cost(a, b)):
                continue
            n = min(want, left[a])
            moves.append(Move(a, b, mode, n))
            left[a] -= n
            want -= n
    return moves


def _transport(mode, give, need, givers, takers, cost) -> list[Move]:
    """The min-cost transport problem, as many vehicles moved as can be: an unmoved vehicle
    costs more than any two moves, so the simplex moves first and drives least second."""
    import networkx as nx

    g = nx.DiGraph()
    supply, demand = sum(int(give[a]) for a in givers), sum(int(need[b]) for b in takers)
    arcs = {(a, b): round(cost(a, b)) for a in givers for b in takers
            if a != b and math.isfinite(cost(a, b))}
    big = 2 * max(arcs.values(), default=0) + 1
    for a in givers:
        g.add_node(("g", a), demand=-int(give[a]))
        g.add_edge(("g", a), "unmoved", weight=big)
    for b in takers:
        g.add_node(("t", b), demand=int(need[b]))
        g.add_edge("unmet", ("t", b), weight=big)
    g.add_node("unmoved", demand=supply)
    g.add_node("unmet", demand=-demand)
    g.add_edge("unmet", "unmoved", weight=0)
    for (a, b), w in arcs.items():
        g.add_edge(("g", a), ("t", b), weight=int(w))
    flow = nx.min_cost_flow(g)
    return [Move(a, b, mode, int(flow[("g", a)][("t", b)])) for (a, b) in sorted(arcs)
            if flow[("g", a)].get(("t", b), 0) > 0]


def moves_cost(moves: Sequence[Move], cost: Callable[[int, int], float]) -> tuple[int, float]:
    """(vehicles moved, total driving time of the moves, one trip per vehicle)."""
    return sum(m.count for m in moves), sum(m.count * cost(m.src, m.dst) for m in moves)

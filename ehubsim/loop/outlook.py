"""What each hub mode is expected to hold at a later time: the stock now, the pickups and
returns travellers and vans have planned before then, and the hub's recent net flow.

    expected vehicles(t) = available now - planned pickups before t (not held) + planned returns
                           before t + min(flow, 0) x (t - now)
    expected free docks(t) = free now - planned returns before t (dock not held) + planned pickups
                             before t - max(flow, 0) x (t - now)

The flow is learned online from the run's own pickups (-1) and returns (+1): an exponentially
decayed sum with time constant ``decay_s`` (``policies.expected_flow_s``), divided by it, in
vehicles per second. Only its drain is extrapolated (a hub that empties is expected to go on
emptying, one that fills is not counted on to fill: the returns that fill it are mostly planned
ones, counted already). Plain Python: the plugin tells it what was planned and what happened.
"""

from __future__ import annotations

import bisect
import math
from collections import defaultdict
from dataclasses import dataclass

from ..modes import Mode

Slot = tuple[int, Mode]


@dataclass(frozen=True)
class Planned:
    """One planned pickup (``delta`` < 0) or return (> 0) of ``abs(delta)`` vehicles."""

    slot: Slot
    time_s: float
    delta: int
    held: bool  #: the vehicle (pickup) or the dock (return) is held: already in the counts


class _Column:
    """One slot's planned entries in time order, with each one's four counts (unheld pickups,
    pickups, returns, returns without a held dock) in lists of their own: what others planned
    by a time is a bisection and four sums over list slices, not a walk over every plan."""

    __slots__ = ("counts", "entries", "times")

    def __init__(self):
        self.times: list[float] = []
        self.entries: list[Planned] = []
        self.counts: tuple[list[int], ...] = ([], [], [], [])

    def add(self, e: Planned) -> None:
        j = bisect.bisect_right(self.times, e.time_s)
        self.times.insert(j, e.time_s)
        self.entries.insert(j, e)
        for column, n in zip(self.counts, _counts(e), strict=True):
            column.insert(j, n)

    def remove(self, e: Planned) -> None:
        j = bisect.bisect_left(self.times, e.time_s)
        while self.entries[j] is not e:  # an entry is its identity (ties in time are rare)
            j += 1
        del self.times[j], self.entries[j]
        for column in self.counts:
            del column[j]

    def before(self, t: float) -> list[int]:
        i = bisect.bisect_right(self.times, t)
        return [sum(column[:i]) for column in self.counts]


def _counts(e: Planned) -> tuple[int, int, int, int]:
    if e.delta < 0:
        return (0 if e.held else -e.delta), -e.delta, 0, 0
    return 0, 0, e.delta, (0 if e.held else e.delta)


class Outlook:
    def __init__(self, decay_s: float):
        self.decay_s = float(decay_s)
        self._by_owner: dict[str, list[Planned]] = {}
        self._by_slot: dict[Slot, _Column] = defaultdict(_Column)
        self._flow: dict[Slot, tuple[float, float]] = {}  # slot -> (decayed sum, at time)

    # -------------------------------------------------------------- planned
    def plan(self, owner: str, entries: list[Planned]) -> None:
        """``owner``'s planned pickups and returns, replacing any it had."""
        self.forget(owner)
        if not entries:
            return
        self._by_owner[owner] = list(entries)
        for e in entries:
            self._by_slot[e.slot].add(e)

    def forget(self, owner: str) -> None:
        for e in self._by_owner.pop(owner, ()):
            self._by_slot[e.slot].remove(e)

    def done(self, owner: str, slot: Slot, sign: int) -> None:
        """``owner``'s first planned pickup (``sign`` -1) or return (+1) at ``slot`` happened
        (or will not): it is in the stock now."""
        entries = self._by_owner.get(owner)
        if not entries:
            return
        for i, e in enumerate(entries):
            if e.slot == slot and (e.delta > 0) == (sign > 0):
                del entries[i]
                self._by_slot[slot].remove(e)
                return

    # ----------------------------------------------------------------- flow
    def event(self, slot: Slot, now: float, delta: int) -> None:
        """A pickup (-1) or return (+1) happened at ``slot``."""
        if self.decay_s <= 0:
            return
        total, at = self._flow.get(slot, (0.0, now))
        self._flow[slot] = (total * math.exp(-(now - at) / self.decay_s) + delta, now)

    def flow(self, slot: Slot, now: float) -> float:
        """The slot's recent net flow, vehicles per second (> 0: filling)."""
        if self.decay_s <= 0 or slot not in self._flow:
            return 0.0
        total, at = self._flow[slot]
        return total * math.exp(-(now - at) / self.decay_s) / self.decay_s

    # ------------------------------------------------------------- expected
    def planned_before(self, slot: Slot, t: float, exclude: str | None = None
                       ) -> tuple[int, int, int, int]:
        """(unheld pickups, all pickups, returns, returns without a held dock) others planned
        at ``slot`` by ``t``."""
        column = self._by_slot.get(slot)
        if column is None:
            return 0, 0, 0, 0
        got = column.before(t)
        for e in self._by_owner.get(exclude, ()) if exclude is not None else ():
            if e.slot == slot and e.time_s <= t:  # the owner's own (a few entries)
                got = [a - b for a, b in zip(got, _counts(e), strict=True)]
        pick_free, pick, ret, ret_free = got
        return pick_free, pick, ret, ret_free

    def vehicles(self, slot: Slot, t: float, now: float, available: int,
                 exclude: str | None = None) -> float:
        pick_free, _, ret, _ = self.planned_before(slot, t, exclude)
        return available - pick_free + ret + min(self.flow(slot, now), 0.0) * max(0.0, t - now)

    def docks(self, slot: Slot, t: float, now: float, free: int,
              exclude: str | None = None) -> float:
        _, pick, _, ret_free = self.planned_before(slot, t, exclude)
        return free - ret_free + pick - max(self.flow(slot, now), 0.0) * max(0.0, t - now)

"""Rentals leaving hubs: apart in time, one at a time from an edge, across the street to a
ride on its other edge, and hub modes closed while SUMO cannot let their rentals out."""

from __future__ import annotations

import bisect
import logging

from .state import LoopState
from .traveller import (
    Traveller,
)

log = logging.getLogger(__name__)



class HubExits(LoopState):
    """Part of :class:`~ehubsim.loop.plugin.EhubPlugin` (a mixin: it works on the plugin's
    state)."""

    def _cross(self, tr: Traveller, pid: str, edge: str, pos: float) -> float:
        """A rider at a hub whose next leg starts on the street's other edge crosses to it;
        returns the crossing's time (0 if none)."""
        road, index = self.bridge.road(pid), self.net.edge_index
        if road != edge and road in index and self.net.opposite[index[road]] == index[edge]:
            metres = self.bridge.lane_pos(pid) + float(self.net.length_m[index[edge]]) - pos
            tr.stages["cross"] = self.bridge.append_walk(
                pid, (road, edge), pos, speed_mps=max(metres, 1.0) / self.policy.cross_s)
            return self.policy.cross_s
        return 0.0

    def _watch_exits(self, on_net: set[str]) -> None:
        """Close the hub modes whose rentals SUMO has not inserted (not in ``on_net``)
        exit_wait_s after their unlocking, and open again those it has inserted since."""
        stuck = set()
        for _, tr in self._off_net(on_net):
            rental = tr.ride
            if tr.current is None:
                continue
            unlocked = tr.current.start_s + self.net.params[rental.mode].pickup_s
            if self.now - unlocked > self.policy.exit_wait_s + self.policy.hub_departure_gap_s:
                stuck.add((rental.from_hub, rental.mode))
        for key in sorted(self._closed_exits - stuck, key=lambda k: (k[0], k[1].value)):
            self.state.close(*key, closed=False)
        for key in sorted(stuck - self._closed_exits, key=lambda k: (k[0], k[1].value)):
            self.state.close(*key)
            self.exits_closed += 1
        self._closed_exits = stuck

    def _leave_at(self, hub: int, now: float, earliest: float) -> float:
        """The first time from ``earliest`` a rental may leave ``hub``: hub_departure_gap_s
        from every other rental's departure there (booked)."""
        times = self._leaving.setdefault(hub, [])
        times[:] = [s for s in times if s > now - self.policy.hub_departure_gap_s]
        t = earliest
        for s in times:
            if s >= t + self.policy.hub_departure_gap_s:
                break
            if s > t - self.policy.hub_departure_gap_s:
                t = s + self.policy.hub_departure_gap_s
        bisect.insort(times, t)
        return t

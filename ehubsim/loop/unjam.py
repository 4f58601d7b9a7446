"""Riders under way kept moving: re-routed round jams, routed on from lane ends and held lane heads,
and off their vehicle in a queue that stands (every one a policy of :mod:`ehubsim.policies`)."""

from __future__ import annotations

import logging

import numpy as np

from ..journey import Place
from ..ledger import RealisedLeg
from ..modes import VEHICLE_MODES, Mode
from ..routing.shortest import faster_routes, route_via_exits
from .state import LoopState
from .traveller import (
    PUSHED,
    Event,
    Traveller,
)

log = logging.getLogger(__name__)



class Unjamming(LoopState):
    """Part of :class:`~ehubsim.loop.plugin.EhubPlugin` (a mixin: it works on the plugin's
    state)."""

    def _reroute(self) -> None:
        """Riders under way whose rest of route the new speeds made reroute_gain_s slower than
        at free flow get a faster route to the same hub, if one gains that much (and
        reroute_share of the rest) within their vehicle's range, as a rider with a navigation
        app would (SUMO's own rerouting device on the rentals made SUMO 5.5x slower)."""
        delay = {m: self.net.delay_s(m) for m in VEHICLE_MODES}
        rides: dict[Mode, dict[str, tuple]] = {}
        for sumo_id, tr in self._under_way():
            rental = tr.ride
            if delay[rental.mode][rental.route].sum() < self.policy.reroute_gain_s:
                continue  # the whole route's delay bounds the rest's: not worth a look
            rest = self.bridge.rest_of_route(sumo_id)
            if rest is None or len(rest) < 2:
                continue
            params = self.net.params[rental.mode]
            slack = max(params.range_m(rental.soc) - tr.plan[0].leg.distance_m, 0.0)
            rides.setdefault(rental.mode, {})[sumo_id] = (
                [self.net.edge_index[e] for e in rest], slack)
        for mode, asks in rides.items():
            for sumo_id, path in faster_routes(self.net, mode, asks, delay[mode],
                                               min_gain_s=self.policy.reroute_gain_s,
                                               min_share=self.policy.reroute_share).items():
                self.bridge.set_route(sumo_id, [self.net.edge_ids[e] for e in path])
                self.rentals[sumo_id].ride.route = np.array(path, dtype=np.int64)
                self.rentals[sumo_id].ride.planned_s = None  # no longer the planned ride
                self.rerouted += 1

    def _under_way(self, on_net: set[str] | None = None) -> list[tuple[str, Traveller]]:
        """(SUMO vehicle id, rider) of the rentals on the network (``on_net``, else SUMO's
        list now) and not yet arrived."""
        on_net = self.bridge.vehicles() if on_net is None else on_net
        return [(sid, tr) for sid, tr in self.rentals.items()
                if sid in on_net and not tr.ride.arrived]

    def _off_net(self, on_net: set[str]) -> list[tuple[str, Traveller]]:
        """(SUMO vehicle id, rider) of the rentals not on the network (``on_net``) and not
        arrived, by id: not inserted yet, or removed by SUMO on the way (a few, found by one set
        difference)."""
        return [(sid, tr) for sid in sorted(self.rentals.keys() - on_net)
                if not (tr := self.rentals[sid]).ride.arrived]

    def _standing(self, on_net: set[str]) -> None:
        """Rentals standing at the end of a lane that does not lead on along their route, or
        held at its head by a link that stays closed, get the fastest route to the same hub
        that leaves through another edge their lane leads to (range unchecked: standing there
        the ride never ends; a flat battery docks at 0). Bike and scooter riders who have
        stood dismount_s get off and walk."""
        riding = [sid for sid, _ in self._under_way(on_net)]
        if not riding:
            return
        waits = self.bridge.standing(riding, self.policy.lane_end_wait_s)
        index = self.net.edge_index
        held = self.policy.lane_held_s
        for sid, (rest, exits) in self.bridge.at_lane_ends(waits, held).items():
            rental = self.rentals[sid].ride
            path = route_via_exits(self.net, rental.mode, [index[e] for e in rest],
                                   [index[e] for e in exits if e in index])
            if path is not None:
                self.bridge.set_route(sid, [self.net.edge_ids[e] for e in path])
                rental.route = np.array(path, dtype=np.int64)
                self.lane_ends += 1
        for sid, wait in waits.items():
            if wait >= self.policy.dismount_s and self.rentals[sid].ride.mode in PUSHED:
                self._dismount(sid)

    def _dismount(self, sid: str) -> None:
        """The rider of ``sid`` gets off where it stands, if the street has a footway, and walks
        the vehicle to the drop-off hub (docking it there as after a ride)."""
        walkable = self.net.allows[Mode.WALK]
        place = next((p for p in self.bridge.vehicle_places(sid)
                      if walkable[self.net.edge_index[p[0]]]), None)
        if place is None:
            return  # on a cycle path: looked at again in lane_end_check_s
        tr = self.rentals[sid]
        rental, now = tr.ride, self.now
        hub = self.state.hubs[rental.to_hub]
        walk = self._route(tr.record, Place(*place), Place(hub.edge, hub.pos_m),
                           self.walk_only[tr.spec.profile])
        if not walk.ok:
            return
        (leg,) = walk.legs
        pid = self._pid(tr.spec.id)
        tr.stages["walk"], tr.stages["hub"] = self.bridge.dismount(
            pid, sid, leg.edges, leg.to_pos_m, f"docking at hub {hub.id}")
        self._end_ride(tr, now)
        rental.walked_m = leg.distance_m
        tr.current = RealisedLeg(Mode.WALK, now, to_hub=hub.id, vehicle=rental.vehicle)
        tr.move(Event.GET_OFF)
        tr.token += 1
        self.dismounted += 1
        self._later(tr, self._walk_end(tr, leg, now))

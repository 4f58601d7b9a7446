"""A traveller's rides: pickup, unlocking and boarding, the ride's end, the drop-off."""

from __future__ import annotations

import logging

import numpy as np

from ..journey import Leg
from ..ledger import RealisedLeg
from ..sumo_bridge import WAIT_S
from .state import LoopState
from .traveller import (
    _RECHECK_S,
    Event,
    Phase,
    PlannedLeg,
    Rental,
    Traveller,
)

log = logging.getLogger(__name__)
STOCKOUT_COLUMNS = ["time_s", "traveller", "hub", "mode", "availability", "planned_arrival_s",
                    "expected_vehicles", "expected_by_plan"]



class Rides(LoopState):
    """Part of :class:`~ehubsim.loop.plugin.EhubPlugin` (a mixin: it works on the plugin's
    state)."""

    def _pickup(self, tr: Traveller, now: float, wait_s: float = 0.0) -> None:
        planned = tr.plan[0]
        leg = planned.leg
        a, b, mode = (*(self.hub_index[h] for h in leg.hubs), leg.mode)
        params = self.net.params[mode]
        if planned.vehicle is None:
            if self.state.available(a, mode) == 0:
                closed = self.state.closed(a, mode)
                self.counts.add(a, mode, "closed" if closed else "stockouts")
                if not closed:
                    self._stockout(tr, planned, a, mode, now)
                tr.stockouts += 1
                patience = self.patience[tr.spec.profile]
                if patience is not None and tr.stockouts >= patience:  # walks the rest
                    self.gave_up += tr.prefs is not self.walk_only[tr.spec.profile]
                    tr.prefs = self.walk_only[tr.spec.profile]
                self._replan(tr, a, now, "hub closed" if closed else "stock-out")
                return
            best = float(self.state.best_soc[mode][a])
            if params.range_m(best) < leg.distance_m - 1e-6:
                self.counts.add(a, mode, "low_soc")
                self._replan(tr, a, now, "charge too low")
                return
        vid = self.state.take(a, mode, planned.vehicle)
        if vid is None:  # a held vehicle is there; a free one was just counted
            raise RuntimeError(f"no {mode.value} to take at hub {leg.from_hub}")
        self.counts.add(a, mode, "pickups")
        self.outlook.done(self._pid(tr.spec.id), (a, mode), -1)
        self.outlook.event((a, mode), now, -1)
        dock_held = planned.dock
        planned.vehicle, planned.dock = None, False  # the rental carries them on
        self._ride(tr, leg, vid, self.state.soc[vid], a, b, dock_held, now, wait_s)
        tr.ride.planned_s = leg.time_s / planned.pace

    def _stockout(self, tr: Traveller, planned: PlannedLeg, hub: int, mode, now: float) -> None:
        """A row of ``stockouts.csv``: the stock-out, and what the plan expected to find."""
        expected = planned.expected
        foreseen = expected is not None and expected < 1
        self.expected_stockouts += foreseen
        self.ledger.log("stockouts.csv", STOCKOUT_COLUMNS, {
            "time_s": now, "traveller": tr.spec.id, "hub": self.state.hubs[hub].id,
            "mode": mode.value, "availability": self.sc.availability,
            "planned_arrival_s": "" if planned.arrival_s is None else round(planned.arrival_s, 2),
            "expected_vehicles": "" if expected is None else round(expected, 3),
            "expected_by_plan": int(foreseen)})

    def _ride(self, tr, leg: Leg, vid: str, soc: float, a: int, b: int, dock_held: bool,
              now: float, wait_s: float = 0.0) -> None:
        """Hand SUMO the rental and the rider's ride; the rider is free at the hub after
        ``wait_s`` (docking), then crosses the street if the ride leaves from its other edge,
        unlocks and boards."""
        pid = self._pid(tr.spec.id)
        tr.rides += 1
        sumo_id = f"{pid}_r{tr.rides}"
        tr.rental = Rental(vid, sumo_id, leg.mode, a, b, soc, dock_held,
                           np.fromiter((self.net.edge_index[e] for e in leg.edges), np.int64))
        tr.ride.exit = (a, leg.edges[0])
        self.rentals[sumo_id] = tr
        self.bridge.add_vehicle(sumo_id, leg.mode, leg.edges, leg.from_pos_m, leg.to_pos_m)
        tr.stages.pop("unlock", None)
        ready = now + wait_s + self._cross(tr, pid, leg.edges[0], leg.from_pos_m)
        unlock = 0.0 if tr.replan_at_dock else self.net.params[leg.mode].pickup_s
        board = self._leave_at(a, now, ready + unlock)
        hold = board > ready or tr.ride.exit in self._inserting
        if hold:  # a decision point: the plugin ends it at ``board``, or once the exit is free
            tr.stages["unlock"] = self.bridge.append_wait(
                pid, f"unlocking at hub {leg.from_hub}", board - ready + WAIT_S)
        tr.stages["ride"] = self.bridge.append_ride(pid, leg.edges[-1], sumo_id)
        tr.stages["hub"] = self.bridge.append_wait(pid, f"docking at hub {leg.to_hub}")
        self.bridge.end_stage(pid)
        tr.current = RealisedLeg(leg.mode, now, from_hub=leg.from_hub, to_hub=leg.to_hub,
                                 vehicle=vid)
        tr.token += 1
        if hold:
            tr.move(Event.UNLOCK)
            self._later(tr, board)
        else:
            self._boarded(tr, now)

    def _board(self, tr: Traveller, now: float) -> None:
        """A rider unlocking at a hub boards once its unlocking wait is current and the rental
        that left before it from the same edge is on the network; before that (it is still
        docking its last vehicle or crossing the street) it is looked at again. One whose
        unlocking wait ran out (WAIT_S) was boarded by SUMO itself."""
        pid = self._pid(tr.spec.id)
        current = self.bridge.current_role(pid, tr.stages)
        if current in (None, "hub"):  # gone, or already at the drop-off hub
            self._finish(tr, "failed", f"left SUMO while {tr.phase.value}", now)
        elif current == "ride":  # SUMO boarded it itself, and may have inserted the vehicle
            self._boarded(tr, now, watch=False)  # since
        elif current == "unlock" and tr.ride.exit not in self._inserting:
            self.bridge.end_stage(pid)
            self._boarded(tr, now)
        else:  # still docking its last vehicle, crossing, or its exit is busy
            self._later(tr, now + _RECHECK_S)

    def _boarded(self, tr: Traveller, now: float, *, watch: bool = True) -> None:
        """The rider is on its vehicle; ``watch``: its exit is busy until SUMO inserts it."""
        if watch:
            self._inserting[tr.ride.exit] = tr.ride.sumo_id
        tr.ride.boarded_s = now
        tr.move(Event.BOARD)
        tr.token += 1  # looked at on the vehicle's arrival, or once it is off the network
        # (EhubPlugin._riders_off_net: its docking wait is WAIT_S)

    def _end_ride(self, tr: Traveller, now: float) -> None:
        """The ride is over where SUMO left the rider: its leg closes with the metres SUMO
        drove, and the rental's charge drops by their energy."""
        rental = tr.ride
        del self.rentals[rental.sumo_id]
        params = self.net.params[rental.mode]
        driven_m, _ = self.bridge.last_stage(self._pid(tr.spec.id))
        energy = params.energy_wh(driven_m)
        rental.soc = max(rental.soc - energy / params.battery_wh, 0.0)
        if rental.planned_s is not None and rental.boarded_s is not None:
            self.pace.add(rental.mode, rental.planned_s,
                          now - rental.boarded_s - (params.start_s or 0.0))
        self._close_leg(tr, now, driven_m, energy)

    def _dropoff(self, tr: Traveller, now: float) -> None:
        rental = tr.ride
        mode, b = rental.mode, rental.to_hub
        params = self.net.params[mode]
        pid = self._pid(tr.spec.id)
        if tr.phase is Phase.PUSHING:  # walked here: the ride's leg and charge are closed
            self._close_leg(tr, now, rental.walked_m)
        else:
            docked_on = self.net.edge_ids[rental.route[-1]]  # the hub's own edge or its other
            if not rental.arrived or self.bridge.road(pid) != docked_on:
                # SUMO dropped the rider elsewhere: its vehicle was removed on the way
                self.bridge.remove_person(pid)
                self._finish(tr, "failed", "removed by SUMO mid-ride", now)
                return
            self._end_ride(tr, now)
        soc = rental.soc
        if rental.dock_held or self.state.can_dock(b, mode):
            self.state.dock(b, mode, rental.vehicle, soc, held=rental.dock_held)
            self.counts.add(b, mode, "dropoffs")
            self.outlook.done(pid, (b, mode), 1)
            self.outlook.event((b, mode), now, 1)
            dock_s = params.dropoff_s
            if dock_s > 0:
                self.bridge.append_wait(self._pid(tr.spec.id), f"docking at hub "
                                        f"{self.state.hubs[b].id}", dock_s)
            tr.rental = None
            tr.plan.pop(0)
            if tr.replan_at_dock:
                tr.replan_at_dock = False
                self._replan(tr, b, now, "after riding on from a full hub", count=False,
                             wait_s=dock_s)
            else:
                self._next_leg(tr, now, wait_s=dock_s)
            return
        # a full dock: ride on to the nearest hub of the mode with a free dock, then replan
        self.counts.add(b, mode, "full_docks")
        self.outlook.done(pid, (b, mode), 1)  # it will not return here
        nxt = self.router.nearest_dock(mode, b, soc)
        if nxt is None:
            self._finish(tr, "failed", "no hub with a free dock within range", now)
            return
        tr.record.replans += 1
        tr.replan_at_dock = True
        tr.plan[0] = PlannedLeg(nxt)
        self._ride(tr, nxt, rental.vehicle, soc, b, self.hub_index[nxt.hubs[1]], False, now)

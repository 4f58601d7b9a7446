"""The closed loop: a SUMO step listener that spawns, routes, inserts and tracks travellers.

Use from your own TraCI (or libsumo) script, in two lines::

    plugin = EhubPlugin.from_scenario("scenario.yaml", traci)   # after traci.start(...)
    traci.addStepListener(plugin)

Each step: read SUMO's events in one batch; at each traveller's decision point (a waiting stage
at a hub) pick up, dock, go on to another hub, or replan; every ``speed_interval_s`` give the
router the live edge speeds; every ``charge_interval_s`` recharge docked vehicles; spawn the
travellers due now, route them with the scenario's router and insert them. Every traveller
that enters ends in exactly one final record of the ledger, whatever ends the run
(:meth:`EhubPlugin.close`). :mod:`ehubsim.runner` starts, steps and closes SUMO around it.
"""

from __future__ import annotations

import dataclasses
import heapq
import logging
import time
from collections import Counter

import numpy as np
import traci.step

from ..demand import TravellerSpec, travellers
from ..hubs import HubCounters, HubState, has_chargers, load_layout
from ..journey import Leg, Place
from ..ledger import Ledger, RealisedLeg, TripRecord
from ..modes import VEHICLE_MODES, Mode, planning_params
from ..network import Network
from ..routing import make_router
from ..scenario import Scenario, load_scenario
from ..sumo_bridge import SumoBridge
from .books import Bookkeeping
from .exits import HubExits
from .outlook import Outlook, Planned
from .pace import Pace
from .rides import Rides
from .traveller import (
    _PRESENCE_CHECK_S,
    _RECHECK_S,
    Event,
    Phase,
    PlannedLeg,
    Traveller,
)
from .unjam import Unjamming
from .vans import Vans

log = logging.getLogger(__name__)
_EXPECT_ROUNDS = 3  #: re-solves of a plan whose hubs are expected short at its arrival


class EhubPlugin(Bookkeeping, HubExits, Rides, Unjamming, traci.step.StepListener):
    """The ehubsim closed loop over one SUMO run.

    Parameters
    ----------
    conn : ``libsumo``, ``traci`` or a ``traci.Connection``, already started.
    scenario : the validated scenario; ``network``, ``hubs``, ``demand`` and the ``ledger``
        are built from it unless given (the runner builds them before SUMO starts, so bad
        input fails first). ``notes`` go into the summary as they are (what the demand left
        out, warnings).
    """

    def __init__(self, conn, scenario: Scenario, *, network: Network | None = None,
                 hubs=None, demand: list[TravellerSpec] | None = None,
                 ledger: Ledger | None = None, notes: dict | None = None):
        self.sc = scenario
        self.policy = scenario.policies
        option = conn.simulation.getOption
        self.net = network or Network(scenario.net_file, planning_params(
            scenario.params, str(option("pedestrian.model")), float(conn.simulation.getDeltaT()),
            mesosim=str(option("mesosim")).lower() in ("true", "1"),
            dawdling=float(option("pedestrian.striping.dawdling"))))
        hubs = hubs if hubs is not None else load_layout(scenario.hubs, self.net)
        self.state = HubState(hubs, self.net.params)
        self.router = make_router(self.net, self.state, algorithm=scenario.algorithm,
                                  solver=scenario.solver, prune=scenario.prune)
        self.hub_index = self.state.index
        self.profiles = {p.name: p.prefs for p in scenario.profiles}
        self.patience = {p.name: p.max_stockouts for p in scenario.profiles}
        self.walk_only = {p.name: dataclasses.replace(p.prefs, banned=frozenset(VEHICLE_MODES))
                          for p in scenario.profiles}  # for those who give up on vehicles
        self.gave_up = 0
        self.rerouted = 0  #: rides given a faster route on the way
        self.lane_ends = 0  #: rides given a route on from a lane end they stood at
        self.dismounted = 0  #: riders who got off in a queue that stood and walked on
        self._next_lane_check = self.policy.lane_end_check_s
        self._closed_exits: set[tuple[int, Mode]] = set()
        self.exits_closed = 0
        if demand is None:
            built = travellers(scenario, self.net)
            demand = built.travellers
            notes = {"not_spawned": built.not_spawned, "invalid_od": built.invalid_od,
                     **(notes or {})}
        self.pending = list(demand)
        self.pending.reverse()  # pop() takes the earliest
        # numba compiles the router's kernels on first use (once after an install, ~15 s; later
        # runs load them in a moment): here, on the first travellers' trips, not in a step
        for first in self.pending[-20:]:
            self.router.route(first.origin, first.destination, self.profiles[first.profile])
        self.bridge = SumoBridge(conn, self.net.params)
        self.ledger = ledger if ledger is not None else \
            Ledger(scenario.output, chargers=has_chargers(hubs))
        self.ledger.hubs(self._hub_places())
        self._chargers = has_chargers(hubs)  #: the hub series says who charges and waits
        self.gbfs = None
        if (every := scenario.policies.gbfs_interval_s):
            from ..gbfs import FeedWriter

            self.gbfs = FeedWriter(scenario.output / "gbfs", self.state, self.net,
                                   start=self.policy.gbfs_start, ttl_s=every,
                                   base_url=self.policy.gbfs_base_url)
        self.notes = dict(notes or {})
        self.active: dict[str, Traveller] = {}
        self.rentals: dict[str, Traveller] = {}  # SUMO vehicle id -> rider
        self.counts = HubCounters(self.state.slots())
        self.initial_stock = {s: self.state.stock(*s) for s in self.state.slots()}
        self.lost: Counter = Counter()  # (mode, reason) of vehicles that never came back
        self.spawned = 0
        self.router_ms: list[float] = []
        self.plugin_s = 0.0
        self.closed = False
        now = self.now = self.bridge.time()
        self._next_speed = now
        self._speeds_due: tuple[float, np.ndarray, dict] | None = None
        self.pace = Pace(self.policy.pace_rides)  #: each vehicle mode's, from its own rides
        #: the stock each hub mode is expected to hold later (plans, vans, learned flow)
        self.outlook = Outlook(self.policy.expected_flow_s)
        self.expected_stockouts = 0  #: stock-outs the plan expected (fewer than 1 vehicle)
        reb = self.policy.rebalancing
        self.vans = Vans(reb, self) if reb is not None else None
        self._next_charge = now + scenario.policies.charge_interval_s
        self._next_series = now
        self._next_presence = now
        self._next_gbfs = now
        self._due: list[tuple[float, str, int]] = []  # (time, person, token) heap
        self._leaving: dict[int, list[float]] = {}  # hub -> when its rentals leave, sorted
        self._inserting: dict[tuple[int, str], str] = {}  # (hub, edge) -> rental boarded there
        # and not yet inserted by SUMO
        ridden = np.any([self.net.allows[m] for m in VEHICLE_MODES], axis=0)
        self.bridge.watch_edge_speeds([self.net.edge_ids[i] for i in np.flatnonzero(ridden)])
        # SUMO's nonInteracting model adds a step to each edge's walk unless it takes a whole
        # number of steps (MSPModel_NonInteracting::PState::computeDuration): n - 1 extra steps
        # for n edges is then a lower bound but for that rare case, where the look is 1 s late
        self._edge_step_s = 1.0 if self.bridge.pedestrian_model() == "nonInteracting" else 0.0
        self.bridge.show_hubs(hubs)

    @classmethod
    def from_scenario(cls, path, conn) -> EhubPlugin:
        return cls(conn, load_scenario(path))

    # ------------------------------------------------------------------ step
    def step(self, t=0) -> bool:
        """One step of the loop; returns False (listener done) once the run is closed."""
        if self.closed:
            return False
        start = time.perf_counter()
        now = self.now = self.bridge.time()  # the listener's argument is not the time
        try:
            ev = self.bridge.events()
            self._vehicles(ev)
            self._persons(ev, now)
            if self.vans is not None:
                self.vans.step(now, ev)
            if self._speeds_due is not None and now >= self._speeds_due[0]:
                self.net.update_speeds(self._speeds_due[1], self._speeds_due[2])
                self._speeds_due = None
                self._reroute()
            if now >= self._next_lane_check:
                self._next_lane_check = now + self.policy.lane_end_check_s
                on_net = self.bridge.vehicles()
                self._standing(on_net)
                self._watch_exits(on_net)
            if now >= self._next_speed:  # applied before the next is read
                measured = self.net.measured_speeds(self.bridge.edge_speeds())
                lag = min(self.policy.speed_lag_s, self.sc.speed_interval_s)
                pace = self.pace.now()
                self._speeds_due = (now + lag, measured, pace)
                self.router.prefetch_speeds(measured, pace)
                self._next_speed = now + self.sc.speed_interval_s
            if now >= self._next_charge:
                self.state.charge(self.policy.charge_interval_s)
                self._next_charge = now + self.policy.charge_interval_s
            while self.pending and self.pending[-1].depart_s <= now:
                self._spawn(self.pending.pop(), now)
            if now >= self._next_series:
                self._series(now)
                self._next_series = now + self.policy.series_interval_s
            if self.gbfs is not None and now >= self._next_gbfs:
                self.gbfs.snapshot(now)
                self._next_gbfs = now + self.gbfs.interval_s
        finally:
            self.plugin_s += time.perf_counter() - start
        return True

    # ---------------------------------------------------------------- events
    def _vehicles(self, ev) -> None:
        for vid in ev.departed:
            rider = self.rentals.get(vid)
            if rider is not None and self._inserting.get(rider.ride.exit) == vid:
                del self._inserting[rider.ride.exit]
        for vid in ev.teleporting:
            rider = self.rentals.get(vid)
            if rider is not None:
                rider.record.teleported = True
        for vid in ev.arrived_vehicles:
            rider = self.rentals.get(vid)
            if rider is not None:
                rider.ride.arrived = True
                self._later(rider, ev.time_s)  # the rider now waits at the drop-off hub

    def _persons(self, ev, now: float) -> None:
        for pid in sorted(ev.arrived_persons & self.active.keys()):
            tr = self.active[pid]
            if tr.phase is Phase.FINAL_WALK and tr.record.teleported:
                self._close_leg(tr, now, tr.plan[0].leg.distance_m)
                self._finish(tr, "teleported", "SUMO teleported the rider's vehicle", now)
            elif tr.phase is Phase.FINAL_WALK:
                self._close_leg(tr, now, tr.plan[0].leg.distance_m)
                self._finish(tr, "completed", "", now)
            else:
                self._finish(tr, "failed", f"left SUMO while {tr.phase.value}", now)
        if now >= self._next_presence:  # persons and rentals SUMO removed without arriving
            self._riders_off_net(now)
            present = self.bridge.persons()
            for pid in sorted(self.active.keys() - present):
                tr = self.active[pid]
                if tr.inserted:
                    reason = "removed by SUMO mid-ride" if tr.phase is Phase.RIDING \
                        else "removed by SUMO"
                    self._finish(tr, "failed", reason, now)
                elif tr.spawn_s < now:
                    tr.inserted = True  # SUMO inserts a person one step after it is added
            self._next_presence = now + _PRESENCE_CHECK_S
        while self._due and self._due[0][0] <= now:
            _, pid, token = heapq.heappop(self._due)
            due = self.active.get(pid)
            if due is None or token != due.token:
                continue  # finished, or its stage changed since this entry was made
            tr = due
            if tr.phase is Phase.UNLOCKING:
                self._board(tr, now)
                continue
            at_hub = tr.phase is not Phase.FINAL_WALK and \
                self.bridge.is_current(pid, tr.stages.get("hub")) is True
            if not at_hub:  # the stage goes on: look again soon (a rider under way: on its
                # vehicle's arrival, or once that is off the network)
                if tr.phase is not Phase.RIDING or tr.ride.arrived:
                    self._later(tr, now + _RECHECK_S)
                continue
            tr.inserted = True
            tr.replans_now = 0
            if tr.phase is Phase.TO_PICKUP:
                self._close_leg(tr, now, tr.plan[0].leg.distance_m)
                tr.plan.pop(0)
                self._next_leg(tr, now)
            else:
                self._dropoff(tr, now)

    def _riders_off_net(self, now: float) -> None:
        """Look now at the riders whose vehicle is not on the network and has not arrived:
        removed on the way (SUMO reports no arrival, and drops the rider at the ride's end, on
        its docking wait), or not inserted yet. The rest are looked at on their vehicle's
        arrival, so a ride costs no look while under way (one list every _PRESENCE_CHECK_S,
        where a look at every rider every 30 s was most of the loop's calls into SUMO)."""
        for _, tr in self._off_net(self.bridge.vehicles()):
            if tr.phase is Phase.RIDING:
                self._later(tr, now)

    def _later(self, tr: Traveller, when: float) -> None:
        """Look at the traveller's stage again at ``when`` (its current stage cannot end
        before then); a newer call supersedes an older one."""
        heapq.heappush(self._due, (when, self._pid(tr.spec.id), tr.token))

    # ------------------------------------------------------------- travellers
    def _spawn(self, spec: TravellerSpec, now: float) -> None:
        prefs = self.profiles[spec.profile]
        record = TripRecord(spec.id, spec.profile, now, spec.origin.edge,
                            spec.destination.edge)
        tr = Traveller(spec, prefs, record, spawn_s=now)
        pid = self._pid(spec.id)
        self.active[pid] = tr  # from here on, whatever happens ends in its one record
        self.spawned += 1
        journey = self._route(record, spec.origin, spec.destination, prefs)
        if not journey.ok:
            self._finish(tr, "failed", f"no journey: {journey.reason}", now)
            return
        record.planned = journey.legs
        record.planned_cost = journey.cost
        record.planned_travel_time_s = journey.travel_time_s
        self._adopt(tr, journey.legs)
        self.bridge.add_person(pid, spec.origin.edge, spec.origin.pos_m, spec.walk_speed_factor)
        self._next_leg(tr, now, initial=True)

    def _pid(self, traveller_id: str) -> str:
        return f"ehub_{traveller_id}"

    def _route(self, record: TripRecord, origin: Place, dest: Place, prefs):
        """The router's journey; with ``availability: expected``, re-solved without the hub
        modes that the plan reaches when no vehicle (no dock) is expected there any more, until
        none is left (lazily, as a MILP adds violated cuts; at most ``_EXPECT_ROUNDS``)."""
        journey = self.router.route(origin, dest, prefs)
        self.router_ms.append(journey.solve_ms)
        if self.sc.availability != "expected" or not journey.ok:
            return journey
        pid = self._pid(record.traveller)
        no_pick: set = set()
        no_drop: set = set()
        for _ in range(_EXPECT_ROUNDS):
            short_pick, short_drop = self._short(journey.legs, pid)
            if not (short_pick - no_pick or short_drop - no_drop):
                break
            no_pick |= short_pick
            no_drop |= short_drop
            with self.state.expecting(no_pick, no_drop):
                again = self.router.route(origin, dest, prefs)
            self.router_ms.append(again.solve_ms)
            if not again.ok:
                break
            journey = again
        return journey

    def _schedule(self, legs, start: float) -> list[tuple[float, float]]:
        """(arrival at the leg's first hub, at its last) of each leg planned from ``start``:
        the plan's own times (``found``: docking the last vehicle, unlocking the next and its
        start between legs)."""
        out, t, before = [], start, None
        for leg in legs:
            if before is not None:
                t += self.net.params[before].dropoff_s
            begin = t
            if leg.mode.is_vehicle:
                p = self.net.params[leg.mode]
                t += p.pickup_s + (p.start_s or 0.0)
            t += leg.time_s
            out.append((begin, t))
            before = leg.mode
        return out

    def _short(self, legs, pid: str) -> tuple[set, set]:
        """The hub modes a plan picks up at (drops off at) where fewer than one vehicle (one
        dock) is expected at its arrival; a held vehicle or dock is certain."""
        no_pick, no_drop = set(), set()
        now = self.now
        for leg, (t_a, t_b) in zip(legs, self._schedule(legs, now), strict=True):
            if not leg.mode.is_vehicle or self.policy.holds(leg.mode):
                continue
            a, b = (self.hub_index[h] for h in leg.hubs)
            if self.outlook.vehicles((a, leg.mode), t_a, now,
                                     self.state.available(a, leg.mode), pid) < 1:
                no_pick.add((a, leg.mode))
            if self.outlook.docks((b, leg.mode), t_b, now,
                                  self.state.free(b, leg.mode), pid) < 1:
                no_drop.add((b, leg.mode))
        return no_pick, no_drop

    def _adopt(self, tr: Traveller, legs) -> None:
        """Make ``legs`` the traveller's plan, holding vehicles and docks where the policy says."""
        self._release(tr)
        pace = self.net.speeds.pace
        tr.plan = [PlannedLeg(leg, pace=pace.get(leg.mode, 1.0)) for leg in legs]
        pid, now = self._pid(tr.spec.id), self.now
        planned = []
        for p, (t_a, t_b) in zip(tr.plan, self._schedule(legs, now), strict=True):
            if not p.leg.mode.is_vehicle:
                continue
            a, b = (self.hub_index[h] for h in p.leg.hubs)
            mode = p.leg.mode
            p.expected = self.outlook.vehicles((a, mode), t_a, now,
                                               self.state.available(a, mode), pid)
            p.arrival_s = t_a
            if self.policy.holds(mode):
                p.vehicle = self.state.hold_vehicle(a, mode)
                p.dock = self.state.hold_dock(b, mode)
            planned += [Planned((a, mode), t_a, -1, p.vehicle is not None),
                        Planned((b, mode), t_b, 1, p.dock)]
        self.outlook.plan(pid, planned)

    def _release(self, tr: Traveller) -> None:
        """Give back every hold of the traveller's plan (and what it expected)."""
        self.outlook.forget(self._pid(tr.spec.id))
        for p in tr.plan:
            if p.vehicle is not None:
                self.state.release_vehicle(self.hub_index[p.leg.hubs[0]], p.leg.mode,
                                           p.vehicle)
                p.vehicle = None
            if p.dock:
                self.state.release_dock(self.hub_index[p.leg.hubs[1]], p.leg.mode)
                p.dock = False

    def _next_leg(self, tr: Traveller, now: float, *, initial: bool = False,
                  wait_s: float = 0.0) -> None:
        """Hand SUMO the traveller's next leg; the traveller stands at a hub (or the origin)."""
        pid = self._pid(tr.spec.id)
        while not initial and len(tr.plan) > 1 and tr.plan[0].leg.mode is Mode.WALK \
                and tr.plan[0].leg.distance_m <= 1e-9:
            tr.plan.pop(0)  # a zero-length walk between two rentals at one hub
        leg = tr.plan[0].leg
        if leg.mode.is_vehicle:
            self._pickup(tr, now, wait_s)
            return
        if not initial:
            self._cross(tr, pid, leg.edges[0], leg.from_pos_m)
        tr.stages["walk"] = self.bridge.append_walk(pid, leg.edges, leg.to_pos_m)
        if len(tr.plan) > 1:
            tr.stages["hub"] = self.bridge.append_wait(pid, f"at hub {leg.to_hub}")
            tr.move(Event.WALK_TO_HUB)
        else:
            tr.move(Event.WALK_HOME)
        tr.current = RealisedLeg(Mode.WALK, now, from_hub=leg.from_hub, to_hub=leg.to_hub)
        tr.token += 1  # earlier looks are void; a final walk ends in SUMO's arrivals
        if tr.phase is Phase.TO_PICKUP:  # look when the walk can first have ended
            self._later(tr, self._walk_end(tr, leg, now + wait_s))
        if not initial:
            self.bridge.end_stage(pid)

    def _walk_end(self, tr: Traveller, leg: Leg, start: float) -> float:
        """The soonest a walk over ``leg`` begun at ``start`` can end in SUMO, at the
        traveller's speed."""
        speed = self.net.params[Mode.WALK].speed_mps * tr.spec.walk_speed_factor
        return start + leg.distance_m / speed + self._edge_step_s * (len(leg.edges) - 1)

    def _replan(self, tr: Traveller, hub: int, now: float, why: str, *, count=True,
                wait_s: float = 0.0) -> None:
        h = self.state.hubs[hub]
        if count:
            tr.record.replans += 1
        tr.replans_now += 1
        if tr.replans_now > self.policy.max_replans_per_step:  # router and hub disagree: stop
            self._finish(tr, "failed", f"{why}; replanning at hub {h.id} did not converge", now)
            return
        journey = self._route(tr.record, Place(h.edge, h.pos_m), tr.spec.destination, tr.prefs)
        if not journey.ok:
            self._finish(tr, "failed", f"{why}; no journey on from hub {h.id}", now)
            return
        self._adopt(tr, journey.legs)
        self._next_leg(tr, now, wait_s=wait_s)

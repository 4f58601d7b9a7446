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

import bisect
import contextlib
import dataclasses
import enum
import heapq
import logging
import math
import time
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
import traci.step

from .demand import TravellerSpec, travellers
from .hubs import HubCounters, HubState, load_layout
from .journey import Leg, Place
from .ledger import Ledger, RealisedLeg, TripRecord, summarise
from .modes import VEHICLE_MODES, Mode
from .network import Network
from .preferences import Preferences
from .routing import make_router
from .routing.shortest import faster_routes, route_via_exits
from .scenario import Scenario, load_scenario
from .sumo_bridge import WAIT_S, Stage, SumoBridge

log = logging.getLogger(__name__)
_PRESENCE_CHECK_S = 30.0  #: how often persons removed by SUMO are looked for (a list of all)
_RECHECK_S = 1.0  #: how often a walker past its earliest arrival is looked at
_RIDE_RECHECK_S = 30.0  #: a rider is looked at on its vehicle's arrival, else this often
assert _RIDE_RECHECK_S < WAIT_S / 2  # a decision-point wait must outlast the plugin's look
# every tuned behaviour (the speed lag, the departure gap, re-routing, lane ends, held lanes,
# the crossing, the exit wait, dismounting, replans per step) is a policy: ehubsim.policies
PUSHED = (Mode.EBIKE, Mode.ESCOOTER)  #: the modes a rider can get off and walk


class Phase(enum.Enum):
    TO_PICKUP = "walking to a pickup hub"
    UNLOCKING = "unlocking a vehicle at a hub"
    RIDING = "riding"
    PUSHING = "walking a vehicle to its drop-off hub"
    FINAL_WALK = "walking to the destination"


@dataclass
class Rental:
    vehicle: str        # fleet vehicle id
    sumo_id: str        # the SUMO vehicle carrying it on this ride
    mode: Mode
    from_hub: int
    to_hub: int
    soc: float
    dock_held: bool
    route: np.ndarray  # edge indices of the vehicle's route
    exit: tuple[int, str] = (-1, "")  # (hub, edge) it leaves from
    arrived: bool = False
    walked_m: float = 0.0  # the walk to the drop-off hub of a rider who got off on the way


@dataclass
class PlannedLeg:
    """A leg still to travel, with what is held for it: the vehicle at its pickup hub (its id)
    and a dock at its drop-off hub."""

    leg: Leg
    vehicle: str | None = None
    dock: bool = False


@dataclass
class Traveller:
    spec: TravellerSpec
    prefs: Preferences
    record: TripRecord
    plan: list[PlannedLeg] = field(default_factory=list)
    phase: Phase = Phase.TO_PICKUP
    rental: Rental | None = None
    current: RealisedLeg | None = None
    inserted: bool = False
    spawn_s: float = 0.0
    token: int = 0  # bumps whenever a new stage is handed to SUMO
    #: handles of the stages handed to SUMO, by role ("hub": the wait at a hub that ends the
    #: walk or the ride; "walk"; "cross", "unlock", "ride": a rental's stages before it)
    stages: dict[str, Stage] = field(default_factory=dict)
    rides: int = 0
    replan_at_dock: bool = False
    replans_now: int = 0
    stockouts: int = 0


class EhubPlugin(traci.step.StepListener):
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
        self.net = network or Network(scenario.net_file, scenario.params)
        hubs = hubs if hubs is not None else load_layout(scenario.hubs, self.net)
        self.state = HubState(hubs, self.net.params)
        self.router = make_router(self.net, self.state, algorithm=scenario.algorithm)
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
        self.bridge = SumoBridge(conn, self.net.params)
        self.ledger = ledger if ledger is not None else Ledger(scenario.output)
        self.ledger.hubs(self._hub_places())
        self.gbfs = None
        if scenario.policies.gbfs_interval_s:
            from .gbfs import FeedWriter

            self.gbfs = FeedWriter(scenario.output / "gbfs", self.state, self.net,
                                   start=self.policy.gbfs_start,
                                   ttl_s=self.policy.gbfs_interval_s)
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
        self._speeds_due: tuple[float, np.ndarray] | None = None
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

    def _hub_places(self) -> list[dict]:
        rows = []
        for h in self.state.hubs:
            x, y = self.net.point_xy(self.net.edge_index[h.edge], h.pos_m)
            lon, lat = self.net.xy_to_lonlat(x, y) if self.net.has_geo else ("", "")
            rows.append({"hub": h.id, "name": h.name, "edge": h.edge, "pos_m": round(h.pos_m, 2),
                         "x": round(x, 2), "y": round(y, 2),
                         "lon": lon if lon == "" else round(lon, 7),
                         "lat": lat if lat == "" else round(lat, 7)})
        return rows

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
            if self._speeds_due is not None and now >= self._speeds_due[0]:
                self.net.update_speeds(self._speeds_due[1])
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
                self._speeds_due = (now + lag, measured)
                self.router.prefetch_speeds(measured)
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
                self._next_gbfs = now + self.policy.gbfs_interval_s
        finally:
            self.plugin_s += time.perf_counter() - start
        return True

    # ---------------------------------------------------------------- events
    def _vehicles(self, ev) -> None:
        for vid in ev.departed:
            rider = self.rentals.get(vid)
            if rider is not None and self._inserting.get(rider.rental.exit) == vid:
                del self._inserting[rider.rental.exit]
        for vid in ev.teleporting:
            rider = self.rentals.get(vid)
            if rider is not None:
                rider.record.teleported = True
        for vid in ev.arrived_vehicles:
            rider = self.rentals.get(vid)
            if rider is not None:
                rider.rental.arrived = True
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
        if now >= self._next_presence:  # persons SUMO removed without arriving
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
            tr = self.active.get(pid)
            if tr is None or token != tr.token:
                continue  # finished, or its stage changed since this entry was made
            if tr.phase is Phase.UNLOCKING:
                self._board(tr, now)
                continue
            at_hub = tr.phase is not Phase.FINAL_WALK and \
                self.bridge.current_stage(pid) == tr.stages.get("hub")
            if not at_hub:  # the stage goes on: look again soon
                riding = tr.phase is Phase.RIDING and not tr.rental.arrived
                self._later(tr, now + (_RIDE_RECHECK_S if riding else _RECHECK_S))
                continue
            tr.inserted = True
            tr.replans_now = 0
            if tr.phase is Phase.TO_PICKUP:
                self._close_leg(tr, now, tr.plan[0].leg.distance_m)
                tr.plan.pop(0)
                self._next_leg(tr, now)
            else:
                self._dropoff(tr, now)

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
        journey = self.router.route(origin, dest, prefs)
        self.router_ms.append(journey.solve_ms)
        return journey

    def _adopt(self, tr: Traveller, legs) -> None:
        """Make ``legs`` the traveller's plan, holding vehicles and docks where the policy says."""
        self._release(tr)
        tr.plan = [PlannedLeg(leg) for leg in legs]
        for p in tr.plan:
            if p.leg.mode.is_vehicle and self.policy.holds(p.leg.mode):
                p.vehicle = self.state.hold_vehicle(self.hub_index[p.leg.from_hub], p.leg.mode)
                p.dock = self.state.hold_dock(self.hub_index[p.leg.to_hub], p.leg.mode)

    def _release(self, tr: Traveller) -> None:
        """Give back every hold of the traveller's plan."""
        for p in tr.plan:
            if p.vehicle is not None:
                self.state.release_vehicle(self.hub_index[p.leg.from_hub], p.leg.mode,
                                           p.vehicle)
                p.vehicle = None
            if p.dock:
                self.state.release_dock(self.hub_index[p.leg.to_hub], p.leg.mode)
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
            tr.phase = Phase.TO_PICKUP
        else:
            tr.phase = Phase.FINAL_WALK
        tr.current = RealisedLeg(Mode.WALK, now, from_hub=leg.from_hub, to_hub=leg.to_hub)
        tr.token += 1  # earlier looks are void; a final walk ends in SUMO's arrivals
        if tr.phase is Phase.TO_PICKUP:  # look when the walk can first have ended
            self._later(tr, self._walk_end(tr, leg, now + wait_s))
        if not initial:
            self.bridge.end_stage(pid)

    def _pickup(self, tr: Traveller, now: float, wait_s: float = 0.0) -> None:
        planned = tr.plan[0]
        leg = planned.leg
        a, b, mode = self.hub_index[leg.from_hub], self.hub_index[leg.to_hub], leg.mode
        params = self.net.params[mode]
        if planned.vehicle is None:
            if self.state.available(a, mode) == 0:
                closed = self.state.closed(a, mode)
                self.counts.add(a, mode, "closed" if closed else "stockouts")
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
        self.counts.add(a, mode, "pickups")
        dock_held = planned.dock
        planned.vehicle, planned.dock = None, False  # the rental carries them on
        self._ride(tr, leg, vid, self.state.soc[vid], a, b, dock_held, now, wait_s)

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
        tr.rental.exit = (a, leg.edges[0])
        self.rentals[sumo_id] = tr
        self.bridge.add_vehicle(sumo_id, leg.mode, leg.edges, leg.from_pos_m, leg.to_pos_m)
        tr.stages.pop("unlock", None)
        ready = now + wait_s + self._cross(tr, pid, leg.edges[0], leg.from_pos_m)
        unlock = 0.0 if tr.replan_at_dock else self.net.params[leg.mode].pickup_s
        board = self._leave_at(a, now, ready + unlock)
        hold = board > ready or tr.rental.exit in self._inserting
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
            tr.phase = Phase.UNLOCKING
            self._later(tr, board)
        else:
            self._boarded(tr, now)

    def _board(self, tr: Traveller, now: float) -> None:
        """A rider unlocking at a hub boards once its unlocking wait is current and the rental
        that left before it from the same edge is on the network; before that (it is still
        docking its last vehicle or crossing the street) it is looked at again. One whose
        unlocking wait ran out (WAIT_S) was boarded by SUMO itself."""
        current = self.bridge.current_stage(self._pid(tr.spec.id))
        if current is None or current == tr.stages["hub"]:
            self._finish(tr, "failed", f"left SUMO while {tr.phase.value}", now)
        elif current == tr.stages["ride"]:  # SUMO boarded it itself, and may have inserted
            self._boarded(tr, now, watch=False)  # the vehicle since
        elif current == tr.stages.get("unlock") and tr.rental.exit not in self._inserting:
            self.bridge.end_stage(self._pid(tr.spec.id))
            self._boarded(tr, now)
        else:
            self._later(tr, now + _RECHECK_S)

    def _boarded(self, tr: Traveller, now: float, *, watch: bool = True) -> None:
        """The rider is on its vehicle; ``watch``: its exit is busy until SUMO inserts it."""
        if watch:
            self._inserting[tr.rental.exit] = tr.rental.sumo_id
        tr.phase = Phase.RIDING
        tr.token += 1
        # the vehicle type's top speed is the mode's planning cap: no ride is faster than this;
        # a vehicle removed between steps (not in SUMO's arrivals) ends the ride sooner, so a
        # rider is looked at every _RIDE_RECHECK_S until then (its docking wait is WAIT_S)
        leg = tr.plan[0].leg
        first = leg.distance_m / self.net.params[leg.mode].speed_mps
        self._later(tr, now + min(first, _RIDE_RECHECK_S))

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

    def _reroute(self) -> None:
        """Riders under way whose rest of route the new speeds made reroute_gain_s slower than
        at free flow get a faster route to the same hub, if one gains that much (and
        reroute_share of the rest) within their vehicle's range, as a rider with a navigation
        app would (SUMO's own rerouting device on the rentals made SUMO 5.5x slower)."""
        delay = {m: self.net.delay_s(m) for m in VEHICLE_MODES}
        rides: dict[Mode, dict[str, tuple]] = {}
        for sumo_id, tr in self._under_way():
            rental = tr.rental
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
                self.rentals[sumo_id].rental.route = np.array(path, dtype=np.int64)
                self.rerouted += 1

    def _under_way(self, on_net: set[str] | None = None) -> list[tuple[str, Traveller]]:
        """(SUMO vehicle id, rider) of the rentals on the network (``on_net``, else SUMO's
        list now) and not yet arrived."""
        on_net = self.bridge.vehicles() if on_net is None else on_net
        return [(sid, tr) for sid, tr in self.rentals.items()
                if sid in on_net and not tr.rental.arrived]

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
            rental = self.rentals[sid].rental
            path = route_via_exits(self.net, rental.mode, [index[e] for e in rest],
                                   [index[e] for e in exits if e in index])
            if path is not None:
                self.bridge.set_route(sid, [self.net.edge_ids[e] for e in path])
                rental.route = np.array(path, dtype=np.int64)
                self.lane_ends += 1
        for sid, wait in waits.items():
            if wait >= self.policy.dismount_s and self.rentals[sid].rental.mode in PUSHED:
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
        rental, now = tr.rental, self.now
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
        tr.phase = Phase.PUSHING
        tr.token += 1
        self.dismounted += 1
        self._later(tr, self._walk_end(tr, leg, now))

    def _walk_end(self, tr: Traveller, leg: Leg, start: float) -> float:
        """The soonest a walk over ``leg`` begun at ``start`` can end in SUMO, at the
        traveller's speed."""
        speed = self.net.params[Mode.WALK].speed_mps * tr.spec.walk_speed_factor
        return start + leg.distance_m / speed + self._edge_step_s * (len(leg.edges) - 1)

    def _end_ride(self, tr: Traveller, now: float) -> None:
        """The ride is over where SUMO left the rider: its leg closes with the metres SUMO
        drove, and the rental's charge drops by their energy."""
        rental = tr.rental
        del self.rentals[rental.sumo_id]
        params = self.net.params[rental.mode]
        driven_m, _ = self.bridge.last_stage(self._pid(tr.spec.id))
        energy = params.energy_wh(driven_m)
        rental.soc = max(rental.soc - energy / params.battery_wh, 0.0)
        self._close_leg(tr, now, driven_m, energy)

    def _watch_exits(self, on_net: set[str]) -> None:
        """Close the hub modes whose rentals SUMO has not inserted (not in ``on_net``)
        exit_wait_s after their unlocking, and open again those it has inserted since."""
        stuck = set()
        for sid, tr in self.rentals.items():
            rental = tr.rental
            if rental.arrived or sid in on_net or tr.current is None:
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

    def _dropoff(self, tr: Traveller, now: float) -> None:
        rental = tr.rental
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
        nxt = self.router.nearest_dock(mode, b, soc)
        if nxt is None:
            self._finish(tr, "failed", "no hub with a free dock within range", now)
            return
        tr.record.replans += 1
        tr.replan_at_dock = True
        tr.plan[0] = PlannedLeg(nxt)
        self._ride(tr, nxt, rental.vehicle, soc, b, self.hub_index[nxt.to_hub], False, now)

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

    def _close_leg(self, tr: Traveller, now: float, distance_m: float, energy_wh=0.0) -> None:
        if tr.current is not None:
            tr.current.end_s = now
            tr.current.distance_m = float(distance_m)
            tr.current.energy_wh = float(energy_wh)
            tr.record.realised.append(tr.current)
            tr.current = None

    def _finish(self, tr: Traveller, status: str, reason: str, now: float, *,
                ending: bool = False) -> None:
        """The traveller's one final record; a vehicle it still rides is lost, or (``ending``:
        the run closes) in use at the end."""
        pid = self._pid(tr.spec.id)
        self.active.pop(pid, None)
        self._release(tr)
        if tr.rental is not None:
            self.rentals.pop(tr.rental.sumo_id, None)
            if self._inserting.get(tr.rental.exit) == tr.rental.sumo_id:
                del self._inserting[tr.rental.exit]
            if tr.rental.dock_held:
                self.state.release_dock(tr.rental.to_hub, tr.rental.mode)
            if status != "completed":
                self.lost[(tr.rental.mode, "in use at the end" if ending else reason)] += 1
            tr.rental = None
        if tr.current is not None and status != "completed":
            tr.current.end_s = now
            tr.record.realised.append(tr.current)
            tr.current = None
        self.ledger.finish(tr.record, status, reason, now)

    # ------------------------------------------------------------------- hubs
    def _series(self, now: float, *, label: bool = True) -> None:
        rows = []
        c = self.counts
        for hub, mode in self.state.slots():
            h = self.state.hubs[hub]
            soc = self.state.mean_soc(hub, mode)
            rows.append([now, h.id, mode.value, self.state.stock(hub, mode),
                         self.state.held(hub, mode), self.state.dock_holds(hub, mode),
                         self.state.capacity(hub, mode),
                         "" if math.isnan(soc) else round(soc, 4),
                         c.get(hub, mode, "pickups"), c.get(hub, mode, "dropoffs"),
                         c.get(hub, mode, "stockouts"), c.get(hub, mode, "full_docks")])
        self.ledger.hub_rows(rows)
        if not label:
            return
        for i, h in enumerate(self.state.hubs):
            text = " ".join(f"{m.value[1:4]}:{self.state.stock(i, m)}/{self.state.capacity(i, m)}"
                            for m in VEHICLE_MODES if self.state.offers(i, m))
            self.bridge.label_hub(h.id, f"{h.id} {text}")

    # ------------------------------------------------------------------ close
    def close(self, reason: str = "simulation ended before arrival", timing=None, *,
              outcome: str = "completed") -> dict:
        """Fail every open traveller with ``reason``, write the summary, return it.

        ``outcome`` is ``completed`` (the run reached its end), ``interrupted`` (a signal) or
        ``error``; the summary carries it and, unless completed, ``reason``. Never raises on
        the way: SUMO may be gone and the disk full, and the worker is stopped first."""
        if self.closed:
            return {}
        self.closed = True
        try:
            self.router.close()
        except Exception as exc:  # the table worker may already be gone
            log.warning("closing the router: %s", exc)
        now = self.now
        open_at_end = len(self.active)
        for pid in sorted(self.active):
            tr = self.active.get(pid)
            if tr is None:
                continue
            try:
                self._finish(tr, "failed", reason, now, ending=True)
            except Exception:  # an interrupt mid-update, or a write failure: still one record
                if tr.record.traveller not in self.ledger.final:
                    with contextlib.suppress(OSError):  # kept in memory; the ledger says
                        self.ledger.finish(tr.record, "failed", reason, now)  # which file
        try:
            self._series(now, label=False)
            if self.gbfs is not None:
                self.gbfs.snapshot(now)
        except Exception as exc:
            log.warning("the last hub series rows or GBFS snapshot: %s", exc)
        c = self.counts
        lost: dict[str, dict[str, int]] = {}
        for (mode, why), n in sorted(self.lost.items(), key=lambda kv: (kv[0][0].value,
                                                                         kv[0][1])):
            if why != "in use at the end":
                lost.setdefault(mode.value, {})[why] = n
        counters = {
            "stockouts": c.total("stockouts"),
            "walked_after_stockouts": self.gave_up,
            "rerouted_on_the_way": self.rerouted,
            "rerouted_from_lane_ends": self.lane_ends,
            "got_off_in_standing_queues": self.dismounted,
            "low_soc_replans": c.total("low_soc"),
            "full_dock_events": c.total("full_docks"),
            "hubs_closed_while_rentals_wait": self.exits_closed,
            "turned_away_at_closed_hubs": c.total("closed"),
            "pickups": c.total("pickups"),
            "dropoffs": c.total("dropoffs"),
            "vehicles_in_use_at_end": {m.value: self.lost[(m, "in use at the end")]
                                       for m in VEHICLE_MODES},
            "vehicles_lost": lost,
            "router_ms": {"median": round(float(np.median(self.router_ms)), 4)
                          if self.router_ms else None,
                          "total_s": round(sum(self.router_ms) / 1e3, 3),
                          "routings": len(self.router_ms)},
        }
        summary = {"outcome": outcome,
                   "reason": reason if outcome != "completed" else
                   (f"{reason}: {open_at_end} travellers under way" if open_at_end else ""),
                   **summarise(self.ledger.final, counters, dict(timing or {}))}
        summary["spawned"] = self.spawned
        notes = dict(self.notes)
        skipped = dict(notes.pop("not_spawned", {}))
        if self.pending:
            skipped["the run ended before their departure"] = len(self.pending)
        summary["not_spawned"] = {"travellers": sum(skipped.values()), "reasons": skipped}
        summary.update(notes)
        self.ledger.close(summary)
        return summary

    def check_invariants(self) -> None:
        """Stock ledger per hub and mode: initial - pickups + returns = stock, within docks."""
        c = self.counts
        for slot in self.state.slots():
            stock = self.state.stock(*slot)
            if self.initial_stock[slot] - c.get(*slot, "pickups") + c.get(*slot, "dropoffs") \
                    != stock:
                raise AssertionError(f"stock ledger broken at {slot}")
            if not 0 <= stock <= self.state.capacity(*slot):
                raise AssertionError(f"stock outside [0, docks] at {slot}")
            if self.state.held(*slot) > stock or \
                    stock + self.state.dock_holds(*slot) > self.state.capacity(*slot) or \
                    self.state.shared_free(*slot) < 0:
                raise AssertionError(f"holds exceed stock or docks at {slot}")
        for vid, soc in self.state.soc.items():
            if not 0.0 <= soc <= 1.0:
                raise AssertionError(f"charge of {vid} outside [0, 1]: {soc}")

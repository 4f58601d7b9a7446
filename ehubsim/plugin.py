"""The closed loop: a SUMO step listener that spawns, routes, inserts and tracks travellers.

Use from your own TraCI (or libsumo) script, in two lines::

    plugin = EhubPlugin.from_scenario("scenario.yaml", traci)   # after traci.start(...)
    traci.addStepListener(plugin)

Each step: read SUMO's events in one batch; at each traveller's decision point (a waiting stage
at a hub) pick up, dock, go on to another hub, or replan; every ``speed_interval_s`` give the
router the live car speeds; every ``charge_interval_s`` recharge docked vehicles; spawn the
travellers due now, route them with the exact router and insert them. Every traveller that
enters ends in exactly one final record of the ledger.
"""

from __future__ import annotations

import enum
import heapq
import logging
import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import traci.step

from .demand import TravellerSpec, travellers
from .hubs import HubState, load_layout
from .journey import Leg, Place
from .ledger import Ledger, RealisedLeg, TripRecord, summarise
from .modes import VEHICLE_MODES, Mode
from .network import Network
from .preferences import Preferences
from .routing import make_router
from .scenario import HOLD, Scenario, load_scenario
from .sumo_bridge import SumoBridge, lane_xy

log = logging.getLogger(__name__)
GUI_SETTINGS = Path(__file__).parent / "data" / "gui" / "hubs.xml"  #: hubs labelled with stock
_MAX_REPLANS_PER_STEP = 4
_PRESENCE_CHECK_S = 10.0  #: how often persons removed by SUMO are looked for
_RECHECK_S = 1.0  #: how often a walker past its earliest arrival is looked at
_RIDE_RECHECK_S = 30.0  #: a rider is looked at on its vehicle's arrival, else this often
#: speeds read at t reach the router at t + this: the e-car tables grow meanwhile on the other
#: core, and a fixed lag keeps runs deterministic
SPEED_LAG_S = 10.0


class Phase(enum.Enum):
    TO_PICKUP = "walking to a pickup hub"
    RIDING = "riding"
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
    arrived: bool = False


@dataclass
class Traveller:
    spec: TravellerSpec
    prefs: Preferences
    record: TripRecord
    legs: list[Leg] = field(default_factory=list)
    hold_vehicle: list[str | None] = field(default_factory=list)
    hold_dock: list[bool] = field(default_factory=list)
    phase: Phase = Phase.TO_PICKUP
    rental: Rental | None = None
    current: RealisedLeg | None = None
    inserted: bool = False
    spawn_s: float = 0.0
    token: int = 0  # bumps whenever a new stage is handed to SUMO
    rides: int = 0
    replan_at_dock: bool = False
    replans_now: int = 0


class EhubPlugin(traci.step.StepListener):
    """The ehubsim closed loop over one SUMO run.

    Parameters
    ----------
    conn : ``libsumo``, ``traci`` or a ``traci.Connection``, already started.
    scenario : the validated scenario; ``network``, ``hubs`` and ``demand`` are built from it
        unless given (the runner builds them before SUMO starts, so bad input fails first).
    """

    def __init__(self, conn, scenario: Scenario, *, network: Network | None = None,
                 hubs=None, demand: list[TravellerSpec] | None = None):
        self.sc = scenario
        self.net = network or Network(scenario.net_file, scenario.params)
        hubs = hubs if hubs is not None else load_layout(scenario.hubs, self.net)
        self.state = HubState(hubs, self.net.params)
        self.router = make_router(self.net, self.state, algorithm=scenario.algorithm)
        self.hub_index = self.state.index
        self.profiles = {p.name: p.prefs for p in scenario.profiles}
        self.pending = list(demand if demand is not None else travellers(scenario, self.net))
        self.pending.reverse()  # pop() takes the earliest
        self.bridge = SumoBridge(conn, self.net.params)
        self.ledger = Ledger(scenario.output)
        self.active: dict[str, Traveller] = {}
        self.rentals: dict[str, Traveller] = {}  # SUMO vehicle id -> rider
        self.counts: dict[tuple[int, Mode], Counter] = {s: Counter() for s in self.state.slots()}
        self.initial_stock = {s: self.state.stock(*s) for s in self.state.slots()}
        self.lost: Counter = Counter()
        self.spawned = 0
        self.router_ms: list[float] = []
        self.plugin_s = 0.0
        self.closed = False
        now = self.bridge.time()
        self._next_speed = now
        self._speeds_due: tuple[float, np.ndarray] | None = None
        self._next_charge = now + scenario.charge_interval_s
        self._next_series = now
        self._next_presence = now
        self._due: list[tuple[float, str, int]] = []  # (time, person, token) heap
        car_edges = [e for i, e in enumerate(self.net.edge_ids) if self.net.allows[Mode.ECAR][i]]
        self.bridge.watch_edge_speeds(car_edges)
        # SUMO's nonInteracting model adds a step to each edge's walk unless it takes a whole
        # number of steps (MSPModel_NonInteracting::PState::computeDuration): n - 1 extra steps
        # for n edges is then a lower bound but for that rare case, where the look is 1 s late
        self._edge_step_s = 1.0 if self.bridge.pedestrian_model() == "nonInteracting" else 0.0
        xy = [lane_xy(conn, h.edge, h.pos_m) for h in hubs]
        self.bridge.show_hubs(hubs, xy)

    @classmethod
    def from_scenario(cls, path, conn) -> EhubPlugin:
        return cls(conn, load_scenario(path))

    # ------------------------------------------------------------------ step
    def step(self, t=0) -> bool:
        """One step of the loop; returns False (listener done) once the run is closed."""
        if self.closed:
            return False
        start = time.perf_counter()
        now = self.bridge.time()  # the listener's argument is not the time
        try:
            ev = self.bridge.events()
            self._vehicles(ev)
            self._persons(ev, now)
            if now >= self._next_speed:
                live = self.net.with_speeds(self.bridge.edge_speeds())
                self._speeds_due = (now + SPEED_LAG_S, live)
                prefetch = getattr(self.router, "prefetch_car_times", None)
                if prefetch is not None:
                    prefetch(self.net.ecar_arc_times(live))
                self._next_speed = now + self.sc.speed_interval_s
            if self._speeds_due is not None and now >= self._speeds_due[0]:
                self.net.update_speeds(self._speeds_due[1])
                self._speeds_due = None
            if now >= self._next_charge:
                self.state.charge(self.sc.charge_interval_s)
                self._next_charge = now + self.sc.charge_interval_s
            while self.pending and self.pending[-1].depart_s <= now:
                self._spawn(self.pending.pop(), now)
            if now >= self._next_series:
                self._series(now)
                self._next_series = now + self.sc.series_interval_s
        finally:
            self.plugin_s += time.perf_counter() - start
        return True

    # ---------------------------------------------------------------- events
    def _vehicles(self, ev) -> None:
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
                self._close_leg(tr, now, tr.legs[0].distance_m)
                self._finish(tr, "teleported", "SUMO teleported the rider's vehicle", now)
            elif tr.phase is Phase.FINAL_WALK:
                self._close_leg(tr, now, tr.legs[0].distance_m)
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
            remaining = self.bridge.remaining_stages(pid)
            at_hub = remaining == 1 and tr.phase in (Phase.TO_PICKUP, Phase.RIDING)
            if not at_hub:  # the stage goes on: look again soon
                riding = tr.phase is Phase.RIDING and not tr.rental.arrived
                self._later(tr, now + (_RIDE_RECHECK_S if riding else _RECHECK_S))
                continue
            tr.inserted = True
            tr.replans_now = 0
            if tr.phase is Phase.TO_PICKUP:
                self._close_leg(tr, now, tr.legs[0].distance_m)
                tr.legs.pop(0)
                tr.hold_vehicle.pop(0)
                tr.hold_dock.pop(0)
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
        self.spawned += 1
        journey = self._route(record, spec.origin, spec.destination, prefs)
        if not journey.ok:
            self.ledger.finish(record, "failed", f"no journey: {journey.reason}", now)
            return
        record.planned = journey.legs
        record.planned_cost = journey.cost
        record.planned_travel_time_s = journey.travel_time_s
        tr = Traveller(spec, prefs, record, spawn_s=now)
        self._adopt(tr, journey.legs)
        pid = self._pid(spec.id)
        self.active[pid] = tr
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
        tr.legs = list(legs)
        tr.hold_vehicle, tr.hold_dock = [], []
        for leg in tr.legs:
            vid, dock = None, False
            if leg.mode.is_vehicle and self.sc.reservation[leg.mode] == HOLD:
                vid = self.state.hold_vehicle(self.hub_index[leg.from_hub], leg.mode)
                dock = self.state.hold_dock(self.hub_index[leg.to_hub], leg.mode)
            tr.hold_vehicle.append(vid)
            tr.hold_dock.append(dock)

    def _release(self, tr: Traveller) -> None:
        for leg, vid, dock in zip(tr.legs, tr.hold_vehicle, tr.hold_dock, strict=True):
            if vid is not None:
                self.state.release_vehicle(self.hub_index[leg.from_hub], leg.mode, vid)
            if dock:
                self.state.release_dock(self.hub_index[leg.to_hub], leg.mode)
        tr.hold_vehicle = [None] * len(tr.legs)
        tr.hold_dock = [False] * len(tr.legs)

    def _next_leg(self, tr: Traveller, now: float, *, initial: bool = False,
                  wait_s: float = 0.0) -> None:
        """Hand SUMO the traveller's next leg; the traveller stands at a hub (or the origin)."""
        pid = self._pid(tr.spec.id)
        while not initial and len(tr.legs) > 1 and tr.legs[0].mode is Mode.WALK \
                and tr.legs[0].distance_m <= 1e-9:
            tr.legs.pop(0)  # a zero-length walk between two rentals at one hub
            tr.hold_vehicle.pop(0)
            tr.hold_dock.pop(0)
        leg = tr.legs[0]
        if leg.mode.is_vehicle:
            self._pickup(tr, now)
            return
        self.bridge.append_walk(pid, leg.edges, leg.to_pos_m)
        if len(tr.legs) > 1:
            self.bridge.append_wait(pid, f"at hub {leg.to_hub}")
            tr.phase = Phase.TO_PICKUP
        else:
            tr.phase = Phase.FINAL_WALK
        tr.current = RealisedLeg(Mode.WALK, now, from_hub=leg.from_hub, to_hub=leg.to_hub)
        tr.token += 1  # earlier looks are void; a final walk ends in SUMO's arrivals
        if tr.phase is Phase.TO_PICKUP:  # look when the walk can first have ended
            speed = self.net.params[Mode.WALK].speed_mps * tr.spec.walk_speed_factor
            self._later(tr, now + wait_s + leg.distance_m / speed
                        + self._edge_step_s * (len(leg.edges) - 1))
        if not initial:
            self.bridge.end_stage(pid)

    def _pickup(self, tr: Traveller, now: float) -> None:
        leg = tr.legs[0]
        a, b, mode = self.hub_index[leg.from_hub], self.hub_index[leg.to_hub], leg.mode
        params = self.net.params[mode]
        vid = tr.hold_vehicle[0]
        if vid is None:
            if self.state.available(a, mode) == 0:
                self.counts[(a, mode)]["stockouts"] += 1
                self._replan(tr, a, now, "stock-out")
                return
            best = float(self.state.best_soc[mode][a])
            if params.range_m(best) < leg.distance_m - 1e-6:
                self.counts[(a, mode)]["low_soc"] += 1
                self._replan(tr, a, now, "charge too low")
                return
        vid = self.state.take(a, mode, vid)
        self.counts[(a, mode)]["pickups"] += 1
        dock_held = tr.hold_dock[0]
        tr.hold_vehicle[0] = None
        tr.hold_dock[0] = False
        self._ride(tr, leg, vid, self.state.soc[vid], a, b, dock_held, now)

    def _ride(self, tr, leg: Leg, vid: str, soc: float, a: int, b: int, dock_held: bool,
              now: float) -> None:
        pid = self._pid(tr.spec.id)
        tr.rides += 1
        sumo_id = f"{pid}_r{tr.rides}"
        tr.rental = Rental(vid, sumo_id, leg.mode, a, b, soc, dock_held)
        self.rentals[sumo_id] = tr
        self.bridge.add_vehicle(sumo_id, leg.mode, leg.edges, leg.from_pos_m, leg.to_pos_m)
        unlock = self.net.params[leg.mode].pickup_s
        if unlock > 0 and not tr.replan_at_dock:
            self.bridge.append_wait(pid, f"unlocking at hub {leg.from_hub}", unlock)
        self.bridge.append_ride(pid, leg.edges[-1], sumo_id)
        self.bridge.append_wait(pid, f"docking at hub {leg.to_hub}")
        self.bridge.end_stage(pid)
        tr.phase = Phase.RIDING
        tr.current = RealisedLeg(leg.mode, now, from_hub=leg.from_hub, to_hub=leg.to_hub,
                                 vehicle=vid)
        # the vehicle type's top speed is the mode's planning cap: no ride is faster than this
        cap = self.net.params[leg.mode].speed_mps
        tr.token += 1
        self._later(tr, now + (0.0 if tr.replan_at_dock else unlock) + leg.distance_m / cap)

    def _dropoff(self, tr: Traveller, now: float) -> None:
        rental = tr.rental
        mode, b = rental.mode, rental.to_hub
        pid = self._pid(tr.spec.id)
        if not rental.arrived or self.bridge.road(pid) != self.state.hubs[b].edge:
            # SUMO dropped the rider elsewhere: its vehicle was removed on the way
            self.bridge.remove_person(pid)
            self._finish(tr, "failed", "removed by SUMO mid-ride", now)
            return
        del self.rentals[rental.sumo_id]
        params = self.net.params[mode]
        driven_m, _ = self.bridge.last_stage(self._pid(tr.spec.id))  # as SUMO drove it
        energy = params.energy_wh(driven_m)
        soc = max(rental.soc - energy / params.battery_wh, 0.0)
        self._close_leg(tr, now, driven_m, energy)
        if rental.dock_held or self.state.can_dock(b, mode):
            self.state.dock(b, mode, rental.vehicle, soc, held=rental.dock_held)
            self.counts[(b, mode)]["dropoffs"] += 1
            dock_s = params.dropoff_s
            if dock_s > 0:
                self.bridge.append_wait(self._pid(tr.spec.id), f"docking at hub "
                                        f"{self.state.hubs[b].id}", dock_s)
            tr.rental = None
            tr.legs.pop(0)
            tr.hold_vehicle.pop(0)
            tr.hold_dock.pop(0)
            if tr.replan_at_dock:
                tr.replan_at_dock = False
                self._replan(tr, b, now, "after riding on from a full hub", count=False,
                             wait_s=dock_s)
            else:
                self._next_leg(tr, now, wait_s=dock_s)
            return
        # a full dock: ride on to the nearest hub of the mode with a free dock, then replan
        self.counts[(b, mode)]["full_docks"] += 1
        nxt = self.router.nearest_dock(mode, b, soc)
        if nxt is None:
            self.lost[mode] += 1
            self._finish(tr, "failed", "no hub with a free dock within range", now)
            return
        tr.record.replans += 1
        tr.replan_at_dock = True
        tr.legs[0] = nxt
        self._ride(tr, nxt, rental.vehicle, soc, b, self.hub_index[nxt.to_hub], False, now)

    def _replan(self, tr: Traveller, hub: int, now: float, why: str, *, count=True,
                wait_s: float = 0.0) -> None:
        h = self.state.hubs[hub]
        if count:
            tr.record.replans += 1
        tr.replans_now += 1
        if tr.replans_now > _MAX_REPLANS_PER_STEP:  # the router and the hub disagree: stop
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

    def _finish(self, tr: Traveller, status: str, reason: str, now: float) -> None:
        pid = self._pid(tr.spec.id)
        self._release(tr)
        if tr.rental is not None:
            self.rentals.pop(tr.rental.sumo_id, None)
            if tr.rental.dock_held:
                self.state.release_dock(tr.rental.to_hub, tr.rental.mode)
            if status != "completed":
                self.lost[tr.rental.mode] += 1
            tr.rental = None
        if tr.current is not None and status != "completed":
            tr.current.end_s = now
            tr.record.realised.append(tr.current)
            tr.current = None
        self.active.pop(pid, None)
        self.ledger.finish(tr.record, status, reason, now)

    # ------------------------------------------------------------------- hubs
    def _series(self, now: float) -> None:
        rows = []
        for hub, mode in self.state.slots():
            c = self.counts[(hub, mode)]
            h = self.state.hubs[hub]
            soc = self.state.mean_soc(hub, mode)
            rows.append([now, h.id, mode.value, self.state.stock(hub, mode),
                         self.state.held(hub, mode), self.state.dock_holds(hub, mode),
                         self.state.docks(hub, mode), "" if math.isnan(soc) else round(soc, 4),
                         c["pickups"], c["dropoffs"], c["stockouts"], c["full_docks"]])
        self.ledger.hub_rows(rows)
        for i, h in enumerate(self.state.hubs):
            label = " ".join(f"{m.value[1:4]}:{self.state.stock(i, m)}/{self.state.docks(i, m)}"
                             for m in VEHICLE_MODES if self.state.offers(i, m))
            self.bridge.label_hub(h.id, f"{h.id} {label}")

    # ------------------------------------------------------------------ close
    def close(self, reason: str = "simulation ended before arrival", timing=None) -> dict:
        """Fail every open traveller with ``reason``, write the summary, return it."""
        if self.closed:
            return {}
        stop = getattr(self.router, "close", None)
        if stop is not None:
            stop()
        try:
            now = self.bridge.time()
        except Exception:  # SUMO is gone
            now = float("nan")
        for pid in list(self.active):
            self._finish(self.active[pid], "failed", reason, now)
        if math.isfinite(now):
            self._series(now)
        counters = {
            "stockouts": sum(c["stockouts"] for c in self.counts.values()),
            "low_soc_replans": sum(c["low_soc"] for c in self.counts.values()),
            "full_dock_events": sum(c["full_docks"] for c in self.counts.values()),
            "pickups": sum(c["pickups"] for c in self.counts.values()),
            "dropoffs": sum(c["dropoffs"] for c in self.counts.values()),
            "vehicles_lost": dict(sorted((m.value, n) for m, n in self.lost.items())),
            "router_ms": {"median": round(float(np.median(self.router_ms)), 4)
                          if self.router_ms else None,
                          "total_s": round(sum(self.router_ms) / 1e3, 3),
                          "routings": len(self.router_ms)},
        }
        summary = summarise(self.ledger.final, counters, dict(timing or {}))
        summary["spawned"] = self.spawned
        self.ledger.close(summary)
        self.closed = True
        return summary

    def check_invariants(self) -> None:
        """Stock ledger per hub and mode: initial - pickups + returns = stock, within docks."""
        for slot in self.state.slots():
            c = self.counts[slot]
            stock = self.state.stock(*slot)
            if self.initial_stock[slot] - c["pickups"] + c["dropoffs"] != stock:
                raise AssertionError(f"stock ledger broken at {slot}")
            if not 0 <= stock <= self.state.docks(*slot):
                raise AssertionError(f"stock outside [0, docks] at {slot}")
            if self.state.held(*slot) > stock or \
                    stock + self.state.dock_holds(*slot) > self.state.docks(*slot):
                raise AssertionError(f"holds exceed stock or docks at {slot}")
        for vid, soc in self.state.soc.items():
            if not 0.0 <= soc <= 1.0:
                raise AssertionError(f"charge of {vid} outside [0, 1]: {soc}")


def run(scenario: Scenario, *, gui: bool | None = None, progress: bool = False,
        conn=None, on_step=None) -> dict:
    """Run a scenario headless with libsumo (or sumo-gui through traci), return the summary.

    The network, the layout and the demand are built and validated before SUMO starts.
    ``conn`` chooses the connection module (libsumo, or traci for sumo-gui); ``on_step(plugin,
    conn)`` is called after every step (checks, custom output)."""
    net = Network(scenario.net_file, scenario.params)
    hubs = load_layout(scenario.hubs, net)
    demand = travellers(scenario, net)
    gui = scenario.gui if gui is None else gui
    if conn is None:
        if gui:
            import traci as conn
        else:
            import libsumo as conn
    cmd = ["sumo", "-c", str(scenario.sumo_config), "--end", str(scenario.end_s),
           "--seed", str(scenario.seed), *scenario.sumo_args]
    if gui:  # sumo-gui answers TraCI only once its play button is pressed: --start does it
        cmd = ["sumo-gui", *cmd[1:], "--start", "--quit-on-end"]
        if "--gui-settings-file" not in cmd:
            cmd += ["--gui-settings-file", str(GUI_SETTINGS)]
    conn.start(cmd)
    sumo_s = 0.0
    wall = time.perf_counter()
    reason = "simulation ended before arrival"
    try:
        plugin = EhubPlugin(conn, scenario, network=net, hubs=hubs, demand=demand)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=int(scenario.end_s), unit="sim s", leave=False)
        steps = 0
        sumo_errors = _sumo_errors(conn)
        while True:
            try:
                if conn.simulation.getTime() >= scenario.end_s:
                    break
                t0 = time.perf_counter()
                conn.simulationStep()
                sumo_s += time.perf_counter() - t0
                plugin.step()
                if on_step is not None:
                    on_step(plugin, conn)
            except sumo_errors as exc:
                reason = f"SUMO stopped: {exc}"
                log.error("%s", reason)
                break
            steps += 1
            if bar is not None:
                bar.update(1)
            if not plugin.pending and not plugin.active:
                break
        if bar is not None:
            bar.close()
        timing = {"steps": steps, "sumo_step_s": round(sumo_s, 3),
                  "plugin_s": round(plugin.plugin_s, 3),
                  "wall_s": round(time.perf_counter() - wall, 3)}
        return plugin.close(reason, timing)
    finally:
        try:
            conn.close()
        except Exception as exc:  # a SUMO that died cannot be closed again
            log.warning("closing SUMO: %s", exc)


def _sumo_errors(conn) -> tuple[type[Exception], ...]:
    """The exceptions through which a connection reports that SUMO failed or went away."""
    import traci.exceptions

    errors = (traci.exceptions.TraCIException, traci.exceptions.FatalTraCIError)
    native = getattr(conn, "TraCIException", None)
    return (*errors, native) if isinstance(native, type) else errors

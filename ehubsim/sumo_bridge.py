"""Every call ehubsim makes into SUMO. The connection is passed in: the ``libsumo`` module, the
``traci`` module, or a ``traci.Connection``; nothing here imports a connection globally.

SUMO behaviours this module is built around (SUMO 1.28):
* A person boards a ``depart="triggered"`` vehicle only if that vehicle exists when the person's
  driving stage begins; one added while the person already waits is never boarded. So each hub
  visit is a waiting stage (a decision point): the plugin adds the vehicle, appends the driving
  stage, then ends the wait.
* The driving stage's destination is the vehicle's last edge; the vehicle's ``arrivalPos`` sets
  where the rider alights.
* On a net without walking areas a walk over edges that do not touch only warns ("has a
  disconnect") and the person jumps; legs are checked for adjacency before they get here.
* A finished stage keeps SUMO's realised length and travel time (``getStage(pid, -1)``).
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import traci.constants as tc

from .errors import SimulationError
from .modes import VEHICLE_MODES, Mode, ModeParams

#: a decision-point wait: the plugin ends it within 30 s of its start (a walker is looked at
#: every second from its earliest arrival, a rider on its vehicle's arrival or within 30 s of
#: its vehicle leaving the network without arriving).
#: SUMO keeps every pending wait end in one map and scans it on each removeStage
#: (MSTransportableControl::abortWaiting), so day-long waits made every removeStage slower as
#: the run went on (26 -> 150 us over 40 min at 10x Dublin); short ones keep it flat (~10 us).
#: A wait the plugin missed ends and the traveller leaves SUMO: a failed record, not a person
#: waiting forever.
WAIT_S = 120.0
#: a vehicle this close to its lane's end stands at its head (SUMO stops it ~1 m short)
HEAD_M = 3.0
GUI_SETTINGS = Path(__file__).parent / "data" / "gui" / "hubs.xml"  #: hubs labelled with stock


# ------------------------------------------------------------------ starting and stopping
def sumo_binary(gui: bool = False) -> str:
    """The sumo (or sumo-gui) binary as sumolib finds it: $SUMO_HOME/bin, else the
    eclipse-sumo package's, else the PATH (so an unactivated venv still finds its own)."""
    import sumolib

    return sumolib.checkBinary("sumo-gui" if gui else "sumo")


def sumo_command(config: Path, *, end_s: float, seed: int, args=(), gui: bool = False) -> list:
    """What ehubsim starts: ``sumo -c CONFIG --end END --seed SEED ARGS`` (sumo-gui adds
    ``--start --quit-on-end`` and the hub-label view settings)."""
    cmd = [sumo_binary(gui), "-c", str(config), "--end", str(end_s), "--seed", str(seed),
           *args]
    if gui:  # sumo-gui answers TraCI only once its play button is pressed: --start does it
        cmd += ["--start", "--quit-on-end"]
        if "--gui-settings-file" not in cmd:
            cmd += ["--gui-settings-file", str(GUI_SETTINGS)]
    return cmd


def effective_options(config: Path, args=()) -> dict[str, str]:
    """SUMO's own reading of a configuration and extra arguments, without loading the net:
    ``--save-configuration`` parses every option and writes the result. Raises ValueError with
    SUMO's error in one line when it rejects them."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "effective.sumocfg"
        cmd = [sumo_binary(), "-c", str(config), *args, "--save-configuration", str(out)]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=60,
                                  check=False, stdin=subprocess.DEVNULL)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise ValueError(f"could not run {cmd[0]}: {exc}") from None
        if done.returncode != 0 or not out.is_file():
            lines = [ln.strip() for ln in (done.stderr + done.stdout).splitlines()
                     if ln.strip() and not ln.startswith("Quitting")]
            raise ValueError(" ".join(lines[:2]) or f"sumo exited with {done.returncode}")
        root = ET.parse(out).getroot()
    return {el.tag: el.get("value", "") for el in root.iter() if el is not root
            and el.get("value") is not None}


def has_display() -> bool:
    """Whether a window can be opened (sumo-gui): X or Wayland on Linux, always elsewhere."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def connection(gui: bool):
    """libsumo (in-process, headless) or traci (sumo-gui, or by choice)."""
    if gui:
        import traci

        return traci
    import libsumo

    return libsumo


class SumoConnection(Protocol):
    """What ehubsim uses of a SUMO connection: ``libsumo``, the ``traci`` module or a
    ``traci.Connection`` (their domains are untyped modules and objects, hence Any)."""

    simulation: Any
    person: Any
    vehicle: Any
    vehicletype: Any
    edge: Any
    lane: Any
    route: Any
    poi: Any

    def simulationStep(self, step: float = ...) -> Any: ...

    def close(self) -> Any: ...


def start(conn, cmd: list) -> None:
    """Start SUMO; a refusal becomes a :class:`SimulationError` in one line."""
    try:
        conn.start(cmd)
    except sumo_errors(conn) as exc:
        raise SimulationError(f"SUMO did not start: {exc or 'see its message above'}") from None


def close(conn: SumoConnection) -> None:
    """Close the connection; a SUMO that died cannot be closed again, which is fine."""
    with contextlib.suppress(Exception):  # any failure here means SUMO is already gone
        conn.close()


def sumo_errors(conn) -> tuple[type[Exception], ...]:
    """The exceptions through which a connection reports that SUMO failed or went away."""
    import traci.exceptions

    errors = (traci.exceptions.TraCIException, traci.exceptions.FatalTraCIError)
    native = getattr(conn, "TraCIException", None)
    return (*errors, native) if isinstance(native, type) else errors


@dataclass(frozen=True, eq=False)
class Stage:
    """A handle on one stage the bridge added to a person's plan, so that the plugin asks
    SUMO whether that stage is current (:meth:`SumoBridge.is_current`) instead of counting the
    stages it has left."""

    serial: int
    kind: str  #: walk, wait or ride


@dataclass
class StepEvents:
    """What SUMO reports after one step, read in a few list calls."""

    time_s: float
    arrived_persons: set[str] = field(default_factory=set)
    arrived_vehicles: set[str] = field(default_factory=set)
    teleporting: set[str] = field(default_factory=set)
    departed: set[str] = field(default_factory=set)


class SumoBridge:
    """Reads and writes of one SUMO run through ``conn``."""

    def __init__(self, conn: SumoConnection, params: dict[Mode, ModeParams], *,
                 prefix: str = "ehub"):
        self.conn = conn
        self.prefix = prefix
        self.vtype = {m: f"{prefix}_{m.value}" for m in VEHICLE_MODES}
        self._traci = not _is_libsumo(conn)
        raw: Any = conn  # traci keeps its errors in a module of their own, libsumo does not
        self._error = raw.exceptions.TraCIException if self._traci else raw.TraCIException
        self._speed_edges: list[str] = []
        self._lane_length: dict[str, float] = {}  #: lanes looked at: a net's lengths are fixed
        self._serial = 0  #: stages added
        self._plans: dict[str, list[Stage]] = {}  #: per person, the stages added, in order
        for mode in VEHICLE_MODES:
            p = params[mode]
            base = "DEFAULT_VEHTYPE" if p.vclass in ("passenger", "taxi", "evehicle") \
                else "DEFAULT_BIKETYPE"
            conn.vehicletype.copy(base, self.vtype[mode])
            conn.vehicletype.setVehicleClass(self.vtype[mode], p.vclass)
            conn.vehicletype.setMaxSpeed(self.vtype[mode], p.speed_mps)
            conn.vehicletype.setSpeedFactor(self.vtype[mode], 1.0)
            conn.vehicletype.setSpeedDeviation(self.vtype[mode], 0.0)
            # the type the plan models (ModeParams.accel_mps2, sigma: SUMO's defaults)
            conn.vehicletype.setAccel(self.vtype[mode], p.accel_mps2)
            conn.vehicletype.setImperfection(self.vtype[mode], p.sigma)

    def step(self) -> None:
        self.conn.simulationStep()

    # --------------------------------------------------------------- reading
    def time(self) -> float:
        return float(self.conn.simulation.getTime())

    def events(self) -> StepEvents:
        sim = self.conn.simulation
        return StepEvents(float(sim.getTime()), set(sim.getArrivedPersonIDList()),
                          set(sim.getArrivedIDList()), set(sim.getStartingTeleportIDList()),
                          set(sim.getDepartedIDList()))

    def persons(self) -> set[str]:
        return set(self.conn.person.getIDList())

    def road(self, pid: str) -> str:
        return self.conn.person.getRoadID(pid)

    def lane_pos(self, pid: str) -> float:
        """The person's position along its edge."""
        return self.conn.person.getLanePosition(pid)

    def last_stage(self, pid: str) -> tuple[float, float]:
        """(length m, travel time s) of the person's previous stage as SUMO carried it out."""
        stage = self.conn.person.getStage(pid, -1)
        return float(stage.length), float(stage.travelTime)

    def pedestrian_model(self) -> str:
        return str(self.conn.simulation.getOption("pedestrian.model"))

    def watch_edge_speeds(self, edges: list[str]) -> None:
        """Prepare :meth:`edge_speeds` for these edges."""
        self._speed_edges = list(edges)
        self._watched = set(edges)
        self._occupied: set[str] = set()

    def edge_speeds(self) -> dict[str, float]:
        """Last-step mean speed (m/s) of the watched edges that may have changed since the
        last call: only edges a vehicle is on now, or was on at the last call, can differ
        from their limit (SUMO gives an empty edge's speed limit)."""
        if self._traci:
            # every vehicle's edge in one message: a context subscription whose window is this
            # step alone is answered at once and never evaluated again (a standing
            # subscription of every edge's speed cost SUMO ~0.4 s a step on Dublin)
            t = self.time()
            ego = self._speed_edges[0]
            self.conn.edge.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, 1e7,
                                            [tc.VAR_ROAD_ID], t, t)
            res = self.conn.edge.getContextSubscriptionResults(ego) or {}
            now = {v[tc.VAR_ROAD_ID] for v in res.values()} & self._watched
        else:  # in process, direct reads cost less than any subscription
            road = self.conn.vehicle.getRoadID
            now = {road(v) for v in self.conn.vehicle.getIDList()} & self._watched
        get = self.conn.edge.getLastStepMeanSpeed
        out = {e: get(e) for e in sorted(now | self._occupied)}
        self._occupied = now
        return out

    # --------------------------------------------------------------- writing
    def add_person(self, pid: str, edge: str, pos: float, speed_factor: float) -> None:
        self.conn.person.add(pid, edge, pos, depart=-3)  # -3: "now"
        self.conn.person.setSpeedFactor(pid, float(speed_factor))

    def append_walk(self, pid: str, edges, arrival_pos: float, speed_mps: float = -1.0
                    ) -> Stage:
        self.conn.person.appendWalkingStage(pid, list(edges), float(arrival_pos),
                                            speed=float(speed_mps))
        return self._added(pid, "walk")

    def append_wait(self, pid: str, description: str, duration_s: float = WAIT_S) -> Stage:
        self.conn.person.appendWaitingStage(pid, float(duration_s), description)
        return self._added(pid, "wait")

    def append_ride(self, pid: str, to_edge: str, vehicle: str) -> Stage:
        self.conn.person.appendDrivingStage(pid, to_edge, vehicle)
        return self._added(pid, "ride")

    def _added(self, pid: str, kind: str) -> Stage:
        self._serial += 1
        stage = Stage(self._serial, kind)
        self._plans.setdefault(pid, []).append(stage)
        return stage

    def is_current(self, pid: str, stage: Stage | None) -> bool | None:
        """Whether ``stage`` is the person's current stage; None if the person is gone."""
        role = self.current_role(pid, {"it": stage} if stage is not None else {})
        return None if role is None else role == "it"

    def current_role(self, pid: str, stages: dict) -> str | None:
        """Which of ``stages`` (role -> :class:`Stage`) is the person's current stage: its
        role, "" if none is, None if the person is gone. SUMO keeps the current stage and the
        ones after it, so a stage is current when the stages left are it and the ones the
        bridge added after it: one call to SUMO, whatever the number of stages asked about."""
        remaining = self.remaining_stages(pid)
        if remaining is None:
            return None
        plan = self._plans.get(pid, [])
        at = len(plan) - remaining
        current = plan[at] if 0 <= at < len(plan) else None
        for role, stage in stages.items():
            if stage is not None and stage is current:  # a handle is its identity
                return role
        return ""

    def remaining_stages(self, pid: str) -> int | None:
        """Stages the person has left (the current one included); None if it is gone."""
        try:
            return int(self.conn.person.getRemainingStages(pid))
        except self._error:
            return None

    def forget(self, pid: str) -> None:
        """The person's stages are no longer asked about (it has its final record)."""
        self._plans.pop(pid, None)

    def end_stage(self, pid: str) -> None:
        """End the person's current stage (its decision-point wait)."""
        self.conn.person.removeStage(pid, 0)

    def add_vehicle(self, vid: str, mode: Mode, edges, depart_pos: float,
                    arrival_pos: float) -> None:
        route = f"{vid}_route"
        self.conn.route.add(route, list(edges))
        self.conn.vehicle.add(vid, route, typeID=self.vtype[mode], depart="triggered",
                              departPos=f"{depart_pos:.3f}", arrivalPos=f"{arrival_pos:.3f}")

    # ------------------------------------------------------------------- vans
    @property
    def van_type(self) -> str:
        """The operator's vans: SUMO's default car as a delivery van (vClass delivery, 6.5 m),
        defined when first asked for."""
        vtype = f"{self.prefix}_van"
        if not getattr(self, "_van_defined", False):
            vt = self.conn.vehicletype
            vt.copy("DEFAULT_VEHTYPE", vtype)
            vt.setVehicleClass(vtype, "delivery")
            vt.setLength(vtype, 6.5)
            vt.setColor(vtype, (255, 140, 0, 255))
            self._van_defined = True
        return vtype

    def van_route(self, from_edge: str, to_edge: str) -> tuple[list[str], float] | None:
        """(edges, travel time s) of SUMO's fastest route for a van between two edges now
        (``simulation.findRoute``: the current edge travel times); None if none exists."""
        try:
            stage = self.conn.simulation.findRoute(from_edge, to_edge, vType=self.van_type)
        except self._error:
            return None
        edges = list(stage.edges)
        return (edges, float(stage.travelTime)) if edges else None

    def edge_allows(self, edge: str, vclass: str) -> bool:
        """Whether any lane of ``edge`` admits ``vclass`` (a sidewalk is often lane 0)."""
        lanes = int(self.conn.edge.getLaneNumber(edge))
        for i in range(lanes):
            allowed = self.conn.lane.getAllowed(f"{edge}_{i}")
            disallowed = self.conn.lane.getDisallowed(f"{edge}_{i}")
            if (not allowed or vclass in allowed) and vclass not in disallowed:
                return True
        return False

    def add_van(self, vid: str, edges, depart_pos: float, arrival_pos: float) -> None:
        """A van leaves now along ``edges`` (it is inserted as soon as its lane has room)."""
        route = f"{vid}_route"
        self.conn.route.add(route, list(edges))
        self.conn.vehicle.add(vid, route, typeID=self.van_type, depart="now",
                              departPos=f"{depart_pos:.3f}", arrivalPos=f"{arrival_pos:.3f}")

    def vehicles(self) -> set[str]:
        """The vehicles on the network now (inserted, not yet arrived)."""
        return set(self.conn.vehicle.getIDList())

    def rest_of_route(self, vid: str) -> list[str] | None:
        """A driving vehicle's route from its current edge on; None on a junction or while
        teleporting (no current normal edge)."""
        road = self.conn.vehicle.getRoadID(vid)
        if not road or road.startswith(":"):
            return None
        return list(self.conn.vehicle.getRoute(vid))[self.conn.vehicle.getRouteIndex(vid):]

    def standing(self, vids, min_wait_s: float) -> dict[str, float]:
        """vid -> seconds stood, for the vehicles of ``vids`` that have stood ``min_wait_s``
        (SUMO's waiting time: since the vehicle last moved faster than 0.1 m/s)."""
        wait = self.conn.vehicle.getWaitingTime
        return {vid: w for vid in vids if (w := wait(vid)) >= min_wait_s}

    def at_lane_ends(self, waits: dict[str, float], held_s: float
                     ) -> dict[str, tuple[list[str], list[str]]]:
        """Vehicles of ``waits`` (vid -> seconds stood, from :meth:`standing`) standing at the
        head of their lane that cannot go on along their route: vid -> (rest of route from the
        current edge, the other edges the lane leads to). Either none of the lane's links leads
        to the next edge, whatever it stood (SUMO holds it until a gap
        opens on a lane that does: "wrong lane" teleport at --time-to-teleport; on a very short
        edge under a stream none may open), or it has stood ``held_s`` before a link that stays
        closed (a minor link starved by its foes, a queue spilling back). Vehicles on a junction
        or without lanes (the mesoscopic model) are left out, and those queued behind another:
        the head goes first."""
        v, lane_api, out = self.conn.vehicle, self.conn.lane, {}
        for vid, wait in waits.items():
            lane = v.getLaneID(vid)
            if not lane or lane.startswith(":"):
                continue
            length = self._lane_length.get(lane)
            if length is None:
                length = self._lane_length[lane] = lane_api.getLength(lane)
            if v.getLanePosition(vid) < length - HEAD_M:
                continue
            route, i = v.getRoute(vid), v.getRouteIndex(vid)
            if i + 1 >= len(route):
                continue
            exits = sorted({link[0].rsplit("_", 1)[0] for link in lane_api.getLinks(lane)})
            if route[i + 1] not in exits:
                out[vid] = (list(route[i:]), exits)
            elif wait >= held_s and len(exits) > 1:
                out[vid] = (list(route[i:]), [e for e in exits if e != route[i + 1]])
        return out

    def vehicle_places(self, vid: str) -> list[tuple[str, float]]:
        """Where a vehicle stands as (edge, position) on a normal edge: its edge; on a junction,
        the last edge of its route at its end, then the next at 0 (SUMO places a rider who
        gets off on a junction at the end of the walk's first edge, so a walk from the next
        edge at 0 skipped that edge); none while teleporting."""
        v = self.conn.vehicle
        road = v.getRoadID(vid)
        if not road:
            return []
        if not road.startswith(":"):
            return [(road, float(v.getLanePosition(vid)))]
        route, i = v.getRoute(vid), v.getRouteIndex(vid)
        last = (route[i], float(self.conn.lane.getLength(f"{route[i]}_0")))
        return [last, (route[i + 1], 0.0)] if i + 1 < len(route) else [last]

    def dismount(self, pid: str, vid: str, edges, arrival_pos: float, description: str
                 ) -> tuple[Stage, Stage]:
        """The rider of ``vid`` gets off where the vehicle stands, walks ``edges`` (the first is
        the vehicle's) to ``arrival_pos`` and waits there (``description``); the vehicle
        leaves the network. Aborting the driving stage ends it at the vehicle's position, with
        the length driven (``last_stage``), but the stage after it stays on the edge it was
        appended on, the ride's last (the rider would jump there), so that one is replaced
        first; removing the vehicle with its rider aboard drops the rider at the ride's end.
        Returns the handles of the walk and the wait."""
        person = self.conn.person
        person.removeStage(pid, 1)  # the docking wait that followed the ride
        plan = self._plans.get(pid, [])
        if plan and plan[-1].kind == "wait":  # it was the last stage added
            plan.pop()
        # SUMO starts an appended walk where the plan last arrived (libsumo 1.28
        # Person::appendWalkingStage: the ride's edge's end), warning "Invalid departPos" when
        # that edge is longer than the walk's first; a placeholder ride to the walk's first
        # edge makes it that edge's end. It goes before the rider gets off (who then walks
        # from where the vehicle stands, as before).
        person.appendDrivingStage(pid, edges[0], f"{self.prefix}_placeholder")
        walk = self.append_walk(pid, edges, arrival_pos)
        wait = self.append_wait(pid, description)
        person.removeStage(pid, 1)  # the placeholder
        person.removeStage(pid, 0)  # off the vehicle, where it stands
        self.conn.vehicle.remove(vid)
        return walk, wait

    def set_route(self, vid: str, edges) -> None:
        """Give a driving vehicle a new route from its current edge (same last edge: its
        rider's driving stage ends there)."""
        self.conn.vehicle.setRoute(vid, list(edges))

    def remove_person(self, pid: str) -> None:
        if pid in self.conn.person.getIDList():
            self.conn.person.remove(pid)

    # ------------------------------------------------------------------- gui
    @property
    def drawn(self) -> bool:
        """Whether hubs are drawn: only over traci, the one connection a sumo-gui window is
        behind (libsumo runs headless here), so a city's labels cost a headless run nothing."""
        return self._traci

    def show_hubs(self, hubs) -> None:
        """A point of interest per hub, labelled with its stock (seen in sumo-gui)."""
        if not self.drawn:
            return
        for hub in hubs:
            x, y = lane_xy(self.conn, hub.edge, hub.pos_m)
            self.conn.poi.add(f"{self.prefix}_hub_{hub.id}", float(x), float(y),
                              (0, 160, 220, 255), poiType=hub.id, layer=100, width=12,
                              height=12)

    def label_hub(self, hub_id: str, label: str) -> None:
        self.conn.poi.setType(f"{self.prefix}_hub_{hub_id}", label)


def _is_libsumo(conn) -> bool:
    return getattr(conn, "__name__", "").startswith("libsumo")


def lane_xy(conn, edge: str, pos: float) -> tuple[float, float]:
    """Network coordinates of a point on an edge's first lane."""
    x, y = conn.simulation.convert2D(edge, pos, 0)
    return float(x), float(y)


__all__ = ["GUI_SETTINGS", "StepEvents", "SumoBridge", "close", "connection", "effective_options",
           "lane_xy", "start", "sumo_binary", "sumo_command", "sumo_errors"]

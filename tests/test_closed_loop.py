"""The closed loop in real SUMO: ledger invariants, the hard cases, regression, determinism."""

from __future__ import annotations

import csv
import itertools
import json
import shutil
import subprocess
from pathlib import Path

import libsumo
import numpy as np
import pytest
import traci
import traci.constants as tc
import yaml

from ehubsim.errors import ScenarioError, SimulationError
from ehubsim.loop import EhubPlugin
from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.policies import Policies
from ehubsim.runner import run
from ehubsim.scenario import load_scenario
from ehubsim.summary import InvalidOD, Share

from .conftest import ROOT
from .helpers import (
    BIKES_ONLY,
    HUB_A,
    HUB_B,
    HUB_C,
    SCEN,
    TWO_RIDERS,
    checked,
    dublin_scenario,
    ledger,
    scenario,
)

EXPECTED = SCEN / "expected"
_P = Policies()  # the defaults the tests' timings are stated in
DISMOUNT_S, EXIT_WAIT_S, HUB_DEPARTURE_GAP_S = _P.dismount_s, _P.exit_wait_s, _P.hub_departure_gap_s
LANE_END_CHECK_S, LANE_END_WAIT_S, LANE_HELD_S = (_P.lane_end_check_s, _P.lane_end_wait_s,
                                                  _P.lane_held_s)
SPEED_LAG_S = _P.speed_lag_s






def stop_car(conn, edge: str, pos: float, duration_s: float) -> None:
    """A car that stands ``duration_s`` on the road lane (1) of a grid edge, front at ``pos``."""
    conn.route.add("blocked", [edge])
    conn.vehicle.add("blocker", "blocked", depart="now", departPos=str(pos - 1),
                     departLane="1")
    conn.vehicle.setStop("blocker", edge, pos=pos, laneIndex=1, duration=duration_s)




def expected_ids(sc):
    with sc.trips.open(newline="") as fh:
        return {r["id"] for r in csv.DictReader(fh)}


def test_every_traveller_ends_in_one_record_and_stock_balances(tmp_path):
    sc = scenario(tmp_path)
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc) and summary.travellers == len(rows) == 4
    assert summary.completed == 4
    assert summary.stockouts == 1 and summary.replans == 1  # no holds: c finds no bike
    assert summary.pickups == summary.dropoffs
    for r in rows.values():
        assert float(r["realised_travel_time_s"]) > 0
        assert r["realised_modes"].split()[0] == r["realised_modes"].split()[-1] == "walk"
    # c docks its bike at "middle" on x20 and its scooter leaves from the other edge of that
    # street, -x20, at the same point: the rider crosses, SUMO drives the planned route
    planned = next(leg for leg in json.loads(rows["c"]["planned_legs"])
                   if leg["mode"] == "escooter")
    ridden = next(leg for leg in json.loads(rows["c"]["realised_legs"])
                  if leg["mode"] == "escooter")
    assert planned["from_edge"] == "-x20" and planned["from_hub"] == "middle"
    assert abs(ridden["distance_m"] - planned["distance_m"]) < 1.0


def test_a_fixed_seed_reproduces_the_committed_ledger(tmp_path):
    sc = scenario(tmp_path)
    run(sc)
    for name in ("trips.csv", "hub_series.csv"):
        assert (sc.output / name).read_text() == (EXPECTED / name).read_text(), name


def test_libsumo_and_traci_give_the_same_ledger(tmp_path):
    a = scenario(tmp_path / "a")
    b = scenario(tmp_path / "b")
    run(a, conn=libsumo)
    run(b, conn=traci)
    for name in ("trips.csv", "hub_series.csv"):
        assert (a.output / name).read_text() == (b.output / name).read_text(), name


@pytest.mark.parametrize("interval", [5, 60])
def test_speeds_read_reach_the_router_before_the_next_reading(tmp_path, interval):
    sc = scenario(tmp_path, router={"algorithm": "exact", "speed_interval_s": interval})
    applied, seen = {}, []
    run(sc, on_step=lambda plugin, conn: seen.append(plugin.now) or applied.setdefault(
        plugin.net.speed_version, plugin.now))
    lag = min(SPEED_LAG_S, interval)  # a reading more often than the lag: the interval
    due = [t + lag for t in np.arange(seen[0], seen[-1] + 1, interval) if t + lag <= seen[-1]]
    assert len(due) > 5 and sorted(applied.values())[1:] == due  # each, at its time
    assert max(applied) == len(due)


def test_a_traveller_turned_away_max_stockouts_times_walks_the_rest(tmp_path):
    """b finds west without a car (a took it); patient it rides on from west (the committed
    ledger), with max_stockouts 1 it walks the rest of the way."""
    impatient = {"name": "neutral", "share": 1.0, "alpha": {"walk": 2.0}, "max_stockouts": 1}
    sc = scenario(tmp_path, profiles=[impatient])
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert summary.stockouts == 1 and summary.walked_after_stockouts == 1
    assert rows["b"]["status"] == "completed" and rows["b"]["replans"] == "1"
    assert rows["b"]["realised_modes"] == "walk walk"  # to west, then on foot to -y43
    walked = json.loads(rows["b"]["realised_legs"])
    assert walked[0]["to_hub"] == "west" and walked[1]["mode"] == "walk"
    assert rows["a"]["realised_modes"] == "walk ecar walk"


def test_max_stockouts_defaults_to_three_and_null_never_gives_up(tmp_path):
    patient = {"name": "neutral", "share": 1.0, "max_stockouts": None}
    assert scenario(tmp_path / "a").profiles[0].max_stockouts == 3
    assert scenario(tmp_path / "b", profiles=[patient]).profiles[0].max_stockouts is None


def test_holds_prevent_the_stock_out(tmp_path):
    sc = scenario(tmp_path, policies={"reservation": "hold"})
    summary = run(sc, on_step=checked).summary
    assert summary.stockouts == 0 and summary.replans == 0
    assert summary.completed == 4




def test_a_rider_at_a_full_dock_goes_on_to_the_nearest_free_one(tmp_path):
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B, HUB_C], trips=TWO_RIDERS, profiles=[BIKES_ONLY])
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert summary.full_dock_events == 1 and summary.completed == 2
    late = max(rows.values(), key=lambda r: float(r["end_s"]))
    assert late["realised_modes"] == "walk ebike ebike walk" and int(late["replans"]) >= 1


def test_rentals_leave_a_hub_apart_even_when_their_riders_unlock_together(tmp_path):
    # both riders reach hub A in the same step: at ten times the Dublin demand SUMO inserted
    # two such rentals on top of each other (collision at insertion, one teleported)
    trips = [("r1", 1, "x00", "x30", 59.6, 120), ("r2", 1, "x00", "x30", 59.7, 120),
             ("r3", 2, "x00", "x30", 59.8, 120)]
    a = dict(HUB_A, modes={"ebike": {"vehicles": 3, "docks": 3, "soc": 0.9}})
    b = dict(HUB_B, modes={"ebike": {"vehicles": 0, "docks": 3}})
    sc = scenario(tmp_path, hubs=[a, b], trips=trips, profiles=[BIKES_ONLY])
    entered = {}

    def watch(plugin, conn):
        plugin.check_invariants()
        for vid in conn.vehicle.getIDList():
            if vid in plugin.rentals:
                entered.setdefault(vid, plugin.now)

    summary = run(sc, on_step=watch).summary
    assert summary.completed == 3 and summary.teleported == 0
    unlocked = sorted(float(json.loads(r["realised_legs"])[1]["start_s"])
                      for r in ledger(sc).values())
    assert unlocked[0] == unlocked[1]  # the case: two unlocks begun in the same step
    times = sorted(entered.values())
    assert len(times) == 3
    assert all(b - a >= HUB_DEPARTURE_GAP_S for a, b in itertools.pairwise(times))


def test_a_rider_is_rerouted_round_a_jam_measured_ahead_of_it(tmp_path, monkeypatch):
    import ehubsim.sumo_bridge as bridge

    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=TWO_RIDERS[:1], profiles=[BIKES_ONLY],
                  router={"algorithm": "exact", "speed_interval_s": 10})
    real = bridge.SumoBridge.edge_speeds
    jammed = lambda self: {**real(self), **({"x20": 0.0} if self.time() >= 40 else {})}  # noqa: E731
    monkeypatch.setattr(bridge.SumoBridge, "edge_speeds", jammed)
    summary = run(sc, on_step=checked).summary
    assert summary.completed == 1 and summary.rerouted_on_the_way == 1
    row = next(iter(ledger(sc).values()))
    planned = json.loads(row["planned_legs"])[1]
    assert planned["mode"] == "ebike" and "x20" in planned["edges"]  # planned before the jam
    ride = json.loads(row["realised_legs"])[1]
    assert ride["distance_m"] > planned["distance_m"] + 100  # SUMO drove the detour


def test_charge_too_low_for_the_planned_leg_replans(tmp_path):
    a = dict(HUB_A, modes={"ebike": {"vehicles": 2, "docks": 2, "soc": [0.9, 0.055]}})
    b = dict(HUB_B, modes={"ebike": {"vehicles": 0, "docks": 3}})
    sc = scenario(tmp_path, hubs=[a, b], trips=TWO_RIDERS, profiles=[BIKES_ONLY])
    summary = run(sc, on_step=checked).summary
    assert summary.low_soc_replans == 1 and summary.completed == 2
    # the second rider finds only the flat bike, replans at the hub and walks on
    assert sorted(r["realised_modes"] for r in ledger(sc).values()) == ["walk ebike walk",
                                                                        "walk walk"]


def test_a_vehicle_removed_mid_ride_fails_its_rider_and_is_lost(tmp_path):
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=TWO_RIDERS[:1], profiles=[BIKES_ONLY])
    removed = []

    def remove_rental(plugin, conn):
        plugin.check_invariants()
        for vid in conn.vehicle.getIDList():
            if vid in plugin.rentals and not removed:
                conn.vehicle.remove(vid)
                removed.append(vid)

    summary = run(sc, on_step=remove_rental).summary
    row = ledger(sc)["r1"]
    assert removed and row["status"] == "failed" and "mid-ride" in row["reason"]
    assert summary.vehicles_lost == {"ebike": {"removed by SUMO mid-ride": 1}}
    assert summary.vehicles_in_use_at_end["ebike"] == 0


def test_the_run_ending_early_fails_every_open_traveller(tmp_path):
    sc = scenario(tmp_path, sumo={"config": str(SCEN / "grid.sumocfg"), "end_s": 60})
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc)
    assert summary.failed == 4
    assert {r["reason"] for r in rows.values()} == {"simulation ended before arrival"}


def test_sumo_dying_mid_run_closes_the_ledger(tmp_path):
    sc = scenario(tmp_path)

    def kill_sumo(plugin, conn):
        if conn.simulation.getTime() == 100:  # the SUMO process dies under traci
            wrapper = conn.getConnection()._process  # eclipse-sumo's `sumo` wraps the binary
            subprocess.run(["pkill", "-9", "-P", str(wrapper.pid)], check=False)
            wrapper.kill()

    with pytest.raises(SimulationError) as err:
        run(sc, conn=traci, on_step=kill_sumo)
    summary = err.value.result.summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc)  # every traveller that entered has its record
    failed = [r for r in rows.values() if r["status"] == "failed"]
    assert len(failed) == summary.failed == 4
    assert all(r["reason"].startswith("run interrupted: SUMO stopped") for r in failed)
    on_disk = json.loads((sc.output / "summary.json").read_text())
    assert on_disk["outcome"] == "error" and on_disk["failed"] == 4


def test_a_fatal_sumo_error_in_libsumo_ends_the_run_and_closes_the_ledger(tmp_path):
    """libsumo reports a bad walk only at the next step, and would go on stepping after it."""
    class FailingLibsumo:
        __name__ = "libsumo"  # the bridge tells libsumo from traci by the module's name

        def __getattr__(self, name):
            return getattr(libsumo, name)

        def simulationStep(self, *args):
            if libsumo.simulation.getTime() >= 100:
                raise libsumo.TraCIException("Person 'x' has no sidewalk on edge 'e'")
            libsumo.simulationStep(*args)

    sc = scenario(tmp_path)
    with pytest.raises(SimulationError) as err:
        run(sc, conn=FailingLibsumo(), on_step=checked)
    summary = err.value.result.summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc) and summary.failed == 4
    assert all(r["reason"] == "run interrupted: SUMO stopped: Person 'x' has no sidewalk on "
               "edge 'e'" for r in rows.values())
    assert summary.steps == 100 and (sc.output / "summary.json").is_file()


def test_gui_runs_start_sumo_gui_playing_with_hubs_labelled(tmp_path, monkeypatch):
    """sumo-gui answers TraCI only once playing; the view settings label the hub POIs."""
    from ehubsim.sumo_bridge import GUI_SETTINGS

    class Started(Exception):
        pass

    class Conn:
        def start(self, cmd):
            self.cmd = cmd
            raise Started

        def close(self):
            pass

    conn = Conn()
    monkeypatch.setenv("DISPLAY", ":99")  # the command is all this test looks at
    with pytest.raises(Started):
        run(scenario(tmp_path), gui=True, conn=conn)
    assert Path(conn.cmd[0]).name == "sumo-gui" and "--start" in conn.cmd
    settings = conn.cmd[conn.cmd.index("--gui-settings-file") + 1]
    assert settings == str(GUI_SETTINGS) and 'poiType_show="1"' in GUI_SETTINGS.read_text()


def test_the_plugin_is_a_step_listener_in_two_lines(tmp_path):
    sc = scenario(tmp_path)
    libsumo.start(["sumo", "-c", str(sc.sumo_config), "--seed", str(sc.seed)])
    try:
        plugin = EhubPlugin.from_scenario(sc.path, libsumo)
        libsumo.addStepListener(plugin)
        while plugin.active or plugin.pending:
            libsumo.simulationStep()
        summary = plugin.close()
    finally:
        libsumo.close()
    assert summary.completed == 4


BAD = [
    ("unknown key", lambda d: d.update(colour="red"), "colour"),
    ("missing hubs", lambda d: d.pop("hubs"), "hubs"),
    ("hubs file missing", lambda d: d.update(hubs="nope.yaml"), "hubs"),
    ("shares", lambda d: d.update(profiles=[{"name": "a", "share": 0.5}]), "profiles"),
    ("reservation", lambda d: d.update(policies={"reservation": {"ebike": "maybe"}}),
     "policies.reservation.ebike"),
    ("algorithm", lambda d: d.update(router={"algorithm": "guess"}), "router.algorithm"),
    ("solver", lambda d: d.update(router={"algorithm": "milp", "solver": "gurobi"}),
     "router.solver"),
    ("solver of the exact router", lambda d: d.update(router={"solver": "cbc"}),
     "router.solver"),
    ("prune", lambda d: d.update(router={"algorithm": "milp", "prune": "no"}), "router.prune"),
    ("negative rate", lambda d: d.update(demand={"od": "od.csv", "rates": [
        {"begin_s": 0, "end_s": 10, "per_hour": -1}]}), "demand.rates[0].per_hour"),
    ("alpha", lambda d: d.update(profiles=[{"name": "a", "share": 1, "alpha": {"walk": 0}}]),
     "profiles[0].alpha.walk"),
    ("seed", lambda d: d.update(seed=-3), "seed"),
    ("patience", lambda d: d.update(profiles=[{"name": "a", "share": 1, "max_stockouts": 0}]),
     "profiles[0].max_stockouts"),
    ("mode override", lambda d: d.update(modes={"ebike": {"speed_mps": "fast"}}),
     "modes.ebike.speed_mps"),
]


@pytest.mark.parametrize(("what", "change", "field"), BAD, ids=[b[0] for b in BAD])
def test_bad_scenarios_fail_before_sumo_starts(tmp_path, what, change, field):
    shutil.copy(SCEN / "grid_trips.csv", tmp_path / "trips.csv")
    (tmp_path / "od.csv").write_text("id,from_edge,to_edge\n1,x00,x33\n")
    doc = yaml.safe_load((SCEN / "grid.yaml").read_text())
    doc["sumo"]["config"] = str(SCEN / "grid.sumocfg")
    doc["hubs"] = str(ROOT / "tests" / "data" / "grid_hubs.yaml")
    doc["demand"]["trips"] = "trips.csv"
    change(doc)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError) as err:
        run(load_scenario(path), conn=_NoSumo)
    assert err.value.file == str(path.resolve()) and err.value.field == field


def test_a_trip_row_that_cannot_be_walked_is_left_out_and_reported(tmp_path):
    trips = [("ok", 1, "x00", "x33", 1, 1), ("bad", 2, "x00", "nowhere", 1, 1)]
    res = run(scenario(tmp_path / "lax", trips=trips))
    assert [r.traveller for r in res.records] == ["ok"]
    assert res.summary.invalid_od == InvalidOD(1, [["bad", "unknown to edge 'nowhere'"]])


def test_strict_makes_a_trip_row_that_cannot_be_walked_an_error(tmp_path):
    trips = [("ok", 1, "x00", "x33", 1, 1), ("bad", 2, "x00", "nowhere", 1, 1)]
    sc = scenario(tmp_path, trips=trips, strict=True)
    with pytest.raises(ScenarioError, match="nowhere") as err:
        run(sc, conn=_NoSumo)
    assert err.value.field == "line 3" and err.value.value == "bad"


class _NoSumo:
    @staticmethod
    def start(cmd):
        raise AssertionError("SUMO started before the input was validated")




def test_dublin_short_run_keeps_the_invariants(tmp_path):
    sc = dublin_scenario(tmp_path, 3000)
    steps = []

    def every_ten(plugin, conn):
        steps.append(1)
        if len(steps) % 10 == 0:
            plugin.check_invariants()

    summary = run(sc, on_step=every_ten).summary
    rows = ledger(sc)
    assert len(rows) == summary.travellers == summary.spawned >= 150
    assert summary.completion_rate > 0.9
    assert summary.pickups > 50


def test_expected_ledger_is_committed():
    assert (EXPECTED / "trips.csv").is_file() and (EXPECTED / "hub_series.csv").is_file()
    assert Path(EXPECTED / "README.md").is_file()


def test_a_pedestrian_model_other_than_noninteracting_is_warned_about(tmp_path):
    from ehubsim.runner import prepare

    sc = scenario(tmp_path, sumo={"config": str(SCEN / "grid.sumocfg"),
                                  "args": ["--pedestrian.model", "striping",
                                           "--step-length", "2"]})
    warnings = prepare(sc).notes["warnings"]
    assert len(warnings) == 2 and "'striping'" in warnings[0] and "2 s" in warnings[1]
    assert prepare(scenario(tmp_path / "ok")).notes["warnings"] == []


def test_vehicles_ridden_at_the_end_are_in_use_not_lost_and_their_energy_counts(tmp_path):
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B, HUB_C], trips=TWO_RIDERS, profiles=[BIKES_ONLY],
                  sumo={"config": str(SCEN / "grid.sumocfg"), "end_s": 150})
    s = run(sc, on_step=checked).summary
    assert s.vehicles_in_use_at_end["ebike"] == 2 and s.vehicles_lost == {}
    assert s.completed == 0 and s.energy_used_wh["ebike"] == 0  # no ride has ended
    s = run(scenario(tmp_path / "all", hubs=[HUB_A, HUB_B, HUB_C], trips=TWO_RIDERS,
                     profiles=[BIKES_ONLY]), on_step=checked).summary
    rode = s.travellers_by_vehicle_mode
    assert rode["ebike"].travellers == 2 and rode["ecar"].travellers == 0
    assert s.mode_combinations == {"walk + ebike": Share(2, 1.0)}
    assert s.energy_used_wh["ebike"] > 0


def test_the_mesoscopic_model_runs_the_same_loop(tmp_path):
    """SUMO's queue model (--mesosim) moves vehicles edge queue by edge queue: riders still
    ride, dock and walk on, and every record closes (the Dublin run at ten times the demand
    uses it: no gridlock, 20x less stepping)."""
    sc = scenario(tmp_path, sumo={"config": str(SCEN / "grid.sumocfg"),
                                  "args": ["--mesosim", "true"]})
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc) and summary.completed == 4
    assert summary.pickups == summary.dropoffs > 0 and summary.teleported == 0
    rides = [leg for r in rows.values() for leg in json.loads(r["realised_legs"])
             if leg["mode"] != "walk"]
    assert rides and all(leg["end_s"] > leg["start_s"] and leg["distance_m"] > 0
                         for leg in rides)


def lane_end_net(tmp_path) -> Path:
    """Leeson Street at the canal, in small: the 0.2 m edge f between junctions B and C has two
    lanes; e lands on lane 1, which leads only to h; g leaves from lane 2, which s feeds. The
    other edges close the loop (built here by netconvert from these sources)."""
    import sumolib

    nodes = {"A": (0, 0), "B": (100, 0), "C": (106, 0), "D": (206, 0), "G": (306, 0),
             "F": (150, 60), "H": (106, -100), "R": (150, -200), "S": (100, 100)}
    edges = {"e": "A B 1", "f": "B C 2", "g": "C D 1", "h": "C H 1", "k": "D G 1",
             "up": "B F 1", "down": "F D 1", "back": "G R 1", "home": "R A 1", "hr": "H R 1",
             "s": "S B 1"}
    road = 'speed="13.9" allow="passenger bicycle scooter pedestrian" sidewalkWidth="2"'
    (tmp_path / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{n}" x="{x}" y="{y}"/>' for n, (x, y) in nodes.items()) + "</nodes>")
    (tmp_path / "n.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{e}" from="{a}" to="{b}" numLanes="{n}" {road}/>'
        for e, (a, b, n) in ((e, v.split()) for e, v in edges.items())) + "</edges>")
    (tmp_path / "n.con.xml").write_text("<connections>" + "".join(
        f'<connection from="{a}" to="{b}" fromLane="{i}" toLane="{j}"/>'
        for a, b, i, j in (("e", "f", 1, 1), ("e", "up", 1, 1), ("f", "h", 1, 1),
                           ("f", "g", 2, 1), ("s", "f", 1, 2))) + "</connections>")
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml",
                    "-x", "n.con.xml", "-o", "n.net.xml", "--no-warnings"], cwd=tmp_path,
                   check=True, capture_output=True)
    (tmp_path / "n.sumocfg").write_text(
        '<configuration><input><net-file value="n.net.xml"/></input>'
        '<processing><pedestrian.model value="nonInteracting"/>'
        '<time-to-teleport value="-1"/></processing>'
        '<report><no-step-log value="true"/><no-warnings value="true"/></report>'
        '</configuration>')
    return tmp_path / "n.sumocfg"


def ride_e_f_g_k_closing(tmp_path, conn, closed: tuple[str, ...]):
    """One bike ride from hub a on e to hub b on k on :func:`lane_end_net` (planned e f g k);
    once the bike is under way the ``closed`` lanes are closed to bikes. Returns the summary,
    the ledger row, the longest the bike stood and the lanes it was seen on."""
    cfg = lane_end_net(tmp_path)
    hubs = [{"id": "a", "edge": "e", "pos": 20.0, "modes": {"ebike": {"vehicles": 1, "docks": 2}}},
            {"id": "b", "edge": "k", "pos": 80.0, "modes": {"ebike": {"vehicles": 0, "docks": 2}}}]
    biker = dict(BIKES_ONLY, alpha={"walk": 3.0})
    sc = scenario(tmp_path / "run", hubs=hubs, trips=[("t", 0, "e", "k", 10.0, 85.0)],
                  profiles=[biker], sumo={"config": str(cfg), "end_s": 1500})
    stood, lanes = {}, set()

    def close(plugin, conn):
        plugin.check_invariants()
        for vid in set(plugin.rentals) & set(conn.vehicle.getIDList()):
            if not stood:
                for lane in closed:
                    conn.lane.setDisallowed(lane, ["bicycle"])
            stood[vid] = max(stood.get(vid, 0.0), conn.vehicle.getWaitingTime(vid))
            lanes.add(conn.vehicle.getLaneID(vid))

    summary = run(sc, conn=conn, on_step=close).summary
    row = ledger(sc)["t"]
    planned = json.loads(row["planned_legs"])
    assert [leg["edges"] for leg in planned if leg["mode"] == "ebike"] == [["e", "f", "g", "k"]]
    return summary, row, stood["ehub_t_r1"], lanes


@pytest.mark.parametrize("conn", [libsumo, traci], ids=["libsumo", "traci"])
def test_a_rental_standing_at_a_lane_end_that_does_not_lead_on_is_routed_on(tmp_path, conn):
    """On f the bike must change to lane 2, which is closed to bikes once it is under way
    (standing in for the stream that left no gap at Leeson Street): SUMO holds it at the end of
    lane 1 for good. After LANE_END_WAIT_S the plugin routes it on through h, the way its lane
    leads, and not back through f to g; the rider docks at k. On the old code it stood there to
    the end of the run."""
    summary, row, stood, lanes = ride_e_f_g_k_closing(tmp_path, conn, ("f_2",))
    assert summary.rerouted_from_lane_ends == 1 and summary.teleported == 0
    assert row["status"] == "completed" and row["realised_modes"] == "walk ebike walk"
    assert LANE_END_WAIT_S <= stood < LANE_END_WAIT_S + LANE_END_CHECK_S + 1
    assert {"f_1", "h_1"} <= lanes and "g_1" not in lanes


@pytest.mark.parametrize("conn", [libsumo, traci], ids=["libsumo", "traci"])
def test_a_rental_held_at_the_head_of_its_lane_leaves_by_another_link(tmp_path, conn):
    """Once the bike is under way f is closed to bikes (standing in for a minor link that its
    foes never leave a gap at, or a queue that has spilled back over it): SUMO holds the bike
    at the head of e's lane 1 for good. After LANE_HELD_S the plugin routes it out through the
    lane's other link, up, and on by down to k; the rider docks. On the old code it stood there
    to the end of the run."""
    summary, row, stood, lanes = ride_e_f_g_k_closing(tmp_path, conn, ("f_1", "f_2"))
    assert summary.rerouted_from_lane_ends == 1 and summary.teleported == 0
    assert row["status"] == "completed" and row["realised_modes"] == "walk ebike walk"
    assert LANE_HELD_S <= stood < LANE_HELD_S + LANE_END_CHECK_S + 1
    assert {"up_1", "down_1"} <= lanes and not any(lane.startswith("f_") for lane in lanes)


def test_riders_cross_the_street_at_a_hub_to_ride_from_and_dock_on_its_other_edge(tmp_path):
    # A sits at the very end of x10 (j10 -> j20) and B on -y00 (j01 -> j00): the ride west
    # leaves from A's other edge -x10 at 0 and reaches B's other edge y00 after the left turn
    # at j00; the rider crosses at both hubs (at Dublin's db048, at the end of its edge, riders
    # once waited there for good: SUMO walked the crossing the long way round at a crawl)
    net = Network(ROOT / "tests" / "nets" / "grid.net.xml")
    end = float(net.length_m[net.edge_index["x10"]])
    a = {"id": "A", "edge": "x10", "pos": end, "modes": {"ebike": {"vehicles": 1, "docks": 1,
                                                                   "soc": 0.9}}}
    b = {"id": "B", "edge": "-y00", "pos": float(net.length_m[net.edge_index["-y00"]]) - 100,
         "modes": {"ebike": {"vehicles": 0, "docks": 1}}}
    sc = scenario(tmp_path, hubs=[a, b], trips=[("r1", 1, "x10", "y00", end - 30, 150)],
                  profiles=[BIKES_ONLY])
    summary = run(sc, on_step=checked).summary
    row = ledger(sc)["r1"]
    assert summary.completed == 1 and summary.teleported == 0
    planned = json.loads(row["planned_legs"])
    ride = planned[1]
    assert ride["edges"][0] == "-x10" and ride["from_pos_m"] == 0.0
    assert ride["edges"][-1] == "y00" and ride["to_pos_m"] == 100.0
    _, ridden, after = json.loads(row["realised_legs"])
    assert ridden["mode"] == "ebike" and abs(ridden["distance_m"] - ride["distance_m"]) < 1.0
    # crossing takes seconds: the ride leg (crossing, unlock, ride) and the last walk
    # (docking, crossing, walk) take about as long as planned
    pickup, dropoff = net.params[Mode.EBIKE].pickup_s, net.params[Mode.EBIKE].dropoff_s
    assert ridden["end_s"] - ridden["start_s"] < pickup + ride["time_s"] * 1.3 + 10
    assert after["end_s"] - after["start_s"] < dropoff + planned[2]["time_s"] + 15


def test_a_hub_whose_rentals_sumo_cannot_let_out_closes_until_it_does(tmp_path):
    # a car stands 400 s over hub A's point on x00: r1's bike cannot be inserted there, so
    # EXIT_WAIT_S after its unlocking A closes to new rentals (r2, spawned then, walks) and
    # opens again once SUMO has let the bike out
    trips = [("r1", 1, "x00", "x30", 55, 120), ("r2", 200, "x00", "x30", 56, 120)]
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=trips, profiles=[BIKES_ONLY])
    seen = []

    def block(plugin, conn):
        plugin.check_invariants()
        if plugin.now == 1:
            stop_car(conn, "x00", 63.0, 400)
        seen.append((plugin.now, plugin.state.closed(0, Mode.EBIKE)))

    summary = run(sc, on_step=block).summary
    rows = ledger(sc)
    closed = [t for t, c in seen if c]
    assert closed and 1 + 30 + EXIT_WAIT_S < closed[0] <= 200 < closed[-1] < 420
    assert not seen[-1][1]  # open again
    assert rows["r2"]["planned_modes"] == "walk"
    assert rows["r1"]["status"] == "completed" and rows["r1"]["realised_modes"] == \
        "walk ebike walk"
    assert summary.hubs_closed_while_rentals_wait == 1 and summary.completed == 2


@pytest.mark.parametrize(("mode", "street"), [("ebike", "x20"), ("ecar", "x21")])
def test_a_rider_whose_vehicle_stands_in_a_queue_that_does_not_move_gets_off_and_walks(
        tmp_path, mode, street):
    """A car stops 400 s on the one road lane of a street on r1's ride from A to B. The bike
    rider gets off DISMOUNT_S after the bike stood, where it stands, and walks it on the footway
    to B, where it docks with the charge of the metres ridden (the ride's leg ends there, a walk
    with the vehicle follows). A car cannot be walked: its driver waits and drives on. On the
    old code the bike stood behind the car to the end of the stop."""
    spec = {"vehicles": 1, "docks": 1, "soc": 0.9}
    hubs = [{"id": "A", "edge": "x00", "pos": 60, "modes": {mode: spec}},
            {"id": "B", "edge": "x30", "pos": 100, "modes": {mode: {"vehicles": 0, "docks": 1}}}]
    only = {"name": "rider", "share": 1.0, "alpha": {"walk": 3.0},
            "ban": [m for m in ("ebike", "escooter", "ecar") if m != mode]}
    sc = scenario(tmp_path, hubs=hubs, trips=[("r1", 1, "x00", "x30", 55, 120)],
                  profiles=[only])
    stood, seen = [], {}

    def block(plugin, conn):
        plugin.check_invariants()
        seen["plugin"] = plugin
        if plugin.now == 1:
            stop_car(conn, street, 81.0, 400)
        if "ehub_r1_r1" in conn.vehicle.getIDList():
            stood.append((plugin.now, conn.vehicle.getWaitingTime("ehub_r1_r1")))

    summary, row, plugin = run(sc, on_step=block).summary, ledger(sc)["r1"], seen["plugin"]
    assert row["status"] == "completed" and summary.pickups == summary.dropoffs == 1
    legs = json.loads(row["realised_legs"])
    ride = next(leg for leg in json.loads(row["planned_legs"]) if leg["mode"] == mode)
    params = plugin.net.params[Mode(mode)]
    assert street in ride["edges"]
    if mode == "ecar":
        assert summary.got_off_in_standing_queues == 0
        assert row["realised_modes"] == "walk ecar walk"
        assert max(w for _, w in stood) > 2 * DISMOUNT_S
        return
    assert row["realised_modes"] == "walk ebike walk walk"
    assert summary.got_off_in_standing_queues == 1
    _, rode, walked, _ = legs
    assert walked["vehicle"] == rode["vehicle"] == "A/ebike/0" and walked["to_hub"] == "B"
    assert walked["energy_wh"] == 0 and 100 < walked["distance_m"] < 300
    assert 0 < rode["distance_m"] < ride["distance_m"] - 100
    assert plugin.state.soc["A/ebike/0"] == pytest.approx(  # the ledger rounds metres
        0.9 - params.energy_wh(rode["distance_m"]) / params.battery_wh, abs=1e-6)
    # off the road within a check of DISMOUNT_S standing, long before the car leaves at 401
    longest = max(w for _, w in stood)
    assert DISMOUNT_S <= longest < DISMOUNT_S + LANE_END_CHECK_S + 1
    assert rode["end_s"] == stood[-1][0] + 1 < 330
    assert plugin.state.stock(1, Mode.EBIKE) == 1


def test_a_rider_standing_on_a_junction_gets_off_at_the_edge_it_came_from(tmp_path):
    """The bike is held still inside junction j10 (between x00 and x10): after DISMOUNT_S the
    rider gets off, walks from the end of x00 (SUMO places the walk there) to B and docks;
    the walk is as long as planned, so the plugin's look at its end is on time."""
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=[("r1", 1, "x00", "x30", 55, 120)],
                  profiles=[BIKES_ONLY])
    held, roads = {}, []

    def hold(plugin, conn):
        plugin.check_invariants()
        if "ehub_r1_r1" in conn.vehicle.getIDList() and not held \
                and conn.vehicle.getRoadID("ehub_r1_r1").startswith(":"):
            held["at"] = plugin.now
            conn.vehicle.setSpeed("ehub_r1_r1", 0.0)
        if held and "ehub_r1" in conn.person.getIDList():
            roads.append(conn.person.getRoadID("ehub_r1"))

    summary = run(sc, on_step=hold).summary
    row = ledger(sc)["r1"]
    assert row["status"] == "completed" and row["realised_modes"] == "walk ebike walk walk"
    assert summary.got_off_in_standing_queues == 1 and summary.dropoffs == 1
    _, rode, walked, _ = json.loads(row["realised_legs"])
    assert 0 <= rode["end_s"] - held["at"] - DISMOUNT_S <= 2 * LANE_END_CHECK_S
    net = Network(ROOT / "tests" / "nets" / "grid.net.xml")
    walk_s = walked["distance_m"] / net.params[Mode.WALK].speed_mps
    assert walked["distance_m"] > 400 and walked["end_s"] - walked["start_s"] > 0.8 * walk_s
    assert "x00" in roads  # walked back from the edge it came from


def test_riders_who_unlock_while_a_queue_stands_over_the_hub_board_one_at_a_time(tmp_path):
    """A car stands over hub A's point for 100 s while three riders unlock there. A rider
    boards only once SUMO has inserted the bike of the one before it: at most one rider sits on
    a bike SUMO has not inserted, the others wait at the hub unlocking. On the old code all
    three boarded and their bikes waited together: at ten times the Dublin demand 19 bikes
    waited so at db032, behind a bike at the head of its 9 m lane, and SUMO inserted them all
    in the step it left, on top of each other (18 collisions, every one teleported)."""
    hub_a = {"id": "A", "edge": "x00", "pos": 60,
             "modes": {"ebike": {"vehicles": 3, "docks": 3, "soc": 0.9}}}
    hub_b = {"id": "B", "edge": "x30", "pos": 100, "modes": {"ebike": {"vehicles": 0,
                                                                       "docks": 3}}}
    trips = [(f"r{i}", 1 + i, "x00", "x30", 55, 120) for i in range(3)]
    sc = scenario(tmp_path, hubs=[hub_a, hub_b], trips=trips, profiles=[BIKES_ONLY])
    departed, aboard_waiting = {}, []

    def block(plugin, conn):
        plugin.check_invariants()
        if plugin.now == 1:
            stop_car(conn, "x00", 63.0, 100)
        for vid in conn.simulation.getDepartedIDList():
            departed[vid] = plugin.now
        on_net = set(conn.vehicle.getIDList())
        aboard_waiting.append(sum(
            conn.person.getStage(f"ehub_r{i}").type == tc.STAGE_DRIVING
            and f"ehub_r{i}_r1" not in on_net
            for i in range(3) if f"ehub_r{i}" in conn.person.getIDList()))

    summary = run(sc, on_step=block).summary
    rides = sorted(t for v, t in departed.items() if v.startswith("ehub_"))
    assert len(rides) == 3 and rides[0] > 100  # all three unlocked while the car stood there
    assert max(aboard_waiting) == 1 and len(set(rides)) == 3
    assert summary.completed == 3 and summary.dropoffs == 3
    assert summary.teleported == 0

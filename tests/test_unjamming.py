"""Un-jamming in SUMO: lane ends, held lanes, crossing the street at a hub, hubs SUMO cannot let
rentals out of, getting off in standing queues, boarding one at a time."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import libsumo
import pytest
import traci
import traci.constants as tc

from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.policies import Policies
from ehubsim.runner import run

from .conftest import ROOT
from .helpers import (
    BIKES_ONLY,
    HUB_A,
    HUB_B,
    checked,
    ledger,
    scenario,
    stop_car,
)

_P = Policies()  # the defaults the tests' timings are stated in
DISMOUNT_S = _P.dismount_s
EXIT_WAIT_S = _P.exit_wait_s
LANE_END_CHECK_S = _P.lane_end_check_s
LANE_END_WAIT_S = _P.lane_end_wait_s
LANE_HELD_S = _P.lane_held_s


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

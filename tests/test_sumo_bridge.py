"""The SUMO bridge against SUMO itself: what it reads is what SUMO reports."""

from __future__ import annotations

import libsumo
import pytest

from ehubsim.modes import Mode, mode_params
from ehubsim.sumo_bridge import SumoBridge

from .conftest import ROOT

GRID_CFG = ROOT / "tests" / "scenarios" / "grid.sumocfg"


@pytest.fixture
def sumo():
    libsumo.start(["sumo", "-c", str(GRID_CFG), "--seed", "1"])
    yield libsumo
    libsumo.close()


def test_speed_reads_of_occupied_edges_track_every_edge_speed(sumo, grid_net):
    bridge = SumoBridge(sumo, mode_params())
    car = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.allows[Mode.ECAR][i]]
    bridge.watch_edge_speeds(car)
    known = {e: sumo.edge.getLastStepMeanSpeed(e) for e in car}  # all empty: the limits
    for n, (a, b) in enumerate([("x00", "x03"), ("y00", "y30"), ("x10", "x13"),
                                ("-x03", "-x00")]):
        route = sumo.simulation.findRoute(a, b, "DEFAULT_VEHTYPE").edges
        sumo.route.add(f"r{n}", route)
        for k in range(3):
            mode = Mode.ECAR if k else Mode.EBIKE  # a slow bike among the cars
            sumo.vehicle.add(f"v{n}_{k}", f"r{n}", typeID=bridge.vtype[mode], depart="now")
    changed = set()
    for step in range(900):
        sumo.simulationStep()
        if step % 7 == 0:
            update = bridge.edge_speeds()
            changed |= {e for e, v in update.items() if v != known[e]}
            known.update(update)
            assert known == {e: sumo.edge.getLastStepMeanSpeed(e) for e in car}
    assert sumo.vehicle.getIDCount() == 0  # every vehicle left its edges again
    assert len(changed) > 10


def test_the_walking_speed_factor_is_the_one_set(sumo):
    bridge = SumoBridge(sumo, mode_params())
    bridge.add_person("p", "x00", 5.0, 0.87)
    bridge.append_walk("p", ["x00", "x01"], 50.0)
    sumo.simulationStep()
    assert sumo.person.getSpeedFactor("p") == pytest.approx(0.87)
    assert sumo.person.getSpeed("p") == pytest.approx(0.87 * 5 / 3.6, rel=1e-3)


def test_a_rider_who_gets_off_walks_on_from_the_vehicle_without_invalid_depart_pos(capfd):
    """A rider got off on an edge shorter than the ride's last: SUMO built the walk from the
    ride's end and warned "Invalid departPos 292.80 given for person 'p' walking from edge 'ce'"
    (then walked the rider from the vehicle all the same). Now no warning, the same walk."""
    net = ROOT / "tests" / "nets" / "signal.net.xml"
    libsumo.start(["sumo", "-n", str(net), "--seed", "1", "--no-step-log"])
    try:
        bridge = SumoBridge(libsumo, mode_params())
        bridge.add_person("p", "wc", 10.0, 1.0)
        bridge.add_vehicle("bike", Mode.EBIKE, ["wc", "ce", "ef"], 10.0, 290.0)
        bridge.append_ride("p", "ef", "bike")
        bridge.append_wait("p", "docking")
        for _ in range(400):
            libsumo.simulationStep()
            if libsumo.vehicle.getRoadID("bike") == "ce" and \
                    libsumo.vehicle.getLanePosition("bike") > 60:
                break
        at = libsumo.vehicle.getLanePosition("bike")
        walk, wait = bridge.dismount("p", "bike", ["ce", "ef"], 100.0, "docking on foot")
        libsumo.simulationStep()
        assert bridge.is_current("p", walk) and libsumo.person.getRoadID("p") == "ce"
        assert abs(libsumo.person.getLanePosition("p") - at) < 10  # walks on from the bike
        for _ in range(600):
            libsumo.simulationStep()
            if bridge.is_current("p", wait):
                break
        assert bridge.is_current("p", wait) and libsumo.person.getRoadID("p") == "ef"
    finally:
        libsumo.close()
    err = capfd.readouterr().err
    assert "Invalid departPos" not in err, err

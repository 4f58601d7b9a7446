"""Planned legs are routes SUMO accepts: ride legs are driven, walk legs walked, to the end, and
a ride's planned length is the length SUMO drives (junctions included)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from ehubsim.journey import Place
from ehubsim.modes import Mode
from ehubsim.preferences import Preferences

from .conftest import NETS, build
from .helpers import random_layout

libsumo = pytest.importorskip("libsumo")


def journeys(net, seeds):
    out = []
    walk_edges = [e for i, e in enumerate(net.edge_ids) if net.main_component[Mode.WALK][i]]
    for seed in seeds:
        rng = np.random.default_rng(seed)
        _, _, router = build(net, random_layout(net, rng, 5))
        for _ in range(8):
            o_e, d_e = rng.choice(walk_edges, 2, replace=False)
            j = router.route(Place(str(o_e), 1.0), Place(str(d_e), 2.0),
                             Preferences({Mode.WALK: 4.0}))
            out.append(j)
    return out


def test_sumo_drives_every_ride_leg_and_walks_every_walk_leg(grid_net, tmp_path):
    legs = [leg for j in journeys(grid_net, range(6)) for leg in j.legs]
    rides = [leg for leg in legs if leg.mode.is_vehicle]
    assert len({leg.mode for leg in rides}) == 3, "want rides of every vehicle mode"
    log = tmp_path / "sumo.log"  # a walk over edges that do not touch only warns there
    libsumo.start(["sumo", "-n", str(NETS / "grid.net.xml"), "--no-step-log", "true",
                   "--begin", "0", "--ignore-route-errors", "false",
                   "--pedestrian.model", "nonInteracting", "--log", str(log),
                   "--tripinfo-output", str(tmp_path / "tripinfo.xml")])
    try:
        for mode in (Mode.EBIKE, Mode.ESCOOTER, Mode.ECAR):
            libsumo.vehicletype.copy("DEFAULT_VEHTYPE", f"t_{mode}")
            libsumo.vehicletype.setVehicleClass(f"t_{mode}", grid_net.params[mode].vclass)
        for n, leg in enumerate(rides):
            libsumo.route.add(f"r{n}", list(leg.edges))
            libsumo.vehicle.add(f"v{n}", f"r{n}", typeID=f"t_{leg.mode}", depart="now",
                                departPos=str(leg.from_pos_m), arrivalPos=str(leg.to_pos_m))
        walks = [leg for leg in legs if leg.mode is Mode.WALK]
        for n, leg in enumerate(walks):
            libsumo.person.add(f"p{n}", leg.edges[0], leg.from_pos_m)
            libsumo.person.appendWalkingStage(f"p{n}", list(leg.edges), leg.to_pos_m)
        arrived, teleported = set(), 0
        for _ in range(20000):
            libsumo.simulationStep()
            arrived.update(libsumo.simulation.getArrivedIDList())
            teleported += libsumo.simulation.getStartingTeleportNumber()
            if libsumo.simulation.getMinExpectedNumber() == 0:
                break
        assert libsumo.simulation.getMinExpectedNumber() == 0
        assert arrived == {f"v{n}" for n in range(len(rides))}
        assert teleported == 0
        assert libsumo.person.getIDCount() == 0
    finally:
        libsumo.close()
    root = ET.parse(tmp_path / "tripinfo.xml").getroot()
    driven = {t.get("id"): float(t.get("routeLength")) for t in root.iter("tripinfo")}
    for n, leg in enumerate(rides):
        assert driven[f"v{n}"] == pytest.approx(leg.distance_m, abs=0.01), leg
    # SUMO's own record of each walk: the edges walked end to end, at the planned length
    walked = {p.get("id"): p.find("walk") for p in root.iter("personinfo")}
    assert set(walked) == {f"p{n}" for n in range(len(walks))}
    for n, leg in enumerate(walks):
        assert float(walked[f"p{n}"].get("routeLength")) == pytest.approx(
            leg.distance_m, abs=0.01), leg
        assert float(walked[f"p{n}"].get("arrivalPos")) == pytest.approx(leg.to_pos_m, abs=0.01)
    assert "disconnect" not in log.read_text()

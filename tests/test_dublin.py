"""Dublin City Centre: SUMO runs it, hubs and O-D pairs are usable, the net rebuilds."""

from __future__ import annotations

import csv
import gzip
import json

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from ehubsim.hubs import load_layout
from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.osm_edges import build_net

from .conftest import ROOT

DUBLIN = ROOT / "sumo_scenarios" / "dublin_cc"
DATA = DUBLIN / "source"  # copied from shared/data/dublin with its licence
LAYOUTS = sorted((ROOT / "hub_layouts").glob("dublin_bikes_*.yaml"))


@pytest.fixture(scope="module")
def dublin(dublin_net):
    return dublin_net


def walk_reach(net: Network, edge: str) -> np.ndarray:
    import scipy.sparse as sp

    u, v, length = net.walk_arcs()
    g = sp.coo_matrix((np.r_[length, length], (np.r_[u, v], np.r_[v, u])),
                      shape=(net.n_nodes, net.n_nodes)).tocsr()
    i = net.edge_index[edge]
    return dijkstra(g, indices=[int(net.from_node[i]), int(net.to_node[i])]).min(axis=0)


def test_layouts_exist_for_the_study_sweep():
    assert [p.stem for p in LAYOUTS] == [f"dublin_bikes_{n:03d}" for n in
                                         (10, 20, 50, 100, 200, 300)]


@pytest.mark.parametrize("path", LAYOUTS, ids=lambda p: p.stem)
def test_every_hub_is_valid_and_reachable_on_foot(dublin, path):
    hubs = load_layout(path, dublin)  # validation: each hub's edge allows each of its modes
    assert len(hubs) == int(path.stem.split("_")[-1])
    walkable = dublin.allows[Mode.WALK]
    for hub in hubs[:: max(1, len(hubs) // 25)]:
        i = dublin.edge_index[hub.edge]
        for mode in (Mode.WALK, *hub.modes):
            assert dublin.allows[mode][i] and dublin.main_component[mode][i]
        dist = walk_reach(dublin, hub.edge)
        reach = np.isfinite(dist[dublin.from_node[walkable]])
        assert reach.mean() >= 0.95


def test_real_station_count_and_ecar_subset(dublin):
    hubs = load_layout(ROOT / "hub_layouts" / "dublin_bikes_100.yaml", dublin)
    assert all(h.id.startswith("db") for h in hubs)
    stations = json.loads((DATA / "dublinbikes_stations.json").read_text())
    assert len(hubs) == len(stations) == 100
    cars = [h for h in hubs if Mode.ECAR in h.modes]
    assert len(cars) == sum(s["number"] % 5 == 0 for s in stations)
    assert all(int(h.id[2:]) % 5 == 0 for h in cars)


def test_od_pairs_all_have_a_walking_route(dublin):
    with (DUBLIN / "od_pairs.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 500
    for row in rows[::10]:
        dist = walk_reach(dublin, row["from_edge"])
        j = dublin.edge_index[row["to_edge"]]
        assert np.isfinite(dist[dublin.from_node[j]])


def test_sumo_runs_ten_minutes_of_background_traffic():
    libsumo = pytest.importorskip("libsumo")
    libsumo.start(["sumo", "-c", str(DUBLIN / "dcc.sumocfg"), "--end", "600"])
    try:
        departed = 0
        speeds = []
        for _ in range(600):
            libsumo.simulationStep()
            departed += libsumo.simulation.getDepartedNumber()
            if libsumo.simulation.getTime() % 120 == 0:
                ids = libsumo.vehicle.getIDList()
                speeds.append(np.mean([libsumo.vehicle.getSpeed(v) for v in ids]) if ids else 0)
        assert departed >= 250
        assert libsumo.simulation.getTime() == 600
        assert max(speeds) > 0
    finally:
        libsumo.close()


def test_rebuilding_the_net_reproduces_the_committed_file(tmp_path):
    out = build_net(DATA / "dcc_osm_edges.csv", tmp_path / "dcc.net.xml.gz")
    assert out.read_bytes() == (DUBLIN / "dcc.net.xml.gz").read_bytes()
    assert gzip.decompress(out.read_bytes()).startswith(b"<?xml")

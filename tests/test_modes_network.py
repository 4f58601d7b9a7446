"""Mode defaults against the measured data; network speeds; O-D files."""

from __future__ import annotations

import csv
import statistics
import subprocess
from pathlib import Path

import numpy as np
import pytest

import ehubsim
from ehubsim.demand import read_od
from ehubsim.errors import InputError, ODError
from ehubsim.modes import DEFAULT_PARAMS, VEHICLE_MODES, Mode, mode_params

DATA = Path(ehubsim.__file__).parent / "data" / "emobility"


def column(name, field):
    with (DATA / name).open(newline="") as fh:
        return [float(r[field]) for r in csv.DictReader(fh) if (r.get(field) or "").strip()]


def test_ebike_and_escooter_defaults_are_the_measured_medians():
    bike_whkm = column("ebike_trip_summary.csv", "Wh/km")
    bike_kmh = column("ebike_trip_summary.csv", "Avg Speed(Km/h)")
    scoot_whkm = column("escooter_trip_summary.csv", "wh/km")
    scoot_mps = column("escooter_trip_summary.csv", "average_speed (m/s)")
    assert DEFAULT_PARAMS[Mode.EBIKE].energy_wh_per_km == pytest.approx(
        statistics.median(bike_whkm), abs=0.01)
    assert DEFAULT_PARAMS[Mode.EBIKE].speed_mps == pytest.approx(
        statistics.median(bike_kmh) / 3.6, abs=0.01)
    assert DEFAULT_PARAMS[Mode.ESCOOTER].energy_wh_per_km == pytest.approx(
        statistics.median(scoot_whkm), abs=0.01)
    assert DEFAULT_PARAMS[Mode.ESCOOTER].speed_mps == pytest.approx(
        statistics.median(scoot_mps), abs=0.01)
    assert min(scoot_mps) <= DEFAULT_PARAMS[Mode.ESCOOTER].speed_mps <= 20 / 3.6


def test_mode_overrides_are_validated():
    p = mode_params({"escooter": {"vclass": "bicycle", "speed_mps": 5}})
    assert p[Mode.ESCOOTER].vclass == "bicycle" and p[Mode.ESCOOTER].speed_mps == 5.0
    with pytest.raises(InputError, match=r"modes\.ebike\.wheels"):
        mode_params({"ebike": {"wheels": 2}})
    with pytest.raises(InputError, match=r"modes\.ebike\.speed_mps"):
        mode_params({"ebike": {"speed_mps": -1}})


def test_live_speeds_by_mapping_and_array(grid_net):
    before = {m: grid_net.edge_time_s(m).copy() for m in VEHICLE_MODES}
    version = grid_net.speed_version
    try:
        grid_net.update_speeds({"x00": 2.0, "unknown": 5.0, "x10": float("nan"), "x01": 99.0})
        i, j, f = (grid_net.edge_index[e] for e in ("x00", "x10", "x01"))
        for mode in VEHICLE_MODES:  # a reading caps each mode's free-flow speed
            after = grid_net.edge_time_s(mode)
            free = min(grid_net.lane_speed_mps[mode][i], grid_net.params[mode].speed_mps)
            assert after[i] == pytest.approx(grid_net.length_m[i] / min(free, 2.0))
            assert after[j] == before[mode][j] and after[f] == before[mode][f]
            graph = grid_net.ride_graph(mode)
            via_s = grid_net.via(mode)[1]  # junction crossings: not live
            assert np.allclose(graph.data, after[graph.indices] + via_s)
        grid_net.update_speeds(np.zeros(grid_net.n_edges))  # jammed: floor, not closed
        for mode in VEHICLE_MODES:
            assert np.isfinite(grid_net.edge_time_s(mode)[grid_net.allows[mode]]).all()
        assert grid_net.speed_version == version + 2
        with pytest.raises(ValueError, match="shape"):
            grid_net.update_speeds([1.0, 2.0])
        grid_net.reset_speeds()
        for mode in VEHICLE_MODES:
            assert np.array_equal(grid_net.edge_time_s(mode), before[mode])
            assert np.array_equal(grid_net.ride_graph(mode).data, grid_net.arc_times(mode))
    finally:
        grid_net.reset_speeds()


def test_the_topology_is_read_only_and_the_live_speeds_a_versioned_object_of_their_own(
        grid_net):
    with pytest.raises(ValueError, match="read-only"):
        grid_net.length_m[0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        grid_net.allows[Mode.EBIKE][0] = False
    with pytest.raises(ValueError, match="read-only"):
        grid_net.speeds.values[0] = 1.0  # the speeds change only through set()
    old = grid_net.ride_graph(Mode.EBIKE)
    old_data = old.data.copy()
    try:
        version = grid_net.speeds.version
        grid_net.update_speeds({"x00": 1.0})
        assert grid_net.speeds.version == grid_net.speed_version == version + 1
        new = grid_net.ride_graph(Mode.EBIKE)
        assert new is not old and np.array_equal(old.data, old_data)  # a table's graph stays
        assert not np.array_equal(new.data, old_data)
        assert grid_net.ride_graph(Mode.EBIKE) is new  # one graph a version
    finally:
        grid_net.reset_speeds()


def test_od_lonlat_rows_snap_and_bad_files_fail(tmp_path, grid_net, range_net):
    geo = tmp_path / "geo.csv"
    geo.write_text("id,from_lon,from_lat,to_lon,to_lat\n"
                   "a,-6.2695,53.3405,-6.2620,53.34563\nb,-6.27,999,-6.26,53.34\n"
                   "c,-6.2695,53.3405,-6.2620,53.3460\n")
    pairs = read_od(geo, grid_net)
    assert pairs[0].valid and grid_net.allows[Mode.WALK][grid_net.edge_index[pairs[0].origin.edge]]
    assert not pairs[1].valid and "out of range" in pairs[1].reason
    # c's destination lies 61 m from the grid: beyond the 50 m snap limit, as for hubs
    assert not pairs[2].valid and "61 m from the nearest walkable edge" in pairs[2].reason
    assert read_od(geo, grid_net, snap_limit_m=70)[2].valid
    with pytest.raises(ODError, match="projection"):
        read_od(geo, range_net)
    bad = tmp_path / "bad.csv"
    bad.write_text("id,origin,destination\n1,a,b\n")
    with pytest.raises(ODError, match="header") as err:
        read_od(bad, grid_net)
    assert err.value.file == str(bad)
    island = tmp_path / "island.csv"
    island.write_text("id,from_edge,to_edge,from_pos\n1,e0,z,\n2,e0,e2,9999\n")
    rows = read_od(island, range_net)
    assert "not connected" in rows[0].reason and "beyond" in rows[1].reason


def test_a_connection_closed_to_cars_is_no_car_arc_as_in_sumo(tmp_path):
    """netconvert writes a connection's own permissions (Dublin built with --junctions.join
    has turns for bikes only): the car graph must leave such a connection out, as SUMO's
    router does, or SUMO refuses the car's route."""
    import libsumo
    import sumolib

    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="100" y="0"/>'
        '<node id="C" x="200" y="0"/></nodes>')
    road = 'numLanes="1" speed="13.9" allow="passenger bicycle scooter" sidewalkWidth="2"'
    (tmp_path / "n.edg.xml").write_text(
        f'<edges><edge id="a" from="A" to="B" {road}/><edge id="b" from="B" to="C" {road}/>'
        '</edges>')
    (tmp_path / "n.con.xml").write_text(
        '<connections><connection from="a" to="b" fromLane="1" toLane="1" '
        'allow="bicycle scooter"/></connections>')
    out = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml",
                    "-x", "n.con.xml", "-o", out.name, "--no-warnings"], cwd=tmp_path,
                   check=True, capture_output=True)
    net = ehubsim.Network(out)
    a, b = net.edge_index["a"], net.edge_index["b"]
    assert net.ride_graph(Mode.EBIKE)[a, b] > 0 and net.ride_graph(Mode.ESCOOTER)[a, b] > 0
    assert net.ride_graph(Mode.ECAR)[a, b] == 0
    libsumo.start([sumolib.checkBinary("sumo"), "-n", str(out), "--no-step-log"])
    try:
        assert list(libsumo.simulation.findRoute("a", "b", vType="DEFAULT_BIKETYPE").edges) \
            == ["a", "b"]
        assert not libsumo.simulation.findRoute("a", "b", vType="DEFAULT_VEHTYPE").edges
    finally:
        libsumo.close()

"""The closed loop in real SUMO: one record per traveller, stock balanced, the committed ledger,
libsumo and traci alike, the mesoscopic model."""

from __future__ import annotations

import json
from pathlib import Path

import libsumo
import numpy as np
import pytest
import traci

from ehubsim.loop import EhubPlugin
from ehubsim.policies import Policies
from ehubsim.runner import run
from ehubsim.summary import Share

from .helpers import (
    BIKES_ONLY,
    HUB_A,
    HUB_B,
    HUB_C,
    SCEN,
    TWO_RIDERS,
    checked,
    dublin_scenario,
    expected_ids,
    ledger,
    scenario,
)

EXPECTED = SCEN / "expected"
_P = Policies()  # the defaults the tests' timings are stated in
SPEED_LAG_S = _P.speed_lag_s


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

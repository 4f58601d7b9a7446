"""The closed loop at the hubs: stock-outs and patience, holds, full docks, departures apart, re-
routing, low charge, vehicles lost."""

from __future__ import annotations

import itertools
import json

from ehubsim.policies import Policies
from ehubsim.runner import run

from .helpers import (
    BIKES_ONLY,
    HUB_A,
    HUB_B,
    HUB_C,
    TWO_RIDERS,
    checked,
    ledger,
    scenario,
)

_P = Policies()  # the defaults the tests' timings are stated in
HUB_DEPARTURE_GAP_S = _P.hub_departure_gap_s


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


def test_a_rider_under_way_costs_no_look_until_its_vehicle_arrives(tmp_path, monkeypatch):
    """A ride is ended by its vehicle's arrival (or its removal, above): the plugin asks SUMO
    nothing about the rider while its vehicle is on the network and under way (it asked every
    30 s; at city scale those looks were most of the loop's calls into SUMO)."""
    from ehubsim import sumo_bridge as bridge

    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=TWO_RIDERS[:1], profiles=[BIKES_ONLY])
    looks: list[float] = []
    real = bridge.SumoBridge.remaining_stages

    def counted(self, pid):
        looks.append(self.time())
        return real(self, pid)

    monkeypatch.setattr(bridge.SumoBridge, "remaining_stages", counted)
    under_way: list[float] = []  # steps after which the rental was on the network, not arrived

    def watch(plugin, conn):
        checked(plugin, conn)
        on_net = set(conn.vehicle.getIDList())
        if any(sid in on_net and not tr.ride.arrived for sid, tr in plugin.rentals.items()):
            under_way.append(conn.simulation.getTime())

    summary = run(sc, on_step=watch).summary
    assert summary.completed == 1 and ledger(sc)["r1"]["realised_modes"] == "walk ebike walk"
    riding = set(under_way)
    assert len(riding) > 60  # a ride of minutes: the old look every 30 s fell inside it
    assert [t for t in looks if t in riding and t - 1 in riding] == []

"""Shared docks: one row of docks several modes of a hub use; GBFS capacities read as operators
publish them (no dock counted twice); the router, the MILP, the heuristics and the closed loop
count shared docks alike; a run's feed imports back with the same docks and stock."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from ehubsim.cli import main
from ehubsim.errors import LayoutError
from ehubsim.gbfs import import_feed
from ehubsim.hubs import HubState, load_layout, parse_hubs
from ehubsim.journey import Place
from ehubsim.modes import Mode
from ehubsim.preferences import Preferences
from ehubsim.runner import run

from .conftest import ROOT, build
from .helpers import (
    BIKES_ONLY,
    HUB_A,
    HUB_C,
    TWO_RIDERS,
    checked,
    cross_check,
    ledger,
    random_layout,
    scenario,
)

FEED = ROOT / "tests" / "data" / "gbfs" / "v3.0"
E, S, C = Mode.EBIKE, Mode.ESCOOTER, Mode.ECAR


def free_docks_by_hand(entry: dict, mode: str) -> int:
    """A mode's free docks from the layout entry alone: its own free docks, and the shared
    docks not taken by the group's vehicles beyond their own docks."""
    spec = entry["modes"][mode]
    own = spec["docks"] - spec["vehicles"]
    g = entry.get("shared_docks")
    if not g or mode not in g["modes"]:
        return own
    over = sum(max(0, entry["modes"][m]["vehicles"] - entry["modes"][m]["docks"])
               for m in g["modes"])
    return max(own, 0) + g["docks"] - over


# ------------------------------------------------------------------------------ the model
def test_a_drop_off_needs_an_own_or_a_shared_dock(grid_net):
    hub = {"id": "h", "edge": "x20", "pos": 50,
           "modes": {"ebike": {"vehicles": 1, "docks": 1}, "escooter": {"vehicles": 2,
                                                                       "docks": 0}},
           "shared_docks": {"modes": ["ebike", "escooter"], "docks": 3}}
    state = HubState(parse_hubs([hub], grid_net), grid_net.params)
    # escooters fill 2 of the 3 shared docks; ebike's own dock is taken
    assert (state.free(0, E), state.free(0, S)) == (1, 1)
    assert (state.capacity(0, E), state.capacity(0, S)) == (4, 3)
    state.dock(0, S, "x/escooter/9", 0.5)  # the shared row is full now
    assert state.free(0, E) == 0 and not state.can_dock(0, E)  # though ebike's count allows
    assert state.free_docks[E][0] == 0 and state.free_docks[S][0] == 0
    with pytest.raises(RuntimeError, match="no free dock"):
        state.dock(0, E, "x/ebike/9", 0.5)
    changed = state.watch()
    state.take(0, S)  # an escooter leaves: the ebike may dock again
    assert state.free(0, E) == 1 and 0 in changed[E]  # the router sees the change
    assert state.hold_dock(0, E) and state.free(0, S) == 0  # a held dock counts as taken


@pytest.mark.parametrize(("spoil", "field"), [
    ({"modes": ["ebike"], "docks": 3}, "shared_docks.modes"),
    ({"modes": ["ebike", "ecar"], "docks": 3}, "shared_docks.modes"),
    ({"modes": ["ebike", "escooter"], "docks": -1}, "shared_docks.docks"),
    ({"modes": ["ebike", "escooter"]}, "shared_docks"),
    ([{"modes": ["ebike", "escooter"], "docks": 1}, {"modes": ["escooter", "ebike"],
                                                     "docks": 1}], "shared_docks[1].modes"),
    ({"modes": ["ebike", "escooter"], "docks": 1}, "shared_docks.docks"),  # 3 + 2 over 2 own
])
def test_bad_shared_docks_name_the_field(grid_net, spoil, field):
    hub = {"id": "h", "edge": "x20", "modes": {"ebike": {"vehicles": 3, "docks": 2},
                                                 "escooter": {"vehicles": 2, "docks": 1}},
           "shared_docks": spoil}
    with pytest.raises(LayoutError) as err:
        parse_hubs([hub], grid_net, file="l.yaml")
    assert field in str(err.value.field)


def shared_layout(net, rng, k):
    """A random layout (test_router's) where some hubs share docks between two modes, the
    shared rows often full or nearly so."""
    layout = random_layout(net, rng, k)
    for entry in layout:
        modes = [m for m in ("ebike", "escooter", "ecar") if m in entry["modes"]]
        if len(modes) >= 2 and rng.random() < 0.7:
            pair = sorted(rng.choice(modes, 2, replace=False).tolist())
            for m in pair:
                spec = entry["modes"][m]
                spec["docks"] = int(rng.integers(0, 2))
            over = sum(max(0, entry["modes"][m]["vehicles"] - entry["modes"][m]["docks"])
                       for m in pair)
            entry["shared_docks"] = {"modes": pair, "docks": over + int(rng.integers(0, 2))}
    return layout


@pytest.mark.parametrize("seed", range(12))
def test_exact_equals_the_milp_and_the_heuristics_never_beat_it_with_shared_docks(
        grid_net, grid_oracle, seed):
    rng = np.random.default_rng(700 + seed)
    layout = shared_layout(grid_net, rng, int(rng.integers(2, 7)))
    hubs, state, exact = build(grid_net, layout)
    for i, entry in enumerate(layout):  # the model's free docks, against the layout by hand
        for m in entry["modes"]:
            assert state.free_docks[Mode(m)][i] == free_docks_by_hand(entry, m)
    walk = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.main_component[Mode.WALK][i]]
    for _ in range(5):
        o, d = (Place(str(e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[e]])))
                for e in rng.choice(walk, 2))
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 2.0, 4.0]))},
                            max_transitions=int(rng.choice([2, 3, 4])))
        cross_check(grid_net, hubs, state, exact, o, d, prefs, grid_oracle)


def test_no_route_ends_at_a_hub_whose_shared_row_is_full(grid_net):
    """Every mode offers a dock on its own count, but the shared row is full: no ride ends
    there."""
    full = {"id": "full", "edge": "x30", "pos": 100,
            "modes": {"ebike": {"vehicles": 0, "docks": 0},
                      "escooter": {"vehicles": 2, "docks": 0}},
            "shared_docks": {"modes": ["ebike", "escooter"], "docks": 2}}
    start = {"id": "start", "edge": "x00", "pos": 60,
             "modes": {"ebike": {"vehicles": 2, "docks": 2}}}
    _, _, router = build(grid_net, [start, full])
    j = router.route(Place("x00", 55), Place("x30", 120), Preferences({Mode.WALK: 4.0}))
    assert all(leg.to_hub != "full" for leg in j.legs)
    full["shared_docks"]["docks"] = 3  # one shared dock free: now the ride ends there
    _, _, router = build(grid_net, [start, full])
    j = router.route(Place("x00", 55), Place("x30", 120), Preferences({Mode.WALK: 4.0}))
    assert any(leg.to_hub == "full" and leg.mode is Mode.EBIKE for leg in j.legs)


# ------------------------------------------------------------------------ the closed loop
HUB_B_SHARED = {"id": "B", "edge": "x30", "pos": 100,
                "modes": {"ebike": {"vehicles": 0, "docks": 0},
                          "escooter": {"vehicles": 1, "docks": 0, "soc": 0.9}},
                "shared_docks": {"modes": ["ebike", "escooter"], "docks": 2}}


def test_a_closed_loop_drop_off_is_refused_when_the_shared_row_is_full(tmp_path):
    """Two riders plan to B, which has one free shared dock (an escooter takes the other):
    the first docks, the second finds the row full and goes on to C, though counted per mode
    (ebike 0 of 2 docks) B would have taken it."""
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B_SHARED, HUB_C], trips=TWO_RIDERS,
                  profiles=[BIKES_ONLY])
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert summary.completed == 2 and summary.full_dock_events == 1
    late = max(rows.values(), key=lambda r: float(r["end_s"]))
    assert late["realised_modes"] == "walk ebike ebike walk" and int(late["replans"]) >= 1
    ends = [[g["to_hub"] for g in json.loads(r["realised_legs"]) if g["mode"] == "ebike"][-1]
            for r in rows.values()]
    assert sorted(ends) == ["B", "C"]  # where each e-bike was docked at last


# ----------------------------------------------------------------------------- GBFS in/out
def _feed(tmp: Path, stations: list[dict], status: list[dict] | None = None) -> Path:
    """The v3.0 example feed with its types (an e-bike, an e-scooter, an e-car) and the given
    stations."""
    feed = Path(shutil.copytree(FEED, tmp / "feed"))
    stamp = {"last_updated": "2026-12-15T08:00:00Z", "ttl": 60, "version": "3.0"}
    types = [{"vehicle_type_id": t, "form_factor": f, "propulsion_type": p,
              "name": [{"text": t, "language": "en"}]}
             for t, f, p in (("eb", "bicycle", "electric_assist"),
                             ("es", "scooter_standing", "electric"), ("ec", "car", "electric"))]
    for name, data in (("vehicle_types", {"vehicle_types": types}),
                       ("station_information", {"stations": stations}),
                       ("station_status", {"stations": status or []})):
        (feed / f"{name}.json").write_text(json.dumps({**stamp, "data": data}))
    (feed / "vehicle_status.json").unlink()
    return feed


def _station(lon, lat, **fields) -> dict:
    return {"station_id": "s1", "name": [{"text": "One", "language": "en"}], "lat": lat,
            "lon": lon, **fields}


def _on_grid(grid_net) -> tuple[float, float]:
    x, y = grid_net.point_xy(grid_net.edge_index["x20"], 100)
    return grid_net.xy_to_lonlat(x, y)


@pytest.mark.parametrize("field", ["vehicle_types_capacity", "vehicle_docks_capacity"])
def test_per_type_capacities_import_exactly(tmp_path, grid_net, field):
    lon, lat = _on_grid(grid_net)
    caps = [{"vehicle_type_ids": ["eb"], "count": 7}, {"vehicle_type_ids": ["es"], "count": 8},
            {"vehicle_type_ids": ["ec"], "count": 1}]
    feed = _feed(tmp_path, [_station(lon, lat, capacity=16, **{field: caps})])
    imported = import_feed(feed, grid_net)
    (hub,) = imported.hubs
    assert {m: s["docks"] for m, s in hub["modes"].items()} == {"ebike": 7, "escooter": 8,
                                                                 "ecar": 1}
    assert "shared_docks" not in hub  # 16 docks in all, as the station has


def test_a_capacity_and_two_types_give_shared_docks(tmp_path, grid_net):
    lon, lat = _on_grid(grid_net)
    status = [{"station_id": "s1", "num_vehicles_available": 5, "is_installed": True,
               "is_renting": True, "is_returning": True,
               "last_reported": "2026-12-15T08:00:00Z",
               "vehicle_types_available": [{"vehicle_type_id": "eb", "count": 3},
                                           {"vehicle_type_id": "es", "count": 2}]}]
    feed = _feed(tmp_path, [_station(lon, lat, capacity=16)], status)
    out = tmp_path / "l.yaml"
    assert main(["gbfs-import", str(feed), "--net", str(grid_net.path), "-o", str(out)]) == 0
    (hub,) = load_layout(out, grid_net)
    assert hub.total_docks == 16 and hub.shared[0].docks == 16
    assert set(hub.shared[0].modes) == {E, S}
    assert {m: s.docks for m, s in hub.modes.items()} == {E: 0, S: 0}
    assert {m: s.vehicles for m, s in hub.modes.items()} == {E: 3, S: 2}


@pytest.mark.parametrize(("sets", "total", "own", "shared"), [
    ([({E}, 10), ({S}, 10), ({C}, 4)], 16, {E: 6, S: 6, C: 0}, [({E, S, C}, 4)]),
    ([({E}, 16), ({S}, 16)], 16, {E: 0, S: 0}, [({E, S}, 16)]),
    ([({E, S}, 12), ({E}, 4)], 10, {E: 4, S: 0}, [({E, S}, 6)]),
    ([({E}, 5)], 3, {E: 3}, []),
])
def test_no_station_gets_more_docks_than_it_has(sets, total, own, shared):
    """Per-type counts that add up to more than the station's capacity share docks, and no
    mode may use more than its count."""
    from ehubsim.gbfs import station_docks

    got_own, got_shared = station_docks(sorted(own, key=lambda m: m.value),
                                        [(frozenset(m), c) for m, c in sets], total, {})
    assert got_own == own and [(set(m), d) for m, d in got_shared] == shared
    assert sum(got_own.values()) + sum(d for _, d in got_shared) <= total
    if all(len(ms) == 1 for ms, _ in sets):  # per-type counts: no mode may use more
        for m, c in ((m, c) for ms, c in sets for m in ms):
            assert got_own[m] + sum(d for g, d in got_shared if m in g) <= c


def test_a_runs_feed_imports_back_with_the_same_docks_and_stock(tmp_path, grid_net):
    hubs = [HUB_A, HUB_B_SHARED, {**HUB_C, "modes": {"ebike": {"vehicles": 1, "docks": 1},
                                                     "escooter": {"vehicles": 0, "docks": 2}},
                                  "shared_docks": {"modes": ["ebike", "escooter"],
                                                   "docks": 2}}]
    sc = scenario(tmp_path, hubs=hubs, trips=TWO_RIDERS[:1], profiles=[BIKES_ONLY],
                  policies={"gbfs_interval_s": 60})
    res = run(sc)
    assert res.summary.completed == 1
    imported = import_feed(sc.output / "gbfs" / "gbfs.json", grid_net)
    back = {h["id"]: h for h in imported.hubs}
    series = {}
    for r in (sc.output / "hub_series.csv").read_text().splitlines()[1:]:
        _, hub, mode, stock = r.split(",")[:4]
        series[(hub, mode)] = int(stock)  # the last row: the state the feed last showed
    for h in hubs:
        got = back[h["id"]]
        assert {m: s["docks"] for m, s in got["modes"].items()} == \
            {m: s["docks"] for m, s in h["modes"].items()}
        assert got.get("shared_docks") == h.get("shared_docks")
        for m, s in got["modes"].items():
            assert s["vehicles"] == series[(h["id"], m)]
    b = back["B"]  # the rider's e-bike went to B's shared row
    assert b["modes"]["ebike"]["vehicles"] == 1 and b["shared_docks"]["docks"] == 2
    assert math.isclose(sum(s["docks"] for s in b["modes"].values())
                        + b["shared_docks"]["docks"], 2)


def test_a_layout_with_shared_docks_round_trips_through_place_files(tmp_path, grid_net):
    from ehubsim.placement.files import write_layout

    hubs = parse_hubs([HUB_B_SHARED], grid_net)
    write_layout(tmp_path / "l.yaml", hubs, grid_net, "test")
    again = load_layout(tmp_path / "l.yaml", grid_net)
    assert again[0].shared == hubs[0].shared and again[0].total_docks == 2
    doc = yaml.safe_load((tmp_path / "l.yaml").read_text())
    assert doc["hubs"][0]["shared_docks"] == {"modes": ["ebike", "escooter"], "docks": 2}


def test_fleet_sizing_and_fleet_scale_never_overfill_a_shared_row(grid_net, tmp_path):
    from ehubsim.placement.fleet import rebalance, spread
    from ehubsim.study.evaluate import layout_doc

    shared = {"id": "s", "edge": "x20", "pos": 50,
              "modes": {"ebike": {"vehicles": 0, "docks": 1},
                        "escooter": {"vehicles": 0, "docks": 1}},
              "shared_docks": {"modes": ["ebike", "escooter"], "docks": 3}}
    plain = {"id": "p", "edge": "x31", "pos": 50,
             "modes": {"ebike": {"vehicles": 0, "docks": 2}, "escooter": {"vehicles": 0,
                                                                         "docks": 2}}}
    hubs = parse_hubs([shared, plain], grid_net)
    sized = spread(hubs, {E: 4, S: 4})  # 8 vehicles in 9 usable docks
    assert sum(h.modes[m].vehicles for h in sized for m in (E, S)) == 8
    assert all(h.room(m) >= 0 for h in sized for m in h.modes)
    HubState(sized, grid_net.params)  # a valid state: nothing overfilled
    moved, _ = rebalance(sized, {("s", "ebike"): (5, 3.0)}, {("p", "ebike"): 2}, 1.0)
    assert all(h.room(m) >= 0 for h in moved for m in h.modes)
    (tmp_path / "l.yaml").write_text(yaml.safe_dump({"hubs": [
        {**shared, "modes": {"ebike": {"vehicles": 2, "docks": 1},
                             "escooter": {"vehicles": 2, "docks": 1}}}]}))
    doc = layout_doc(tmp_path / "l.yaml", {"fleet_scale": 3.0}, grid_net)
    parse_hubs(doc["hubs"], grid_net)  # scaled to each mode's part of the row: still valid
    got = {m: s["vehicles"] for m, s in doc["hubs"][0]["modes"].items()}
    assert got == {"ebike": 3, "escooter": 2}  # 1 own + 2 and 1 own + 1 of the 3 shared

"""The exact router on hand-built nets: known optima, brute force, and leg recomputation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ehubsim.journey import Place, Status
from ehubsim.modes import VEHICLE_MODES, Mode
from ehubsim.preferences import Preferences

from .conftest import build, stock_of
from .helpers import DEST, ORIG, random_layout, range_layout

BIKE = Mode.EBIKE






def check(oracle, hubs, state, router, o, d, prefs):
    j = router.route(o, d, prefs)
    want = oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m), prefs)
    if math.isinf(want):
        assert j.status is Status.NO_JOURNEY
        return j
    assert j.status is Status.OK
    oracle.recompute(j, prefs, {h.id: h for h in hubs})
    assert math.isclose(j.cost, want, rel_tol=1e-6), (j.cost, want)
    return j


def test_full_battery_takes_the_fast_detour(range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.9))
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences())
    assert j.modes == (Mode.WALK, BIKE, Mode.WALK)
    assert j.legs[1].edges == ("e0", "d1", "d2", "e2")


def test_range_binds_and_the_slower_shorter_ride_is_found(range_net, range_oracle):
    # 1500 m of range: the 2.2 km detour does not fit, the 1.2 km slow street does
    soc = 0.05 + 1.5 * 9.29 / 450
    hubs, state, router = build(range_net, range_layout(soc))
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences())
    ride = j.legs[1]
    assert ride.mode is BIKE and ride.edges == ("e0", "e1", "e2")
    budget = range_net.params[BIKE].range_m(soc)
    assert ride.distance_m <= budget
    assert ride.energy_wh <= (soc - 0.05) * 450 + 1e-9


def test_no_range_left_means_walking(range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.06))
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences())
    assert j.modes == (Mode.WALK,)


def test_full_docks_at_the_destination_hub(range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.9, docks_b=0))
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences())
    assert j.modes == (Mode.WALK,)


def test_ban_and_alpha(range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.9))
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences(banned=frozenset({BIKE})))
    assert j.modes == (Mode.WALK,)
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences({BIKE: 1e5}))
    assert j.modes == (Mode.WALK,)
    j = check(range_oracle, hubs, state, router, ORIG, DEST, Preferences({Mode.WALK: 3.0}))
    assert j.modes == (Mode.WALK, BIKE, Mode.WALK)


def test_walk_only_best_for_a_short_trip(range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.9))
    j = check(range_oracle, hubs, state, router, Place("e0", 300), Place("e0", 350),
              Preferences())
    assert j.modes == (Mode.WALK,) and math.isclose(j.legs[0].distance_m, 50.0)


def test_no_journey_to_an_island(range_net):
    _, _, router = build(range_net, range_layout(0.9))
    j = router.route(Place("e0", 10), Place("z", 50), Preferences())
    assert j.status is Status.NO_JOURNEY and not j.legs and j.reason


def chain_layout():
    # a: e-bikes only; m: e-bikes and e-scooters; b: e-scooters only
    return [
        {"id": "a", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 2, "docks": 4}}},
        {"id": "m", "edge": "x20", "pos": 100,
         "modes": {"ebike": {"vehicles": 0, "docks": 4}, "escooter": {"vehicles": 2, "docks": 4}}},
        {"id": "b", "edge": "-y43", "pos": 20, "modes": {"escooter": {"vehicles": 0, "docks": 4}}},
    ]


def test_tmax_two_versus_four(grid_net, grid_oracle):
    hubs, state, router = build(grid_net, chain_layout())
    o, d = Place("x00", 10), Place("-y43", 10)
    j4 = check(grid_oracle, hubs, state, router, o, d, Preferences(max_transitions=4))
    j2 = check(grid_oracle, hubs, state, router, o, d, Preferences(max_transitions=2))
    assert j4.cost < j2.cost
    assert j4.modes == (Mode.WALK, BIKE, Mode.ESCOOTER, Mode.WALK)
    assert j2.transitions <= 2


def test_a_hub_lacking_the_second_mode_cannot_change(grid_net, grid_oracle):
    layout = chain_layout()
    layout[1]["modes"].pop("escooter")
    layout[1]["edge"] = "x20"
    layout.append({"id": "m2", "edge": "x20", "pos": 150,
                   "modes": {"escooter": {"vehicles": 2, "docks": 4}}})
    hubs, state, router = build(grid_net, layout)
    o, d = Place("x00", 10), Place("-y43", 10)
    j = check(grid_oracle, hubs, state, router, o, d, Preferences(max_transitions=4))
    for a, b in zip(j.legs, j.legs[1:], strict=False):
        if a.mode.is_vehicle and b.mode.is_vehicle:
            pytest.fail("direct vehicle change at a hub that lacks the second mode")


def test_stock_change_updates_only_what_changed(grid_net, grid_oracle):
    hubs, state, router = build(grid_net, chain_layout())
    o, d = Place("x00", 10), Place("-y43", 10)
    prefs = Preferences()
    before = check(grid_oracle, hubs, state, router, o, d, prefs)
    # empty the e-bike hub: the journey must change, and match brute force again
    for _ in range(2):
        state.take(0, BIKE)
    after = check(grid_oracle, hubs, state, router, o, d, prefs)
    assert BIKE not in after.modes and after.cost >= before.cost
    state.dock(0, BIKE, "x", 0.9)
    again = check(grid_oracle, hubs, state, router, o, d, prefs)
    assert math.isclose(again.cost, before.cost, rel_tol=1e-9)


@pytest.mark.parametrize("seed", range(3))
def test_stock_changes_that_leave_the_best_charge_leave_the_tables_right(grid_net, grid_oracle,
                                                                       seed):
    # a refresh re-applies ranges only to the hubs whose best vehicle's charge changed; takes,
    # returns below and above the best, and held docks in any order must still give the
    # brute-force optimum on the same long-lived router
    rng = np.random.default_rng(300 + seed)
    hubs, state, router = build(grid_net, random_layout(grid_net, rng, 5))
    walk_edges = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.allows[Mode.WALK][i]]
    offered = [(i, m) for i, h in enumerate(hubs) for m in h.modes]
    taken: list[tuple[int, Mode, str]] = []
    for _ in range(40):
        i, m = offered[int(rng.integers(len(offered)))]
        if rng.random() < 0.5 and taken:
            _, m2, vid = taken.pop(int(rng.integers(len(taken))))
            at = [j for j, mm in offered if mm is m2 and state.free(j, m2) > 0]
            if at:
                state.dock(int(rng.choice(at)), m2, vid, float(rng.choice([0.06, 0.3, 1.0])))
        elif (vid := state.take(i, m)) is not None:
            taken.append((i, m, vid))
        o_e, d_e = rng.choice(walk_edges, 2, replace=False)
        o = Place(str(o_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[o_e]])))
        d = Place(str(d_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[d_e]])))
        check(grid_oracle, hubs, state, router, o, d, Preferences())


def test_live_car_speeds(grid_net, grid_oracle):
    layout = [
        {"id": "c1", "edge": "x00", "pos": 50, "modes": {"ecar": {"vehicles": 1, "docks": 2}}},
        {"id": "c2", "edge": "x34", "pos": 100, "modes": {"ecar": {"vehicles": 0, "docks": 2}}},
    ]
    hubs, state, router = build(grid_net, layout)
    o, d = Place("x00", 40), Place("x34", 110)
    prefs = Preferences(banned=frozenset({BIKE, Mode.ESCOOTER}))
    free = check(grid_oracle, hubs, state, router, o, d, prefs)
    assert Mode.ECAR in free.modes
    speeds = {e: 1.0 for e in grid_net.edge_ids}
    grid_net.update_speeds(speeds)
    try:
        j = router.route(o, d, prefs)
        want = grid_oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m),
                                   prefs, live=speeds)
        assert math.isclose(j.cost, want, rel_tol=1e-6)
        grid_oracle.recompute(j, prefs, {h.id: h for h in hubs}, live=speeds)
        assert j.cost > free.cost
    finally:
        grid_net.reset_speeds()


def test_a_queue_measured_on_the_fast_detour_sends_the_bike_down_the_slow_street(
        range_net, range_oracle):
    hubs, state, router = build(range_net, range_layout(0.9))
    assert router.route(ORIG, DEST, Preferences()).legs[1].edges == ("e0", "d1", "d2", "e2")
    queue = {"d1": 1.0, "d2": 0.0}  # mean speeds of the vehicles on them; 0: the floor
    range_net.update_speeds(queue)
    try:
        j = router.route(ORIG, DEST, Preferences())
        want = range_oracle.optimum(hubs, stock_of(state), (ORIG.edge, ORIG.pos_m),
                                    (DEST.edge, DEST.pos_m), Preferences(), live=queue)
        assert math.isclose(j.cost, want, rel_tol=1e-6)
        range_oracle.recompute(j, Preferences(), {h.id: h for h in hubs}, live=queue)
        assert j.legs[1].mode is BIKE and j.legs[1].edges == ("e0", "e1", "e2")
    finally:
        range_net.reset_speeds()




@pytest.mark.parametrize("seed", range(12))
def test_random_instances_match_brute_force(grid_net, grid_oracle, seed):
    rng = np.random.default_rng(seed)
    hubs, state, router = build(grid_net, random_layout(grid_net, rng, int(rng.integers(2, 6))))
    walk_edges = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.allows[Mode.WALK][i]]
    for _ in range(6):
        o_e, d_e = rng.choice(walk_edges, 2, replace=False)
        o = Place(str(o_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[o_e]])))
        d = Place(str(d_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[d_e]])))
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 2.0, 4.0]))},
                            max_transitions=int(rng.choice([2, 3, 4])))
        check(grid_oracle, hubs, state, router, o, d, prefs)


@pytest.mark.parametrize("seed", range(4))
def test_random_instances_under_random_live_speeds_match_brute_force(grid_net, grid_oracle,
                                                                     seed):
    rng = np.random.default_rng(100 + seed)
    hubs, state, router = build(grid_net, random_layout(grid_net, rng, int(rng.integers(3, 6))))
    speeds = {e: float(rng.uniform(0.0, 12.0)) for e in grid_net.edge_ids}  # some at the floor
    grid_net.update_speeds(speeds)
    try:
        walk_edges = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.allows[Mode.WALK][i]]
        for _ in range(6):
            o_e, d_e = rng.choice(walk_edges, 2, replace=False)
            o = Place(str(o_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[o_e]])))
            d = Place(str(d_e), float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[d_e]])))
            prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 3.0]))}, max_transitions=3)
            j = router.route(o, d, prefs)
            want = grid_oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m),
                                       (d.edge, d.pos_m), prefs, live=speeds)
            assert j.status is Status.OK and math.isclose(j.cost, want, rel_tol=1e-6)
            grid_oracle.recompute(j, prefs, {h.id: h for h in hubs}, live=speeds)
    finally:
        grid_net.reset_speeds()


def test_tables_grown_in_the_worker_equal_the_ones_grown_here(grid_net, monkeypatch):
    import threading

    import ehubsim.routing.tables as exact

    calls = []  # searches made in the loop's thread, not the prefetch thread's
    real = exact.shortest_rows
    monkeypatch.setattr(exact, "shortest_rows", lambda *a, **k: (
        threading.current_thread() is threading.main_thread() and calls.append(1))
        or real(*a, **k))
    rng = np.random.default_rng(3)
    layout = random_layout(grid_net, rng, 6)
    for n, hub in enumerate(layout):
        hub["modes"]["ecar"] = {"vehicles": 1, "docks": 2, "soc": 0.9} if n % 2 else \
            {"vehicles": 0, "docks": 2}
        hub["modes"].setdefault("escooter", {"vehicles": 1, "docks": 2, "soc": 0.8})
    # the reduced MILP's tables are eager (the exact router's grow rows when a journey uses them)
    here_r, there_r = (build(grid_net, layout, "milp-reduced")[2] for _ in range(2))
    here, there = here_r.tables, there_r.tables
    slow = grid_net.measured_speeds({e: float(rng.uniform(1, 12)) for e in grid_net.edge_ids})
    other = grid_net.measured_speeds({e: 3.0 for e in grid_net.edge_ids})
    try:
        for prefetched, applied in ((slow, slow), (other, slow), (slow, other)):
            there.prefetch_speeds(prefetched)
            grid_net.update_speeds(applied)
            here.refresh()
            calls.clear()
            there.refresh()
            assert not there._prefetch._asked and not there._prefetch._awaiting  # consumed
            # grown here only when the prefetched speeds are not the applied ones: one search
            # per mode and block of roots
            assert len(calls) == (0 if prefetched is applied else len(VEHICLE_MODES))
            for mode in VEHICLE_MODES:
                mine, theirs = here.ride[mode], there.ride[mode]
                assert np.array_equal(theirs.T, mine.T) and theirs.loops == mine.loops
                assert np.array_equal(theirs.tpred, mine.tpred)
            o, d = Place("x00", 10.0), Place("-y43", 20.0)
            assert there_r.route(o, d, Preferences()).legs == \
                here_r.route(o, d, Preferences()).legs
    finally:
        there_r.close()
        grid_net.reset_speeds()


def test_a_superseded_prefetch_job_stops_and_the_new_speeds_are_grown(grid_net, monkeypatch):
    """The exact router does not wait for its worker, and at the city a job outlasts the
    readings: a new reading drops the job in hand after its current block (its rows so far
    stay readable) and the new speeds are grown whole, instead of the worker finishing rows
    for speeds that no longer apply."""
    import threading

    import ehubsim.routing.tables as tables

    monkeypatch.setattr(tables, "_CHUNK", 1)  # a block per row
    gate, entered = threading.Event(), threading.Event()
    real = tables.HubTables._grow_rows

    def held(self, *a, **k):  # the worker's first block waits for the gate
        if threading.current_thread() is not threading.main_thread():
            entered.set()
            assert gate.wait(10)
        return real(self, *a, **k)

    monkeypatch.setattr(tables.HubTables, "_grow_rows", held)
    layout = [{"id": f"h{n}", "edge": e, "pos": 5.0, "modes": {
        "ebike": {"vehicles": 1, "docks": 2, "soc": 0.9}}}
        for n, e in enumerate(("x00", "-y43", "x21", "y12"))]
    router = build(grid_net, layout)[2]
    t = router.tables
    try:
        t.prefetch_speeds(grid_net.measured_speeds({e: 3.0 for e in grid_net.edge_ids}))
        first = t._prefetch._growing[BIKE]
        assert entered.wait(10)  # the worker is in its first block (else it would do none)
        t.prefetch_speeds(grid_net.measured_speeds({e: 5.0 for e in grid_net.edge_ids}))
        second = t._prefetch._growing[BIKE]
        assert first.cancelled and not second.cancelled and second is not first
        gate.set()
        t._prefetch._pool._job.result(10)  # the second job, queued behind the first
        assert 1 <= first.done < first.rank.size  # it stopped after the block in hand
        assert second.done == second.rank.size
    finally:
        gate.set()
        router.close()


def test_faster_routes_for_rides_under_way_respect_gain_and_range(range_net):
    from ehubsim.routing.shortest import faster_routes

    idx = range_net.edge_index
    fast = [idx[e] for e in ("e0", "d1", "d2", "e2")]  # the 2.2 km detour at speed
    slow = [idx[e] for e in ("e0", "e1", "e2")]  # the 1.2 km slow street
    ask = dict(min_gain_s=60.0, min_share=0.2)
    try:
        assert faster_routes(range_net, BIKE, {"a": (fast, 0.0)}, **ask) == {}  # free flow
        range_net.update_speeds({"d2": 0.0})
        assert faster_routes(range_net, BIKE, {"a": (fast, 0.0)}, **ask) == {"a": slow}
        range_net.reset_speeds()
        range_net.update_speeds({"e1": 0.0})  # now the slow street jams: the detour is longer
        assert faster_routes(range_net, BIKE, {"b": (slow, 0.0)}, **ask) == {}  # out of range
        assert faster_routes(range_net, BIKE, {"b": (slow, 5000.0)}, **ask) == {"b": fast}
        assert faster_routes(range_net, BIKE, {"b": (slow, 5000.0)}, min_gain_s=1e5,
                             min_share=0.2) == {}  # not worth it
    finally:
        range_net.reset_speeds()


@pytest.mark.parametrize("algorithm", ["exact", "milp", "milp-reduced", "paper-reduced"])
def test_a_hub_on_a_two_way_street_serves_both_of_its_edges(grid_net, grid_oracle, algorithm):
    # a sits 20 m into x10 (j10 -> j20) and b lies behind it, west of j10: the ride leaves
    # from the other edge -x10 at the same point instead of riding on to j20 and turning
    # round there, and reaches b on its own edge y00 after the left turn at j00
    layout = [{"id": "a", "edge": "x10", "pos": 20, "modes": {"ebike": {"vehicles": 1,
                                                                         "docks": 2}}},
              {"id": "b", "edge": "y00", "pos": 100, "modes": {"ebike": {"vehicles": 0,
                                                                          "docks": 2}}}]
    hubs, state, router = build(grid_net, layout, algorithm)
    o, d = Place("x10", 20), Place("y00", 150)
    j = router.route(o, d, Preferences())
    assert j.status is Status.OK and j.modes == (Mode.WALK, BIKE, Mode.WALK)
    grid_oracle.recompute(j, Preferences(), {h.id: h for h in hubs})
    want = grid_oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m),
                               Preferences())
    assert math.isclose(j.cost, want, rel_tol=1e-6)
    ride = j.legs[1]
    length = float(grid_net.length_m[grid_net.edge_index["-x10"]])
    assert ride.edges[:2] == ("-x10", "-x00") and math.isclose(ride.from_pos_m, length - 20)
    assert ride.edges[-1] == "y00" and ride.to_pos_m == 100
    # the walk reaches the hub at its own point; the ride leaves from the other edge there
    assert j.legs[0].edges[-1] == "x10" and j.legs[0].to_pos_m == 20


@pytest.mark.parametrize("seed", range(3))
def test_rows_regrown_lazily_after_new_speeds_give_the_journeys_of_tables_grown_on_them(
        grid_net, seed):
    """After a speed reading the exact router regrows only the rows a journey uses (the others
    stay at their free-flow lower bound); its journeys, cost and legs, are the ones of a router
    whose tables were all grown on those speeds, also after stock changes and a second reading."""
    rng = np.random.default_rng(200 + seed)
    layout = random_layout(grid_net, rng, 10)
    for hub in layout:
        hub["modes"].setdefault("escooter", {"vehicles": 2, "docks": 3, "soc": 0.8})
    _, state, lazy = build(grid_net, layout)  # grown at free flow, before any reading
    walk_edges = [e for i, e in enumerate(grid_net.edge_ids) if grid_net.allows[Mode.WALK][i]]

    def place():
        e = str(rng.choice(walk_edges))
        return Place(e, float(rng.uniform(0, grid_net.length_m[grid_net.edge_index[e]])))

    try:
        for _reading in range(2):
            grid_net.update_speeds({e: float(rng.uniform(0.5, 12.0)) for e in grid_net.edge_ids})
            _, fresh_state, fresh = build(grid_net, layout)  # every row grown on these speeds
            for i, mode in state.slots():  # the same stock as the lazy router's state
                while fresh_state.stock(i, mode) > state.stock(i, mode):
                    fresh_state.take(i, mode)
            for _ in range(8):
                o, d = place(), place()
                prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 3.0]))},
                                    max_transitions=int(rng.choice([2, 4])))
                got, want = lazy.route(o, d, prefs), fresh.route(o, d, prefs)
                assert got.status is want.status and got.cost == want.cost
                assert got.legs == want.legs
                rides = [leg for leg in got.legs if leg.mode is not Mode.WALK]
                for leg in rides[:1]:  # the rental taken: the stock both routers read changes
                    h = state.index[leg.from_hub]
                    state.take(h, leg.mode)
                    fresh_state.take(h, leg.mode)
            stale = sum(int(t.stale[t.rows].sum()) for t in lazy.tables.ride.values())
            assert stale > 0  # rows no journey used were never regrown
    finally:
        grid_net.reset_speeds()


def test_rows_grown_lazily_on_dublin_give_the_journeys_of_tables_grown_on_the_speeds():
    """On Dublin (100 hubs) a stale row is grown only as far as the ride needs (the search's
    radius bounds what lies beyond, and a ride there grows it further): the journeys are those
    of tables grown whole on the same speeds, cost and legs."""
    from ehubsim.hubs import HubState, load_layout
    from ehubsim.network import Network
    from ehubsim.routing import make_router

    from .conftest import ROOT

    net = Network(ROOT / "sumo_scenarios" / "dublin_cc" / "dcc.net.xml.gz")
    layout = ROOT / "hub_layouts" / "dublin_bikes_100.yaml"
    lazy = make_router(net, HubState(load_layout(layout, net), net.params))
    rng = np.random.default_rng(41)
    walk = np.flatnonzero(net.allows[Mode.WALK] & net.main_component[Mode.WALK])
    net.update_speeds(np.where(rng.random(net.n_edges) < 0.5, rng.uniform(0.5, 14.0, net.n_edges),
                               np.nan))  # half the edges measured, some queued
    fresh = make_router(net, HubState(load_layout(layout, net), net.params))
    bounded = 0
    for _ in range(25):
        o, d = (Place(net.edge_ids[e], float(net.length_m[e]) / 2) for e in rng.choice(walk, 2))
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 2.0]))})
        got, want = lazy.route(o, d, prefs), fresh.route(o, d, prefs)
        assert got.status is want.status and got.cost == want.cost and got.legs == want.legs
        bounded = max(bounded, sum(int(np.isfinite(t.radius[t.rows]).sum())
                                   for t in lazy.tables.ride.values()))
    assert bounded > 0  # rows whose search stopped short were used

"""The MILP proves the exact router exact; the study's heuristics never beat it."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ehubsim.hubs import HubState, load_layout
from ehubsim.journey import Place, Status
from ehubsim.modes import Mode
from ehubsim.preferences import Preferences
from ehubsim.routing import (
    MilpRouter,
    make_router,
)

from .conftest import ROOT, build
from .helpers import (
    ABS,
    DEST,
    ORIG,
    REL,
    cross_check,
    instances,
    random_layout,
    random_place,
    range_layout,
)

SOCS = [0.9, 0.07, 0.075, 0.081, 0.09, 0.1, 0.2, 0.5, 0.06, 0.3]




@pytest.mark.parametrize("seed", range(30))
def test_grid_instances_exact_equals_milp(grid_net, grid_oracle, seed):
    rng = np.random.default_rng(100 + seed)
    hubs, state, exact = build(grid_net, random_layout(grid_net, rng, int(rng.integers(2, 7))))
    for _ in range(5):  # 150 instances; low charges, 0-3 docks and T_max 2-4 make them bind
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 2.0, 4.0]))},
                            max_transitions=int(rng.choice([2, 3, 4])))
        cross_check(grid_net, hubs, state, exact, random_place(grid_net, rng),
                    random_place(grid_net, rng), prefs, grid_oracle)


def only_slow_ride_fits(range_net, range_oracle):
    """[shortest, fastest) ride length from hA to hB, from the oracle: budgets in it fit only
    the slower, shorter ride."""
    a, b = [(h["edge"], h["pos"]) for h in range_layout(0.9)]
    fastest = range_oracle.ride(Mode.EBIKE, a, b, math.inf)[1]
    lo, hi = 0.0, fastest  # the shortest length: the least budget with any ride
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if range_oracle.ride(Mode.EBIKE, a, b, mid) else (mid, hi)
    return hi, fastest


def test_the_range_cases_cover_the_band_where_only_the_slow_ride_fits(range_net, range_oracle):
    lo, hi = only_slow_ride_fits(range_net, range_oracle)
    budgets = [range_net.params[Mode.EBIKE].range_m(s) for s in SOCS]
    assert lo < hi and sum(lo <= b < hi for b in budgets) >= 3
    assert any(b < lo for b in budgets) and any(b >= hi for b in budgets)


@pytest.mark.parametrize("soc", SOCS)
def test_range_net_where_the_heuristic_reduction_fails(range_net, range_oracle, soc):
    hubs, state, exact = build(range_net, range_layout(soc))
    want, (paper, reduced, *_) = cross_check(range_net, hubs, state, exact, ORIG, DEST,
                                         Preferences(), range_oracle)
    budget = range_net.params[Mode.EBIKE].range_m(soc)
    lo, hi = only_slow_ride_fits(range_net, range_oracle)
    if lo <= budget < hi:  # only the slow direct street fits the battery
        assert Mode.EBIKE in want.modes
        assert reduced.cost > want.cost * (1 + REL)  # it only knows the fastest ride
        assert paper.cost > want.cost * (1 + REL)


@pytest.fixture(scope="module")
def dublin(dublin_net):
    net = dublin_net
    hubs = load_layout(ROOT / "hub_layouts" / "dublin_bikes_020.yaml", net)
    return net, hubs


@pytest.mark.parametrize("seed", range(10))
def test_dublin_instances_exact_equals_milp(dublin, seed):
    net, hubs = dublin
    rng = np.random.default_rng(seed)
    state = HubState(hubs, net.params)
    for i, mode in state.slots():  # make stock and docks bind: empty some hubs, fill others
        roll = rng.random()
        if roll < 0.25:
            while state.take(i, mode) is not None:
                pass
        elif roll < 0.5:
            n = 0
            while state.can_dock(i, mode):
                state.dock(i, mode, f"extra{i}{mode}{n}", float(rng.uniform(0.05, 1.0)))
                n += 1
    exact = make_router(net, state)
    for _ in range(5):  # 50 instances
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 3.0]))},
                            max_transitions=int(rng.choice([2, 4])))
        cross_check(net, hubs, state, exact, random_place(net, rng), random_place(net, rng),
                    prefs)


@pytest.mark.parametrize(("net_name", "oracle_name"), [("grid_net", "grid_oracle"),
                                                       ("stepped_net", "stepped_oracle")],
                         ids=["plain", "stepped"])
@settings(max_examples=35, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_property_exact_equals_milp(request, net_name, oracle_name, data):
    net, oracle = request.getfixturevalue(net_name), request.getfixturevalue(oracle_name)
    layout, o, d, prefs = data.draw(instances(net))
    hubs, state, exact = build(net, layout)
    cross_check(net, hubs, state, exact, o, d, prefs, oracle)


def test_statuses_map_to_the_projects_own(range_net, dublin):
    _, state, _ = build(range_net, range_layout(0.9))
    j = MilpRouter(range_net, state).route(Place("e0", 10), Place("z", 50), Preferences())
    assert j.status is Status.NO_JOURNEY and not j.legs
    net, hubs = dublin
    state = HubState(hubs, net.params)
    slow = MilpRouter(net, state, time_limit_s=1e-9)
    o, d = Place(net.edge_ids[10], 1.0), Place(net.edge_ids[9000], 1.0)
    j = slow.route(o, d, Preferences())
    assert j.status in (Status.TIME_LIMIT, Status.OK)  # HiGHS may finish in presolve
    assert j.ok or not j.legs


def test_walking_on_through_a_hub_at_an_edge_end_is_one_valid_walk(grid_net, grid_oracle):
    # found by hypothesis: joining walk pieces through a hub at pos 0 listed its edge although
    # the walk only touches its end
    layout = [{"id": f"h{n}", "edge": e, "pos": 0.0,
               "modes": {"ebike": {"vehicles": 0, "docks": 0, "soc": []}}}
              for n, e in enumerate(["-x00", "-x01"])]
    hubs, state, exact = build(grid_net, layout)
    prefs = Preferences(max_transitions=0)
    cross_check(grid_net, hubs, state, exact, Place("-x00", 0.0), Place("-x02", 0.0), prefs,
                grid_oracle)


@pytest.mark.parametrize(("solver", "prune", "name"), [("highs", False, "milp-unpruned"),
                                                       ("cbc", True, "milp-cbc"),
                                                       ("cbc", False, "milp-unpruned-cbc")])
def test_the_unpruned_model_and_cbc_find_the_same_optimum(grid_net, grid_oracle, solver, prune,
                                                          name):
    """The study's set-up (every arc kept; CBC as its open solver) solves the same model."""
    rng = np.random.default_rng(7)
    hubs, state, exact = build(grid_net, random_layout(grid_net, rng, 4))
    router = make_router(grid_net, state, algorithm="milp", solver=solver, prune=prune)
    assert router.name == name
    for _ in range(3):
        o, d = random_place(grid_net, rng), random_place(grid_net, rng)
        prefs = Preferences(max_transitions=2)
        want, got = exact.route(o, d, prefs), router.route(o, d, prefs)
        assert got.status is want.status
        if want.ok:
            assert math.isclose(got.cost, want.cost, rel_tol=REL, abs_tol=ABS)
            grid_oracle.recompute(got, prefs, {h.id: h for h in hubs})


def test_the_solver_and_pruning_are_options_of_the_milp_alone(grid_net):
    state = HubState([], grid_net.params)
    for algorithm in ("exact", "milp-reduced", "paper", "paper-on-foot"):
        with pytest.raises(ValueError, match="milp algorithm only"):
            make_router(grid_net, state, algorithm=algorithm, solver="cbc")
        with pytest.raises(ValueError, match="milp algorithm only"):
            make_router(grid_net, state, algorithm=algorithm, prune=False)
    with pytest.raises(ValueError):
        make_router(grid_net, state, algorithm="milp", solver="gurobi")


@pytest.mark.parametrize("seed", range(12))
def test_the_per_edge_formulation_equals_the_optimum_up_to_three_transitions(grid_net,
                                                                             grid_oracle, seed):
    """The study's per-edge MILP (one copy of each mode's graph, T_max as a row) is sound up to
    T_max = 3: on the grid with binding stock, docks and charges its optimum is the exact
    router's, its journey recomputed from its legs; beyond, it refuses the query."""
    rng = np.random.default_rng(500 + seed)
    hubs, state, exact = build(grid_net, random_layout(grid_net, rng, int(rng.integers(2, 7))))
    per_edge = make_router(grid_net, state, algorithm="milp-per-edge")
    for _ in range(4):
        o, d = random_place(grid_net, rng), random_place(grid_net, rng)
        prefs = Preferences({Mode.WALK: float(rng.choice([1.0, 2.0, 4.0]))},
                            max_transitions=int(rng.choice([0, 2, 3])))
        want, got = exact.route(o, d, prefs), per_edge.route(o, d, prefs)
        assert got.status is want.status and got.exact
        if want.ok:
            assert math.isclose(got.cost, want.cost, rel_tol=REL, abs_tol=ABS)
            grid_oracle.recompute(got, prefs, {h.id: h for h in hubs})
    refused = per_edge.route(o, d, Preferences(max_transitions=4))
    assert refused.status is Status.INVALID and "at most 3 transitions" in refused.reason


@pytest.mark.parametrize("soc", SOCS)
def test_the_per_edge_formulation_keeps_the_battery_where_it_binds(range_net, range_oracle, soc):
    hubs, state, exact = build(range_net, range_layout(soc))
    prefs = Preferences(max_transitions=2)
    want = exact.route(ORIG, DEST, prefs)
    got = make_router(range_net, state, algorithm="milp-per-edge").route(ORIG, DEST, prefs)
    assert math.isclose(got.cost, want.cost, rel_tol=REL, abs_tol=ABS)
    range_oracle.recompute(got, prefs, {h.id: h for h in hubs})

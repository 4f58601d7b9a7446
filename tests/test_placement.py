"""``ehubsim place``: the labelled objective equals the exact router's on every subset; greedy
with swaps and the one-rental MILP against brute force; fixed hubs; leave-one-out values; the
outputs and bad inputs of the command."""

from __future__ import annotations

import csv
import itertools
import math
import re

import numpy as np
import pytest

from ehubsim.cli import main
from ehubsim.demand import ODPair
from ehubsim.hubs import HubState, load_layout, parse_hubs
from ehubsim.journey import Place
from ehubsim.modes import Mode
from ehubsim.placement import PlacementError, PlacementProblem, greedy, leave_one_out
from ehubsim.placement.bound import solve_bound
from ehubsim.placement.files import site_candidates
from ehubsim.placement.search import Placement, improve
from ehubsim.preferences import Preferences
from ehubsim.routing import make_router

from .conftest import NETS
from .helpers import CHROMIUM, random_layout, render

GRID = NETS / "grid.net.xml"


def instance(net, seed, n_hubs=8, n_pairs=30):
    """Seeded candidate hubs and O-D pairs on the test grid."""
    rng = np.random.default_rng(seed)
    entries = random_layout(net, rng, n_hubs)
    for e in entries:  # most can lend and take back; some have no vehicle or no free dock
        for spec in e["modes"].values():
            spec["docks"] = max(spec["docks"], 2)
            spec["vehicles"] = int(rng.choice([0, 1, 2, spec["docks"]], p=[0.15, 0.35, 0.35,
                                                                           0.15]))
            spec["soc"] = float(rng.choice([0.3, 1.0]))
    hubs = parse_hubs(entries, net)
    walk = [e for i, e in enumerate(net.edge_ids) if net.allows[Mode.WALK][i]]
    pairs = []
    for n in range(n_pairs):
        o, d = rng.choice(walk, 2, replace=False)
        pairs.append(ODPair(f"p{n}", Place(str(o), float(rng.uniform(
            0, net.length_m[net.edge_index[o]]))), Place(str(d), float(rng.uniform(
                0, net.length_m[net.edge_index[d]])))))
    return hubs, pairs


def brute_value(net, hubs, pairs, prefs, ids, objective):
    """The objective of the sites ``ids`` from the exact router on a layout of only them."""
    sub = [h for h in hubs if h.id in ids]
    router = make_router(net, HubState(sub, net.params))
    walk_router = make_router(net, HubState([], net.params))
    total = 0.0
    for p in pairs:
        j = router.route(p.origin, p.destination, prefs)
        w = walk_router.route(p.origin, p.destination, prefs)
        rides = any(leg.mode is not Mode.WALK for leg in j.legs)
        if objective == "cost":
            total += w.cost - j.cost
        elif objective == "vehicle_share":
            total += rides
        else:
            total += (w.travel_time_s - j.travel_time_s) if rides else 0.0
    return total / len(pairs)


PREFS = [Preferences({Mode.WALK: 2.0}, max_transitions=4),
         Preferences({Mode.WALK: 1.5, Mode.EBIKE: 0.8}, max_transitions=3),
         Preferences({Mode.WALK: 2.0}, frozenset({Mode.ECAR}), max_transitions=2)]


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("objective", ["cost", "vehicle_share", "time_saved"])
def test_labels_equal_the_exact_router_on_every_subset(grid_net, seed, objective):
    hubs, pairs = instance(grid_net, seed)
    prefs = PREFS[seed]
    problem = PlacementProblem(grid_net, hubs, pairs, prefs, objective=objective)
    for size in (0, 1, 2, 3, 5):
        for subset in itertools.combinations(range(len(hubs)), size):
            mask = np.isin(np.arange(len(hubs)), subset)
            want = brute_value(grid_net, hubs, pairs, prefs, {hubs[i].id for i in subset},
                               objective)
            assert math.isclose(problem.evaluate(mask), want, abs_tol=1e-7), subset


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("objective", ["cost", "vehicle_share"])
def test_greedy_with_swaps_equals_brute_force(grid_net, seed, objective):
    hubs, pairs = instance(grid_net, 10 + seed)
    problem = PlacementProblem(grid_net, hubs, pairs, PREFS[0], objective=objective)
    best = max(problem.evaluate(np.isin(np.arange(8), s))
               for s in itertools.combinations(range(8), 3))
    found = greedy(problem, 3)
    assert len(found.chosen) == 3
    assert math.isclose(found.objective, best, abs_tol=1e-9)
    assert math.isclose(problem.evaluate(found.open), found.objective, abs_tol=1e-9)


@pytest.mark.parametrize("seed", range(4))
def test_the_one_rental_milp_equals_brute_force(grid_net, seed):
    hubs, pairs = instance(grid_net, 20 + seed)
    problem = PlacementProblem(grid_net, hubs, pairs,
                               Preferences({Mode.WALK: 2.0}, max_transitions=2))
    for k in (2, 3, 4):
        best = max(problem.evaluate(np.isin(np.arange(8), s))
                   for s in itertools.combinations(range(8), k))
        bound = solve_bound(problem, k)
        assert bound.optimal
        assert math.isclose(bound.objective, best, abs_tol=1e-7)
        assert math.isclose(bound.bound, best, rel_tol=1e-6, abs_tol=1e-7)
        # the MILP's own sites, labelled by the router's model, score what it says
        assert math.isclose(problem.evaluate(bound.open), best, abs_tol=1e-7)
        assert int(bound.open.sum()) <= k


def test_a_bound_cut_short_is_still_a_bound_and_no_larger_than_every_site_open(grid_net):
    """HiGHS stopped before its root LP reported a dual bound with no meaning (338,892 for an
    objective of 617 on Dublin); the bound is now never above every site open."""
    from ehubsim.placement.bound import one_rental_score

    hubs, pairs = instance(grid_net, 20)
    problem = PlacementProblem(grid_net, hubs, pairs,
                               Preferences({Mode.WALK: 2.0}, max_transitions=2))
    every = one_rental_score(problem, np.ones(problem.k, dtype=bool))
    best = max(problem.evaluate(np.isin(np.arange(8), s)) for s in itertools.combinations(
        range(8), 2))
    cut = solve_bound(problem, 2, time_limit_s=1e-9)
    assert not cut.optimal and best - 1e-7 <= cut.bound <= every + 1e-9


@pytest.mark.parametrize("seed", range(4))
def test_the_column_generation_lp_bound_is_the_full_lp_and_above_the_milp(grid_net, seed):
    """Too many journey columns for the MILP (the city: 25 million, out of memory at 24 GB):
    the LP relaxation of its strong form by column generation, with fewer columns, gives the
    LP over all of them (no column left with a positive reduced cost), a bound on the MILP."""
    from ehubsim.placement.bound import _StrongForm, lp_bound, one_rental_options

    hubs, pairs = instance(grid_net, 20 + seed)
    problem = PlacementProblem(grid_net, hubs, pairs,
                               Preferences({Mode.WALK: 2.0}, max_transitions=2))
    options = one_rental_options(problem)
    q, a, b, v = options
    for k in (2, 3):
        milp = solve_bound(problem, k)
        full = _StrongForm(problem, k, 60.0)
        full.add(q, a, b, v)
        assert full.solve(60.0)
        rc = v - full.lam_q[q] - full.lam_pick[q * problem.k + a] - \
            full.lam_drop[q * problem.k + b]
        assert rc.max() <= 1e-9  # the LP over every column is optimal at these prices
        got = lp_bound(problem, k, options=options, per_pair=1)
        assert got.optimal and got.options < q.size and got.kind == "LP"
        assert math.isclose(got.bound, full.value, rel_tol=1e-7)
        assert got.bound >= milp.objective - 1e-7
        assert int(got.open.sum()) <= k
        cut = lp_bound(problem, k, options=options, per_pair=1, time_limit_s=1e-9)
        assert cut.bound >= milp.objective - 1e-7  # a round cut short still bounds


def test_auto_bounds_a_placement_too_large_for_the_milp_by_its_lp(grid_net, tmp_path,
                                                                  capsys, monkeypatch):
    """auto skipped the bound above 50,000 journey columns and printed no gap (a city)."""
    from ehubsim.placement import api
    from ehubsim.placement.files import write_layout

    monkeypatch.setattr(api, "AUTO_MILP_OPTIONS", 1)  # every instance here is "too large"
    hubs, pairs = instance(grid_net, 61)
    od = write_od(tmp_path / "od.csv", pairs)
    cands = write_layout(tmp_path / "cands.yaml", hubs, grid_net, "candidates")
    out = tmp_path / "chosen.yaml"
    assert main(["place", str(GRID), "--candidates", str(cands), "--od", str(od), "--k", "3",
                 "--alpha", "walk=2", "-o", str(out)]) == 0
    captured = capsys.readouterr()
    assert "LP bound" in captured.out and "gap" in captured.out
    assert "LP relaxation by column generation" in captured.err
    assert "LP bound" in out.read_text()  # the layout's header says it too


def test_swaps_stop_at_their_time_budget_with_a_placement_no_worse(grid_net):
    from ehubsim.placement.search import improve

    hubs, pairs = instance(grid_net, 21)
    problem = PlacementProblem(grid_net, hubs, pairs, Preferences({Mode.WALK: 2.0}))
    found = greedy(problem, 3, swap=False)
    before = found.objective
    done = improve(found, deadline_s=0.0)  # one site looked at, the best swap so far made
    assert done.objective >= before - 1e-12 and "budget" in done.note
    assert sum(s.action == "swap" for s in done.steps) <= 1
    assert math.isclose(problem.evaluate(done.open), done.objective, abs_tol=1e-9)


def test_swaps_never_worsen_and_reach_a_local_optimum(grid_net):
    hubs, pairs = instance(grid_net, 31, n_hubs=10)
    problem = PlacementProblem(grid_net, hubs, pairs, PREFS[0])
    for start in itertools.combinations(range(10), 3):
        placement = Placement(problem, list(start))
        before = problem.evaluate(placement.open)
        improve(placement)
        objectives = [before] + [s.objective for s in placement.steps]
        assert all(b > a for a, b in itertools.pairwise(objectives))
        assert placement.objective >= before
        # no single swap improves what it returns
        final = placement.open
        for i in np.flatnonzero(final):
            for j in np.flatnonzero(~final):
                other = final.copy()
                other[i], other[j] = False, True
                assert problem.evaluate(other) <= placement.objective + 1e-9
        if start == (0, 1, 2):
            break


def test_fixed_hubs_stay_open_and_are_not_counted_in_k(grid_net):
    hubs, pairs = instance(grid_net, 41)
    fixed, candidates = hubs[:2], hubs[2:]
    problem = PlacementProblem(grid_net, candidates, pairs, PREFS[0], fixed=fixed)
    found = greedy(problem, 2)
    assert found.ids[:2] == [fixed[0].id, fixed[1].id]
    assert len(found.ids) == 4 and all(problem.fixed[:2]) and found.open[:2].all()
    best = max(problem.evaluate(np.isin(np.arange(8), [0, 1, *s]))
               for s in itertools.combinations(range(2, 8), 2))
    assert math.isclose(found.objective, best, abs_tol=1e-9)
    bound = solve_bound(problem, 2)
    assert bound.open[:2].all() and int(bound.open.sum()) <= 4


def test_leave_one_out_values_are_the_router_differences(grid_net):
    hubs, pairs = instance(grid_net, 51, n_hubs=5)
    problem = PlacementProblem(grid_net, [], pairs, PREFS[0], fixed=hubs)
    rows = leave_one_out(problem, problem.fixed)
    assert [r["value"] for r in rows] == sorted(r["value"] for r in rows)
    every = {h.id for h in hubs}
    full = brute_value(grid_net, hubs, pairs, PREFS[0], every, "cost")
    for r in rows:
        without = brute_value(grid_net, hubs, pairs, PREFS[0], every - {r["hub"]}, "cost")
        assert math.isclose(r["value"], full - without, abs_tol=1e-7)


def test_drawn_sites_are_seeded_and_load_as_a_layout(grid_net, tmp_path):
    fleet = {Mode.EBIKE: (4, 8)}
    a = site_candidates(grid_net, 6, 3, fleet)
    assert a == site_candidates(grid_net, 6, 3, fleet)
    assert a != site_candidates(grid_net, 6, 4, fleet)
    assert len({h.edge for h in a}) == 6


def write_od(path, pairs, weights=None):
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "from_edge", "to_edge", "from_pos", "to_pos", "trips"])
        for n, p in enumerate(pairs):
            w.writerow([p.id, p.origin.edge, p.destination.edge, p.origin.pos_m,
                        p.destination.pos_m, 1 if weights is None else weights[n]])
    return path


def test_the_command_writes_a_runnable_layout_and_chosen_csv(grid_net, tmp_path, capsys):
    hubs, pairs = instance(grid_net, 61)
    od = write_od(tmp_path / "od.csv", pairs, weights=[n % 3 for n in range(len(pairs))])
    from ehubsim.placement.files import write_layout

    cands = write_layout(tmp_path / "cands.yaml", hubs[1:], grid_net, "candidates")
    fixed = write_layout(tmp_path / "fixed.yaml", hubs[:1], grid_net, "fixed")
    out = tmp_path / "out" / "chosen.yaml"
    assert main(["place", str(GRID), "--candidates", str(cands), "--od", str(od), "--k", "3",
                 "--weights", "trips", "--fixed", str(fixed), "--alpha", "walk=2",
                 "-o", str(out)]) == 0
    captured = capsys.readouterr()
    text = captured.out
    assert "gap" in text and "chose 3 of 7 sites" in text
    # the total time (the bound's included) and the search's own, and every step on stderr
    assert re.search(r"in \d+\.\d s \(the sites' search \d+\.\d s\)", text)
    assert "greedy 1/3" in captured.err and "bound: the one-rental MILP" in captured.err
    assert "time limit 120 s" in captured.err
    assert main(["place", str(GRID), "--candidates", str(cands), "--od", str(od), "--k", "3",
                 "--method", "milp", "--time-limit", "7.5", "-o",
                 str(tmp_path / "milp" / "chosen.yaml")]) == 0
    assert "time limit 7.5 s" in capsys.readouterr().err
    layout = load_layout(out, grid_net)
    assert next(h.id for h in layout) == hubs[0].id and len(layout) == 4
    by_id = {h.id: h for h in hubs}
    for h in layout:  # the chosen hubs keep their place, modes and fleet
        assert (h.edge, h.modes) == (by_id[h.id].edge, by_id[h.id].modes)
        assert math.isclose(h.pos_m, by_id[h.id].pos_m, abs_tol=0.006)
    rows = list(csv.DictReader((out.parent / "chosen.csv").open()))
    assert rows[0]["action"] == "fixed" and rows[0]["hub"] == hubs[0].id
    # the weights count: the pairs of weight 0 do not
    from ehubsim.placement.files import read_weights

    weights = read_weights(od, pairs, "trips")
    written = load_layout(cands, grid_net), load_layout(fixed, grid_net)
    problem = PlacementProblem(grid_net, written[0], pairs, Preferences({Mode.WALK: 2.0}),
                               weights=weights, fixed=written[1])
    assert math.isclose(float(rows[-1]["objective"]), problem.evaluate(
        problem.mask([h.id for h in layout])), abs_tol=1e-5)
    kept = [p for p, w in zip(pairs, weights, strict=True) if w > 0]
    alone = PlacementProblem(grid_net, written[0], kept, Preferences({Mode.WALK: 2.0}),
                             weights=[w for w in weights if w > 0], fixed=written[1])
    assert math.isclose(alone.evaluate(alone.mask([h.id for h in layout])),
                        problem.evaluate(problem.mask([h.id for h in layout])), abs_tol=1e-9)


def test_the_value_command_writes_sorted_values_and_a_map(grid_net, tmp_path, capsys):
    hubs, pairs = instance(grid_net, 71, n_hubs=4)
    od = write_od(tmp_path / "od.csv", pairs)
    from ehubsim.placement.files import write_layout

    layout = write_layout(tmp_path / "layout.yaml", hubs, grid_net, "layout")
    out = tmp_path / "values.csv"
    page = tmp_path / "values.html"
    assert main(["place", str(GRID), "--value", str(layout), "--od", str(od), "--alpha",
                 "walk=2", "-o", str(out), "--map", str(page)]) == 0
    rows = list(csv.DictReader(out.open()))
    assert sorted(r["hub"] for r in rows) == sorted(h.id for h in hubs)
    values = [float(r["value"]) for r in rows]
    assert values == sorted(values)
    if CHROMIUM is not None:
        done = render(page, tmp_path / "profile")
        assert len(re.findall(r'class="ehub-hub leaflet-interactive"', done.stdout)) == 4
        assert not [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln]


def bad(args, capsys):
    code = main(args)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1
    return err


def test_bad_placement_input_is_a_typed_error(grid_net, tmp_path, capsys):
    hubs, pairs = instance(grid_net, 81, n_hubs=4)
    from ehubsim.placement.files import write_layout

    cands = write_layout(tmp_path / "c.yaml", hubs, grid_net, "c")
    od = write_od(tmp_path / "od.csv", pairs)
    empty = tmp_path / "empty.csv"
    empty.write_text("id,from_edge,to_edge\n")
    unwalkable = tmp_path / "unwalkable.csv"
    unwalkable.write_text("id,from_edge,to_edge\na,nope,x00\n")
    neg = write_od(tmp_path / "neg.csv", pairs, weights=[-1] + [1] * (len(pairs) - 1))
    base = ["place", str(GRID), "--od", str(od), "-o", str(tmp_path / "o.yaml")]
    cases = [
        (["--candidates", str(cands), "--k", "5"], "--k", "5"),
        (["--candidates", str(cands), "--k", "0"], "--k", "0"),
        (["--candidates", str(cands)], "--k", None),
        (["--candidates", str(cands), "--k", "2", "--objective", "speed"], "--objective",
         "speed"),
        (["--candidates", str(cands), "--k", "2", "--method", "best"], "--method", "best"),
        (["--candidates", "sites:x", "--k", "2"], "--candidates", "sites:x"),
        (["--candidates", "sites:0", "--k", "2"], "--candidates", "sites:0"),
        (["--candidates", "sites:5", "--k", "2", "--site-fleet", "ebike=9/3"],
         "--site-fleet", "ebike=9/3"),
        (["--candidates", str(cands), "--k", "2", "--weights", "trips2"], "--weights",
         "trips2"),
        (["--candidates", str(cands), "--k", "2", "--max-transitions", "1"],
         "max_transitions", "1"),
        (["--candidates", str(cands), "--k", "2", "--fixed", str(cands)], "--candidates",
         hubs[0].id),
    ]
    for extra, field, value in cases:
        err = bad(base + extra, capsys)
        assert field in err, (extra, err)
        if value is not None:
            assert value in err, (extra, err)
    err = bad(["place", str(GRID), "--od", str(empty), "--candidates", str(cands), "--k", "2",
               "-o", str(tmp_path / "o.yaml")], capsys)
    assert "empty.csv" in err and "rows" in err
    err = bad(["place", str(GRID), "--od", str(unwalkable), "--candidates", str(cands), "--k",
               "2", "-o", str(tmp_path / "o.yaml")], capsys)
    assert "--od" in err and "no O-D pair can be walked" in err
    err = bad(["place", str(GRID), "--od", str(neg), "--candidates", str(cands), "--k", "2",
               "--weights", "trips", "-o", str(tmp_path / "o.yaml")], capsys)
    assert "neg.csv" in err and "line 2: trips" in err and "-1" in err
    err = bad([*base[:-1], str(cands), "--candidates", str(cands), "--k", "2"], capsys)
    assert "would write over the input" in err
    with pytest.raises(PlacementError, match="k must be"):
        greedy(PlacementProblem(grid_net, hubs, pairs, PREFS[0]), 1.5)


def test_fleet_rounds_move_spare_vehicles_to_the_hub_that_ran_out(grid_net, tmp_path):
    from ehubsim.placement.fleet import size_fleet

    from .helpers import scenario

    hubs = [{"id": "a", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 0,
                                                                      "docks": 4}}},
            {"id": "b", "edge": "x20", "pos": 100, "modes": {"ebike": {"vehicles": 0,
                                                                       "docks": 4}}},
            {"id": "c", "edge": "-y43", "pos": 60, "modes": {"ebike": {"vehicles": 0,
                                                                       "docks": 10}}}]
    trips = [(f"t{n}", 1 + 2 * n, "x00", "-y43", 10, 10) for n in range(4)]
    sc = scenario(tmp_path / "s", hubs=hubs, trips=trips)
    rows = size_fleet(sc, tmp_path / "fleet", budget={Mode.EBIKE: 4}, rounds=4,
                      move_share=0.5)
    stockouts = [r["stockouts"] for r in rows]
    assert [r["vehicles"] for r in rows] == [4] * len(rows)  # the budget is kept
    assert stockouts[0] > 0 and stockouts[-1] < stockouts[0]
    assert all(b <= a for a, b in itertools.pairwise(stockouts))
    net = grid_net
    first = load_layout(tmp_path / "fleet" / "round_0" / "layout.yaml", net)
    assert [h.modes[Mode.EBIKE].vehicles for h in first] == [1, 1, 2]  # by docks
    sized = load_layout(tmp_path / "fleet" / "sized.yaml", net)
    best = min(range(len(rows)), key=lambda n: (stockouts[n], n))
    again = load_layout(tmp_path / "fleet" / f"round_{best}" / "layout.yaml", net)
    assert [h.modes for h in sized] == [h.modes for h in again]
    assert sized[0].modes[Mode.EBIKE].vehicles > 1
    for h in sized:
        assert h.modes[Mode.EBIKE].vehicles <= h.modes[Mode.EBIKE].docks



def test_fleet_rounds_with_several_seeds_run_on_a_local_cluster(grid_net, tmp_path):
    """Two seeds per round go through the study runner on a 2-worker LocalCluster; the
    per-hub figures are means over them."""
    from ehubsim.placement.fleet import size_fleet

    from .helpers import scenario

    hubs = [{"id": "a", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 1,
                                                                      "docks": 4}}},
            {"id": "c", "edge": "-y43", "pos": 60, "modes": {"ebike": {"vehicles": 3,
                                                                       "docks": 10}}}]
    trips = [(f"t{n}", 1 + 2 * n, "x00", "-y43", 10, 10) for n in range(4)]
    sc = scenario(tmp_path / "s", hubs=hubs, trips=trips)
    rows = size_fleet(sc, tmp_path / "fleet", rounds=2, move_share=0.5, seeds=2, workers=2)
    assert rows[0]["seeds"] == 2 and rows[0]["vehicles"] == 4
    assert rows[-1]["stockouts"] < rows[0]["stockouts"]
    runs = sorted((tmp_path / "fleet" / "round_0" / "study" / "cells").glob("*.json"))
    assert len(runs) == 2

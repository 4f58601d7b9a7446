"""Operators in the loop: vans that rebalance in SUMO, chargers, plans on the stock expected at
arrival."""

from __future__ import annotations

import csv
import itertools
import json
import math
import random

import pytest

from ehubsim.errors import ScenarioError
from ehubsim.hubs import Hub, HubMode, HubState
from ehubsim.loop.outlook import Outlook, Planned
from ehubsim.modes import Mode, mode_params
from ehubsim.policies import parse_policies
from ehubsim.rebalancing import Rebalancing, imbalance, moves_cost, plan_moves
from ehubsim.runner import run

from .helpers import ledger, scenario

E = Mode.EBIKE
VAN = {"vans": 1, "capacity": 3, "interval_s": 300, "strategy": "threshold", "depot": "A"}
FULL_AND_EMPTY = [
    {"id": "A", "edge": "x00", "pos": 60, "modes": {"ebike": {"vehicles": 5, "docks": 5}}},
    {"id": "B", "edge": "x30", "pos": 100, "modes": {"ebike": {"vehicles": 0, "docks": 5}}}]


def _rows(path):
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def test_a_van_drives_in_sumo_and_the_stock_changes_only_when_it_is_there(tmp_path):
    """A is full, B empty: the van loads at A, drives to B as a SUMO vehicle in the traffic and
    unloads; B's stock stays 0 while the van is on its way and grows once it is there and has
    unloaded; the stock ledger (vans' loads counted) holds at every step."""
    sc = scenario(tmp_path, hubs=FULL_AND_EMPTY, trips=[("r1", 900, "x00", "x30", 55, 120)],
                  policies={"reservation": "none", "rebalancing": VAN})
    seen = []

    def on_step(plugin, conn):
        plugin.check_invariants()
        vans = [v for v in conn.vehicle.getIDList() if "_van" in v]
        for v in vans:
            assert conn.vehicle.getVehicleClass(v) == "delivery"
        seen.append((plugin.now, plugin.state.stock(0, E), plugin.state.stock(1, E), vans,
                     sum(len(v.load) for v in plugin.vans.vans)))

    result = run(sc, on_step=on_step)
    driving = [s for s in seen if s[3]]
    assert driving, "the van never drove in SUMO"
    assert all(s[2] == 0 for s in driving)  # nothing at B while the van is on the way
    assert all(s[4] == 2 for s in driving)  # A gives down to its target: 5 - 2.5 -> 2
    arrived = max(s[0] for s in driving) + 1
    handling = 2 * Rebalancing().handling_s
    assert all(s[2] == 0 for s in seen if s[0] < arrived + handling - 1)
    assert any(s[2] == 2 for s in seen if s[0] <= arrived + handling + 1)
    rows = _rows(sc.output / "rebalancing.csv")
    assert next((r["van"], r["from"], r["to"], r["mode"], r["count"]) for r in rows) == \
        ("van0", "A", "B", "ebike", "2")
    assert float(rows[0]["distance_m"]) > 500  # the streets from x00 to x30
    summary = json.loads((sc.output / "summary.json").read_text())
    assert summary["rebalancing"]["vehicles_moved"]["ebike"] == 2
    assert summary["rebalancing"]["van_km"] == pytest.approx(
        sum(float(r["distance_m"]) for r in rows) / 1e3, abs=1e-3)
    assert result.summary.travellers == 1


def _brute(give, need, cost):
    """Every integer plan: the most vehicles moved, then the least driving."""
    g, t = sorted(give), sorted(need)
    best = None
    ranges = [range(min(give[a], need[b]) + 1) for a in g for b in t]
    for x in itertools.product(*ranges):
        flows = dict(zip(itertools.product(g, t), x, strict=True))
        if any(sum(flows[(a, b)] for b in t) > give[a] for a in g) or \
                any(sum(flows[(a, b)] for a in g) > need[b] for b in t):
            continue
        key = (-sum(x), sum(n * cost(a, b) for (a, b), n in flows.items()))
        best = key if best is None or key < best else best
    return -best[0], best[1]


@pytest.mark.parametrize("seed", range(12))
def test_optimal_moves_equal_a_brute_force_plan_on_four_hubs(seed):
    """Two givers and two takers of random sizes and driving times: the transport problem
    moves as many vehicles as the brute force and drives exactly as little; the greedy
    threshold plan moves no more and never drives less."""
    rng = random.Random(seed)
    xy = {h: (rng.uniform(0, 2000), rng.uniform(0, 2000)) for h in range(4)}

    def cost(a, b):
        return round(math.dist(xy[a], xy[b]) / 8.0)

    give = {0: rng.randint(1, 6), 1: rng.randint(1, 6)}
    need = {2: rng.randint(1, 6), 3: rng.randint(1, 6)}
    moved, driven = moves_cost(plan_moves("optimal", E, give, need, cost), cost)
    assert (moved, driven) == _brute(give, need, cost)
    g_moved, g_driven = moves_cost(plan_moves("threshold", E, give, need, cost), cost)
    assert g_moved <= moved and (g_moved < moved or g_driven >= driven)


def test_the_thresholds_give_and_take_to_the_target_fill():
    reb = Rebalancing(low=0.2, high=0.8, target=0.5)
    assert imbalance(9, 10, reb) == 4   # above 0.8: down to 5
    assert imbalance(7, 10, reb) == 0   # inside the band
    assert imbalance(1, 10, reb) == -4  # below 0.2: up to 5
    assert imbalance(-1.5, 10, reb) == -7  # expected short of zero: the stock-outs to come


def _hub_state(chargers, socs):
    params = mode_params({})
    hub = Hub("h", "e", 0.0, {E: HubMode(docks=10, soc=tuple(socs), charge_power_w=250.0,
                                         chargers=chargers)})
    return HubState([hub], params), params


def test_chargers_never_charge_more_than_k_and_the_rest_wait_in_arrival_order():
    state, _params = _hub_state(2, [0.1, 0.2, 1.0, 0.3, 0.4])
    ids = state.docked(0, E)
    for _step in range(400):
        before = {v: state.soc[v] for v in ids}
        on, waiting = state.charging(0, E)
        state.charge(60.0)
        gained = [v for v in ids if state.soc[v] > before[v]]
        assert len(gained) <= 2 and on == len(gained) and on + waiting == sum(
            s < 1 for s in before.values())
        # the first to arrive of those not yet full charge
        assert gained == [v for v in ids if before[v] < 1][:2]
    assert all(state.soc[v] == 1.0 for v in ids)


def test_a_closed_loop_with_chargers_writes_who_charges_and_waits(tmp_path):
    hubs = [{"id": "A", "edge": "x00", "pos": 60,
             "modes": {"ebike": {"vehicles": 4, "docks": 5, "soc": 0.3, "chargers": 1}}},
            {"id": "B", "edge": "x30", "pos": 100,
             "modes": {"ebike": {"vehicles": 0, "docks": 5}}}]
    sc = scenario(tmp_path, hubs=hubs, trips=[("r1", 1, "x00", "x30", 55, 120)],
                  policies={"reservation": "none", "charge_interval_s": 30,
                            "series_interval_s": 60})
    run(sc)
    rows = _rows(sc.output / "hub_series.csv")
    a = [r for r in rows if r["hub"] == "A"]
    assert a and all(int(r["charging"]) <= 1 for r in a)
    assert any(int(r["charge_waiting"]) >= 2 for r in a)


def test_expected_availability_avoids_a_hub_a_planned_pickup_empties_before_arrival(tmp_path):
    """A holds one e-bike. r1 plans to take it at about 190 s; r2, planning at 150 s, would
    reach A at about 208 s. Planning on the stock now, r2 walks to A and finds it empty (a
    stock-out the plan expected, so said in stockouts.csv); planning on the stock expected at
    arrival, r2 walks straight on, and arrives sooner than it did after the stock-out."""
    hubs = [{"id": "A", "edge": "x10", "pos": 100,
             "modes": {"ebike": {"vehicles": 1, "docks": 2}}},
            {"id": "Z", "edge": "y42", "pos": 150,
             "modes": {"ebike": {"vehicles": 0, "docks": 5}}}]
    trips = [("r1", 1, "x00", "-y43", 10, 100), ("r2", 150, "x10", "-y43", 180, 120)]
    out = {}
    for availability in ("now", "expected"):
        sc = scenario(tmp_path / availability, hubs=hubs, trips=trips,
                      router={"algorithm": "exact", "availability": availability})
        result = run(sc, on_step=lambda plugin, conn: plugin.check_invariants())
        out[availability] = (result.summary, ledger(sc), sc.output)
    now, expected = out["now"], out["expected"]
    assert now[0].stockouts == 1 and now[0].stockouts_expected_by_plan == 1
    row = _rows(now[2] / "stockouts.csv")[0]
    assert (row["traveller"], row["hub"], row["expected_by_plan"]) == ("r2", "A", "1")
    assert float(row["expected_vehicles"]) < 1
    assert expected[0].stockouts == 0 and not (expected[2] / "stockouts.csv").exists()
    assert expected[1]["r2"]["planned_modes"] == "walk"
    assert expected[1]["r1"]["realised_modes"] == now[1]["r1"]["realised_modes"]
    r2 = {k: float(v[1]["r2"]["end_s"]) for k, v in out.items()}
    assert r2["expected"] < r2["now"]


def test_the_outlook_counts_others_plans_holds_and_the_learned_flow():
    out = Outlook(decay_s=600.0)
    slot = (0, E)
    out.plan("a", [Planned(slot, 100.0, -1, False), Planned((1, E), 300.0, 1, False)])
    out.plan("b", [Planned(slot, 150.0, -1, True)])  # held: already off the available count
    assert out.vehicles(slot, 120.0, 0.0, 3) == 2
    assert out.vehicles(slot, 120.0, 0.0, 3, exclude="a") == 3
    assert out.docks(slot, 200.0, 0.0, 1) == 3  # both pickups free a dock
    out.done("a", slot, -1)
    assert out.vehicles(slot, 500.0, 0.0, 2) == 2
    out.event(slot, 0.0, -1)
    out.event(slot, 0.0, -1)
    assert out.flow(slot, 0.0) == pytest.approx(-2 / 600.0)
    assert out.vehicles(slot, 300.0, 0.0, 2) == pytest.approx(2 - 1.0)
    out.forget("a")
    out.forget("b")
    assert out.planned_before(slot, 1e9) == (0, 0, 0, 0)



def test_the_outlook_agrees_with_a_walk_over_every_plan_through_any_sequence():
    """Plans, replans, forgets and dones in a seeded random order (ties in time, several
    owners at a slot, a swap's pickup and return at one slot at one time): the counts by a time
    are those of summing every other owner's plans there by then."""
    rng = random.Random(5)
    out = Outlook(decay_s=0.0)
    plans: dict[str, list[Planned]] = {}
    slots = [(h, m) for h in range(3) for m in (E, Mode.ESCOOTER)]
    for _ in range(3000):
        owner = f"t{rng.randrange(12)}"
        r = rng.random()
        if r < 0.5:
            entries = [Planned(rng.choice(slots), float(rng.randrange(0, 600, 30)),
                               rng.choice((-2, -1, 1)), rng.random() < 0.3)
                       for _ in range(rng.randrange(1, 4))]
            out.plan(owner, entries)
            plans[owner] = list(entries)
        elif r < 0.65:
            out.forget(owner)
            plans.pop(owner, None)
        elif r < 0.8 and plans.get(owner):
            e = rng.choice(plans[owner])
            sign = -1 if e.delta < 0 else 1
            out.done(owner, e.slot, sign)
            mine = plans[owner]
            first = next(i for i, x in enumerate(mine)
                         if x.slot == e.slot and (x.delta > 0) == (sign > 0))
            del mine[first]
        slot, t = rng.choice(slots), float(rng.randrange(-30, 660, 15))
        exclude = rng.choice([None, owner, "t99"])
        want = [0, 0, 0, 0]
        for who, entries in plans.items():
            for e in entries:
                if who == exclude or e.slot != slot or e.time_s > t:
                    continue
                if e.delta < 0:
                    want[0] += 0 if e.held else -e.delta
                    want[1] -= e.delta
                else:
                    want[2] += e.delta
                    want[3] += 0 if e.held else e.delta
        assert out.planned_before(slot, t, exclude) == tuple(want)

@pytest.mark.parametrize(("doc", "field"), [
    ({"vans": 0}, "policies.rebalancing.vans"),
    ({"strategy": "magic"}, "policies.rebalancing.strategy"),
    ({"modes": ["ecar"]}, "policies.rebalancing.modes"),
    ({"low": 0.6, "target": 0.5}, "policies.rebalancing.target"),
    ({"van": 2}, "policies.rebalancing.van"),
    ("yes", "policies.rebalancing"),
])
def test_bad_rebalancing_settings_name_the_field(doc, field):
    with pytest.raises(ScenarioError) as err:
        parse_policies({"rebalancing": doc})
    assert err.value.field == field


def test_an_unknown_depot_is_refused_before_sumo_starts(tmp_path):
    sc = scenario(tmp_path, hubs=FULL_AND_EMPTY, trips=[("r1", 1, "x00", "x30", 55, 120)],
                  policies={"rebalancing": {**VAN, "depot": "nowhere"}})
    with pytest.raises(ScenarioError) as err:
        run(sc)
    assert err.value.field == "policies.rebalancing.depot" and err.value.value == "nowhere"
    assert not (sc.output / "trips.csv").exists()


def test_unknown_availability_is_refused(tmp_path):
    with pytest.raises(ScenarioError) as err:
        scenario(tmp_path, router={"availability": "psychic"})
    assert err.value.field == "router.availability"


def test_a_study_varies_vans_strategy_chargers_and_availability(tmp_path):
    """The operator's factors reach the cell's scenario: no vans for ``strategy: none`` or
    ``vans: 0``, the scenario's other van settings kept, chargers on every hub mode."""
    from ehubsim.study.evaluate import closed_scenario

    base = scenario(tmp_path / "base", hubs=FULL_AND_EMPTY,
                    trips=[("r1", 1, "x00", "x30", 55, 120)],
                    policies={"rebalancing": {**VAN, "capacity": 7}})
    levels = {"vans": 4, "strategy": "optimal", "availability": "expected", "chargers": 2}
    sc = closed_scenario(base.path, levels, 3, tmp_path / "cell")
    reb = sc.policies.rebalancing
    assert (reb.vans, reb.strategy, reb.capacity, sc.availability) == (4, "optimal", 7,
                                                                        "expected")
    from ehubsim.hubs import load_layout
    from ehubsim.network import Network

    hubs = load_layout(sc.hubs, Network(base.net_file))
    assert all(spec.chargers == 2 for h in hubs for spec in h.modes.values())
    for off in ({"strategy": "none"}, {"vans": 0}):
        assert closed_scenario(base.path, off, 3, tmp_path / "off").policies.rebalancing is None


def test_the_report_draws_the_vans_deliveries(tmp_path):
    from ehubsim.report import write_report

    sc = scenario(tmp_path, hubs=FULL_AND_EMPTY, trips=[("r1", 400, "x00", "x30", 55, 120)],
                  policies={"reservation": "none", "rebalancing": VAN})
    run(sc)
    files, _ = write_report(sc.output)
    assert sc.output / "report" / "rebalancing.png" in files
    from ehubsim.summary import RunSummary

    back = RunSummary.from_json(json.loads((sc.output / "summary.json").read_text()))
    assert back.rebalancing is not None and back.rebalancing.vehicles_moved["ebike"] == 2


def test_every_ledger_invariant_holds_with_every_operator_policy_on(tmp_path):
    """Vans with battery swaps on the threshold and the optimal plan, chargers, holds and plans
    on the stock expected: at every step the stock ledger (vans' loads counted) and the fleet
    (docked + ridden + in vans + lost) hold, and every traveller ends in one record."""
    import yaml

    from .conftest import ROOT

    layout = yaml.safe_load((ROOT / "tests" / "data" / "grid_hubs.yaml").read_text())["hubs"]
    for entry in layout:
        for spec in entry["modes"].values():
            spec["chargers"] = 1
    rng = random.Random(5)
    edges = ["x00", "x11", "x20", "x31", "y13", "-y43", "x33", "y02"]
    trips = [(f"t{n}", 1 + 20 * n, *rng.sample(edges, 2), 10, 20) for n in range(30)]
    for strategy in ("threshold", "optimal"):
        sc = scenario(tmp_path / strategy, hubs=layout, trips=trips,
                      router={"algorithm": "exact", "availability": "expected"},
                      policies={"reservation": "hold", "charge_interval_s": 30,
                                "rebalancing": {"vans": 2, "capacity": 2, "interval_s": 120,
                                                "strategy": strategy, "swap": True,
                                                "low": 0.3, "target": 0.3,
                                                "high": 0.5}})
        result = run(sc, on_step=lambda plugin, conn: plugin.check_invariants())
        rows = ledger(sc)
        assert sorted(rows) == sorted(t[0] for t in trips)
        assert result.summary.travellers == len(trips)
        assert result.summary.rebalancing is not None and result.summary.rebalancing.drives > 0


@pytest.mark.parametrize("algorithm", ["exact", "milp", "milp-reduced", "paper-on-foot",
                                       "paper-reduced"])  # not paper: it may dock nowhere
def test_every_router_plans_around_the_hub_modes_a_query_expects_short(algorithm):
    """Under ``HubState.expecting`` no algorithm picks up where no vehicle is expected, or docks
    where no dock is; the stock, its versions and the exact router's tables stay untouched,
    and after it every router plans as before."""
    from ehubsim.journey import Place
    from ehubsim.network import Network
    from ehubsim.preferences import Preferences
    from ehubsim.routing import make_router

    from .helpers import NET

    net = Network(NET)
    hubs_doc = [
        {"id": "A", "edge": "x00", "pos": 60, "modes": {"ebike": {"vehicles": 2, "docks": 4}}},
        {"id": "A2", "edge": "x01", "pos": 60, "modes": {"ebike": {"vehicles": 2, "docks": 4}}},
        {"id": "Z", "edge": "x30", "pos": 100, "modes": {"ebike": {"vehicles": 0, "docks": 4}}},
        {"id": "Z2", "edge": "x31", "pos": 100, "modes": {"ebike": {"vehicles": 0, "docks": 4}}}]
    from ehubsim.hubs import parse_hubs

    state = HubState(parse_hubs(hubs_doc, net), net.params)
    router = make_router(net, state, algorithm=algorithm)
    prefs = Preferences.build(alpha={"walk": 2.0}, ban=["ecar", "escooter"])
    o, d = Place("x00", 20.0), Place("x30", 150.0)

    def used(journey):
        return {(leg.hubs[0], leg.hubs[1]) for leg in journey.legs if leg.mode.is_vehicle}

    before = router.route(o, d, prefs)
    assert before.ok and used(before)
    (a, b), = used(before)
    changed = state.watch()
    with state.expecting({(state.index[a], E)}, {(state.index[b], E)}):
        masked = router.route(o, d, prefs)
    assert masked.ok
    assert all(x != a and y != b for x, y in used(masked))
    assert not changed[E]  # what is expected changes no hub's state
    after = router.route(o, d, prefs)
    assert used(after) == used(before) and after.cost == pytest.approx(before.cost)
    router.close()


def test_a_van_sumo_removes_on_the_way_loses_its_load_and_nothing_else(tmp_path):
    """SUMO takes the loaded van off the network mid-drive: at the next planning round its two
    e-bikes are lost (said so in the summary) and the fleet ledger holds at every step."""
    sc = scenario(tmp_path, hubs=FULL_AND_EMPTY, trips=[("r1", 900, "x00", "x30", 55, 120)],
                  policies={"reservation": "none", "rebalancing": VAN})
    removed = []

    def on_step(plugin, conn):
        plugin.check_invariants()
        for v in conn.vehicle.getIDList():
            if "_van" in v and not removed and conn.vehicle.getDistance(v) > 100:
                conn.vehicle.remove(v)
                removed.append(v)

    result = run(sc, on_step=on_step)
    assert removed
    assert result.summary.vehicles_lost == {"ebike": {"aboard a van SUMO removed": 2}}
    assert result.summary.rebalancing.vehicles_moved["ebike"] == 0


def test_a_hub_on_a_street_vans_may_not_drive_is_served_from_the_nearest_one(tmp_path):
    """x12 takes bikes, scooters and walkers only: the van stops on the nearest street it may
    (and its handling adds the walk to the docks and back), and still moves A's e-bikes."""
    hubs = [{"id": "A", "edge": "x12", "pos": 100, "modes": {"ebike": {"vehicles": 5,
                                                                      "docks": 5}}},
            FULL_AND_EMPTY[1]]
    sc = scenario(tmp_path, hubs=hubs, trips=[("r1", 900, "x00", "x30", 55, 120)],
                  policies={"reservation": "none", "rebalancing": VAN})
    seen = {}

    def on_step(plugin, conn):
        plugin.check_invariants()
        seen.setdefault("stops", plugin.vans.stops)

    result = run(sc, on_step=on_step)
    stop = seen["stops"][0]
    assert stop is not None and stop[0] != "x12" and stop[2] > 0
    rows = _rows(sc.output / "rebalancing.csv")
    assert (rows[0]["from"], rows[0]["to"], rows[0]["count"]) == ("A", "B", "2")
    assert result.summary.rebalancing.hubs_vans_cannot_reach == []

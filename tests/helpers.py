"""Helpers the test modules share: grid scenarios, layouts, cross-checks, the browser."""

from __future__ import annotations

import csv
import itertools
import json
import math
import shutil
import subprocess
from pathlib import Path

import yaml
from hypothesis import strategies as st

from ehubsim.journey import Place
from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.osm_edges import build_net
from ehubsim.preferences import Preferences
from ehubsim.routing import (
    MilpRouter,
    PaperRouter,
    ReducedMilpRouter,
    ReducedPaperRouter,
)
from ehubsim.scenario import load_scenario

from .conftest import ROOT

SCEN = ROOT / "tests" / "scenarios"


BIKES_ONLY = {"name": "biker", "share": 1.0, "ban": ["ecar", "escooter"]}


HUB_A = {"id": "A", "edge": "x00", "pos": 60,
         "modes": {"ebike": {"vehicles": 2, "docks": 2, "soc": [0.9, 0.9]}}}


HUB_B = {"id": "B", "edge": "x30", "pos": 100, "modes": {"ebike": {"vehicles": 0, "docks": 1}}}


HUB_C = {"id": "C", "edge": "x31", "pos": 100, "modes": {"ebike": {"vehicles": 0, "docks": 3}}}


TWO_RIDERS = [("r1", 1, "x00", "x30", 55, 120), ("r2", 2, "x00", "x30", 56, 120)]


ORIG, DEST = Place("e0", 300.0), Place("e2", 200.0)  #: the range net's ends


SOCS = st.sampled_from([0.06, 0.08, 0.12, 0.4, 1.0])


REL = 1e-6


ABS = 1e-6  #: seconds; costs near 0 (origin at a hub) compare absolutely


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


FEEDS = ROOT / "tests" / "data" / "gbfs"


COLS = ["u", "v", "key", "osmid", "oneway", "lanes", "name", "highway", "maxspeed", "reversed",
        "length", "ref", "geometry", "access"]


DATA = ROOT / "tests" / "data"


NET = ROOT / "tests" / "nets" / "grid.net.xml"


SMALL = {"hubs": [
    {"id": "west", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 1, "docks": 5}}},
    {"id": "middle", "edge": "x20", "pos": 100,
     "modes": {"ebike": {"vehicles": 0, "docks": 4},
               "escooter": {"vehicles": 2, "docks": 4, "soc": 0.7}}}]}


def scenario(tmp_path, *, hubs=None, trips=None, **over):
    """A grid scenario in tmp_path; ``hubs`` and ``trips`` replace the shipped ones."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    doc = yaml.safe_load((SCEN / "grid.yaml").read_text())
    doc["sumo"]["config"] = str(SCEN / "grid.sumocfg")
    doc["hubs"] = str(ROOT / "tests" / "data" / "grid_hubs.yaml")
    doc["demand"]["trips"] = str(SCEN / "grid_trips.csv")
    doc["output"] = str(tmp_path / "out")
    if hubs is not None:
        (tmp_path / "hubs.yaml").write_text(yaml.safe_dump({"hubs": hubs}))
        doc["hubs"] = str(tmp_path / "hubs.yaml")
    if trips is not None:
        with (tmp_path / "trips.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["id", "depart_s", "from_edge", "to_edge", "from_pos", "to_pos"])
            w.writerows(trips)
        doc["demand"]["trips"] = str(tmp_path / "trips.csv")
    for key, value in over.items():
        doc[key] = value
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc))
    return load_scenario(path)


def checked(plugin, conn):
    plugin.check_invariants()


def ledger(sc):
    with (sc.output / "trips.csv").open(newline="") as fh:
        return {r["traveller"]: r for r in csv.DictReader(fh)}


def dublin_scenario(tmp_path, end_s: float):
    """The Dublin scenario with 5 minutes of demand (2,400/h) through the 100 hubs."""
    doc = yaml.safe_load((ROOT / "sumo_scenarios/dublin_cc/scenario.yaml").read_text())
    base = ROOT / "sumo_scenarios" / "dublin_cc"
    doc["sumo"] = {"config": str(base / "dcc.sumocfg"), "end_s": end_s}
    doc["hubs"] = str(ROOT / "hub_layouts" / "dublin_bikes_100.yaml")
    doc["demand"] = {"od": str(base / "od_pairs.csv"),
                     "rates": [{"begin_s": 0, "end_s": 300, "per_hour": 2400}]}
    doc["output"] = str(tmp_path / "dublin")
    path = tmp_path / "dublin.yaml"
    path.write_text(yaml.safe_dump(doc))
    return load_scenario(path)


def range_layout(soc, docks_b=2):
    return [
        {"id": "hA", "edge": "e0", "pos": 400, "modes": {"ebike": {"vehicles": 1, "docks": 2,
                                                                    "soc": soc}}},
        {"id": "hB", "edge": "e2", "pos": 100, "modes": {"ebike": {"vehicles": 0,
                                                                    "docks": docks_b}}},
    ]


def random_place(net, rng):
    walk = [e for i, e in enumerate(net.edge_ids) if net.main_component[Mode.WALK][i]]
    e = str(rng.choice(walk))
    return Place(e, float(rng.uniform(0, net.length_m[net.edge_index[e]])))


def random_layout(net, rng, k):
    edges = [e for i, e in enumerate(net.edge_ids)
             if all(net.main_component[m][i] for m in Mode)]
    layout = []
    for n in range(k):
        modes = {}
        for m in ("ebike", "escooter", "ecar"):
            if rng.random() < 0.6:
                docks = int(rng.integers(0, 4))
                veh = int(rng.integers(0, docks + 1))
                modes[m] = {"vehicles": veh, "docks": docks,
                            "soc": [float(x) for x in rng.choice([0.06, 0.1, 0.3, 1.0], veh)]}
        if not modes:
            modes["ebike"] = {"vehicles": 1, "docks": 2, "soc": 0.5}
        e = edges[int(rng.integers(len(edges)))]
        pos = float(rng.uniform(0, net.length_m[net.edge_index[e]]))
        layout.append({"id": f"h{n}", "edge": e, "pos": pos, "modes": modes})
    return layout


@st.composite
def instances(draw, net):
    edges = [e for i, e in enumerate(net.edge_ids) if all(net.main_component[m][i] for m in Mode)]
    layout = []
    for n in range(draw(st.integers(1, 4))):
        modes = {}
        for m in draw(st.lists(st.sampled_from(["ebike", "escooter", "ecar"]), min_size=1,
                               max_size=3, unique=True)):
            docks = draw(st.integers(0, 3))
            veh = draw(st.integers(0, docks))
            modes[m] = {"vehicles": veh, "docks": docks, "soc": [draw(SOCS) for _ in range(veh)]}
        e = draw(st.sampled_from(edges))
        length = float(net.length_m[net.edge_index[e]])
        layout.append({"id": f"h{n}", "edge": e, "pos": draw(st.floats(0, length)),
                       "modes": modes})
    walk = [e for i, e in enumerate(net.edge_ids) if net.main_component[Mode.WALK][i]]
    o, d = draw(st.sampled_from(walk)), draw(st.sampled_from(walk))
    po = draw(st.floats(0, float(net.length_m[net.edge_index[o]])))
    pd = draw(st.floats(0, float(net.length_m[net.edge_index[d]])))
    prefs = Preferences({Mode.WALK: draw(st.sampled_from([1.0, 3.0])),
                         Mode.ECAR: draw(st.sampled_from([1.0, 2.0]))},
                        frozenset(draw(st.lists(st.sampled_from(list(Mode)[1:]), max_size=1))),
                        draw(st.integers(0, 4)))
    return layout, Place(o, po), Place(d, pd), prefs


def cross_check(net, hubs, state, exact, o, d, prefs, oracle=None):
    milp = MilpRouter(net, state)
    want = milp.route(o, d, prefs)
    got = exact.route(o, d, prefs)
    assert got.status is want.status
    if not want.ok:
        return want, []
    assert math.isclose(got.cost, want.cost, rel_tol=REL, abs_tol=ABS), (got.cost, want.cost)
    if oracle is not None:
        oracle.recompute(want, prefs, {h.id: h for h in hubs})
    heuristics = []
    for router in (ReducedPaperRouter(net, state, tables=exact.tables),
                   ReducedMilpRouter(net, state, tables=exact.tables),
                   PaperRouter(net, state, on_foot=True), PaperRouter(net, state)):
        j = router.route(o, d, prefs)
        assert not j.exact
        off_hub = j.ok and j.legs[-1].mode.is_vehicle
        assert not off_hub or router.name == "paper"  # only as published
        if j.ok:
            if not off_hub:  # a vehicle left at D is outside the model: it may cost less
                assert j.cost >= want.cost * (1 - REL) - ABS, (router.name, j.cost, want.cost)
            if oracle is not None:
                oracle.recompute(j, prefs, {h.id: h for h in hubs},
                                 off_hub=(d.edge, d.pos_m) if off_hub else None)
        heuristics.append(j)
    return want, heuristics


def render(page, profile):
    """Debian's headless Chromium loads the page; its DOM on stdout, console on stderr."""
    return subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={profile}", "--enable-logging=stderr",
         "--v=0", "--virtual-time-budget=5000", "--dump-dom", page.as_uri()],
        capture_output=True, text=True, timeout=120, check=False)


def net_through(points, path):
    """A street network with a 60 m east-west street centred on each point, the streets joined
    in a chain (both directions, sidewalks, all modes), built like the Dublin net: an
    osmnx-style edge list through netconvert. Each point lies mid-edge, as a station on a
    street does."""
    pts = sorted(set(points))
    nodes = []
    for lon, lat in pts:
        d = 30.0 / (111_320.0 * math.cos(math.radians(lat)))
        nodes += [(lon - d, lat), (lon + d, lat)]
    rows = []
    for n, (a, b) in enumerate(itertools.pairwise(nodes)):
        for u, v, p, q in ((n, n + 1, a, b), (n + 1, n, b, a)):
            rows.append({"u": u, "v": v, "key": 0, "osmid": 0, "oneway": "False", "lanes": "",
                         "name": "", "highway": "residential", "maxspeed": "", "reversed": "",
                         "length": "", "ref": "", "access": "",
                         "geometry": f"LINESTRING ({p[0]} {p[1]}, {q[0]} {q[1]})"})
    edges = path.with_suffix(".csv")
    with edges.open("w", newline="") as fh:
        w = csv.DictWriter(fh, COLS)
        w.writeheader()
        w.writerows(rows)
    return Network(build_net(edges, path))


def stations(version):
    doc = json.loads((FEEDS / version / "station_information.json").read_text())
    return [(s["lon"], s["lat"]) for s in doc["data"]["stations"]]


def write_study(tmp: Path, doc: dict, name="study.yaml") -> Path:
    (tmp / "small.yaml").write_text(yaml.safe_dump(SMALL))
    shutil.copy(DATA / "grid_hubs.yaml", tmp / "grid_hubs.yaml")
    path = tmp / name
    path.write_text(yaml.safe_dump(doc))
    return path


def od_file(tmp: Path) -> Path:
    """40 walkable pairs on the grid, so that a sample of 10 differs by seed."""
    edges = ["x00", "x11", "x20", "x31", "-y43", "x12", "x33", "x02"]
    rows = [f"p{n},{a},{b},5,7" for n, (a, b) in enumerate(
        (a, b) for a in edges for b in edges if a != b)][:40]
    path = tmp / "od.csv"
    path.write_text("id,from_edge,to_edge,from_pos,to_pos\n" + "\n".join(rows) + "\n")
    return path


def static_doc(tmp, **over):
    return {"kind": "static", "base": {"net": str(NET), "od": str(od_file(tmp)), "sample": 10},
            "factors": {"layout": ["grid_hubs.yaml", "small.yaml"], "algorithm": ["exact",
                                                                                    "paper"]},
            "seeds": 2, "baseline": {"layout": "grid_hubs", "algorithm": "exact"},
            "output": "out", **over}


def closed_doc(**over):
    return {"kind": "closed-loop", "base": str(ROOT / "tests" / "scenarios" / "grid.yaml"),
            "factors": {"layout": ["grid_hubs.yaml", "small.yaml"]}, "seeds": [3, 4],
            "baseline": {"layout": "grid_hubs"}, "output": "out", **over}


def grid_scenario(tmp: Path, **over) -> Path:
    """The grid scenario with its files in ``tmp`` (output ``out``)."""
    for src in (SCEN / "grid.sumocfg", SCEN / "grid_trips.csv"):
        shutil.copy(src, tmp / src.name)
    cfg = (tmp / "grid.sumocfg").read_text().replace("../nets/grid.net.xml", str(NET))
    (tmp / "grid.sumocfg").write_text(cfg)
    shutil.copy(DATA / "grid_hubs.yaml", tmp / "grid_hubs.yaml")
    doc = {"sumo": {"config": "grid.sumocfg", "end_s": 1800}, "hubs": "grid_hubs.yaml",
           "demand": {"trips": "grid_trips.csv"},
           "profiles": [{"name": "neutral", "share": 1.0, "alpha": {"walk": 2.0}}],
           "seed": 7, "output": "out", **over}
    path = tmp / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def stop_car(conn, edge: str, pos: float, duration_s: float) -> None:
    """A car that stands ``duration_s`` on the road lane (1) of a grid edge, front at ``pos``."""
    conn.route.add("blocked", [edge])
    conn.vehicle.add("blocker", "blocked", depart="now", departPos=str(pos - 1),
                     departLane="1")
    conn.vehicle.setStop("blocker", edge, pos=pos, laneIndex=1, duration=duration_s)


def expected_ids(sc):
    with sc.trips.open(newline="") as fh:
        return {r["id"] for r in csv.DictReader(fh)}

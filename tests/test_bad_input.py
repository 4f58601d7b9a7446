"""Bad input of every kind gets a typed error naming the file, the field and the value, before
SUMO starts, and the command line prints it in one line and exits 2 (never a traceback)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from ehubsim.cli import main
from ehubsim.errors import (
    InputError,
    LayoutError,
    NetworkError,
    ODError,
    ProfileError,
    ScenarioError,
)
from ehubsim.hubs import load_layout
from ehubsim.journey import Place, Status
from ehubsim.preferences import Preferences, load_profile
from ehubsim.routing import make_router
from ehubsim.runner import run
from ehubsim.scenario import load_scenario

from .conftest import ROOT, build

SCEN = ROOT / "tests" / "scenarios"
DATA = ROOT / "tests" / "data"
NET = ROOT / "tests" / "nets" / "grid.net.xml"
NOT_UTF8 = b"id,from_edge\n\xff\xfe caf\xe9\n"
BINARY = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"
BOMB = "a: &a [x, x]\nb: &b [*a, *a]\nc: &c [*b, *b]\nhubs: [*c]\n"


class NoSumo:
    @staticmethod
    def start(cmd):
        raise AssertionError("SUMO started before the input was validated")


def copy_inputs(tmp: Path) -> dict:
    """The grid scenario with every input copied into ``tmp``; returns its YAML document."""
    for src in (SCEN / "grid.sumocfg", SCEN / "grid_trips.csv", DATA / "grid_hubs.yaml",
                DATA / "grid_od.csv"):
        shutil.copy(src, tmp / src.name)
    cfg = (tmp / "grid.sumocfg").read_text().replace("../nets/grid.net.xml", str(NET))
    (tmp / "grid.sumocfg").write_text(cfg)
    return {"sumo": {"config": "grid.sumocfg", "end_s": 1800}, "hubs": "grid_hubs.yaml",
            "demand": {"trips": "grid_trips.csv"},
            "profiles": [{"name": "neutral", "share": 1.0}], "seed": 7, "output": "out"}


def write(path: Path, content) -> Path:
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content if isinstance(content, str) else yaml.safe_dump(content))
    return path


# Each case: (id, how to spoil the copied inputs: f(tmp, doc) -> None, error, field, value)
# ``field`` and ``value`` are substrings the error must carry; the file is checked too.
def _set(**changes):
    def f(tmp, doc):
        doc.update(changes)
    return f


def _file(name, content):
    def f(tmp, doc):
        write(tmp / name, content)
    return f


def _trips(text):
    return _file("grid_trips.csv", text)


def _layout(hubs):
    return _file("grid_hubs.yaml", {"hubs": hubs})


def _modes(**kw):
    return _set(modes=kw)


HUB = {"id": "h", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 1, "docks": 2}}}
HEADER = "id,depart_s,from_edge,to_edge\n"

CASES = [
    ("scenario not UTF-8", _file("s.yaml", NOT_UTF8), ScenarioError, "(contents)", "0xff"),
    ("scenario binary", _file("s.yaml", BINARY), ScenarioError, "(contents)", "NUL"),
    ("scenario alias bomb", _file("s.yaml", BOMB), ScenarioError, "(line 1)", "&a"),
    ("scenario not YAML", _file("s.yaml", "sumo: [unclosed\n"), ScenarioError, "(line", ""),
    ("scenario empty", _file("s.yaml", "# nothing\n"), ScenarioError, "(contents)", ""),
    ("scenario over 20 MB", _file("s.yaml", "#" * (21 << 20) + "\n"), ScenarioError,
     "(size)", "22020097"),
    ("layout not UTF-8", _file("grid_hubs.yaml", NOT_UTF8), LayoutError, "(contents)", "0xff"),
    ("layout binary", _file("grid_hubs.yaml", BINARY), LayoutError, "(contents)", "NUL"),
    ("layout alias bomb", _file("grid_hubs.yaml", BOMB), LayoutError, "(line 1)", "&a"),
    ("vehicles 1e12", _layout([{**HUB, "modes": {"ebike": {"vehicles": 10**12,
                                                           "docks": 10**12}}}]),
     LayoutError, "hubs[h].modes.ebike.vehicles", "1000000000000"),
    ("docks over the bound", _layout([{**HUB, "modes": {"ebike": {"vehicles": 1,
                                                                  "docks": 10**6}}}]),
     LayoutError, "hubs[h].modes.ebike.docks", "1000000"),
    ("hub id a list", _layout([{**HUB, "id": ["a", "b"]}]), LayoutError, "hubs[0].id", "a"),
    ("hub id a mapping", _layout([{**HUB, "id": {"a": 1}}]), LayoutError, "hubs[0].id", "a"),
    ("hub snapped 14,000 km away", _layout([{"id": "far", "x": 1e7, "y": 1e7,
                                             "modes": HUB["modes"]}]),
     LayoutError, "hubs[far].x", "10000000"),
    ("hub pos infinite", _layout([{**HUB, "pos": float("inf")}]), LayoutError, "hubs[h].pos",
     "inf"),
    ("layout snap limit negative", _file("grid_hubs.yaml", {"hubs": [HUB], "snap_limit_m": -5}),
     LayoutError, "snap_limit_m", "-5"),
    ("trips not UTF-8", _trips(NOT_UTF8), ScenarioError, "(contents)", "0xff"),
    ("trips binary", _trips(BINARY), ScenarioError, "(contents)", "NUL"),
    ("trips only a header", _trips(HEADER), ScenarioError, "rows", "0"),
    ("trip id repeated", _trips(HEADER + "a,1,x00,x33\nb,2,x00,x33\na,3,x00,x33\n"),
     ScenarioError, "line 4: id", "a"),
    ("trip depart NaN", _trips(HEADER + "a,nan,x00,x33\n"), ScenarioError, "line 2: depart_s",
     "nan"),
    ("trip depart inf", _trips(HEADER + "a,inf,x00,x33\n"), ScenarioError,
     "line 2: depart_s", "inf"),
    ("trip depart a word", _trips(HEADER + "a,soon,x00,x33\n"), ScenarioError,
     "line 2: depart_s", "soon"),
    ("trip without id", _trips(HEADER + ",1,x00,x33\n"), ScenarioError, "line 2: id", ""),
    ("trips missing a column", _trips("id,from_edge,to_edge\na,x00,x33\n"), ScenarioError,
     "header", "from_edge"),
    ("trip unknown profile", _trips("id,depart_s,from_edge,to_edge,profile\na,1,x00,x33,zz\n"),
     ScenarioError, "line 2: profile", "zz"),
    ("sumo.args unknown option", _set(sumo={"config": "grid.sumocfg",
                                            "args": ["--no-such-option"]}),
     ScenarioError, "sumo.args", "--no-such-option"),
    ("sumo.args bad value", _set(sumo={"config": "grid.sumocfg",
                                       "args": ["--step-length", "fast"]}),
     ScenarioError, "sumo.args", "fast"),
    ("sumocfg end a word", lambda tmp, doc: (doc["sumo"].pop("end_s"), write(
        tmp / "grid.sumocfg", (tmp / "grid.sumocfg").read_text().replace(
            '<end value="1800"/>', '<end value="soon"/>'))), ScenarioError, "time.end", "soon"),
    ("sumocfg end without value", lambda tmp, doc: (doc["sumo"].pop("end_s"), write(
        tmp / "grid.sumocfg", (tmp / "grid.sumocfg").read_text().replace(
            '<end value="1800"/>', '<end/>'))), ScenarioError, "time.end", "(no value)"),
    ("sumocfg binary", _file("grid.sumocfg", BINARY), ScenarioError, "(contents)", "NUL"),
    ("battery 0", _modes(ebike={"battery_wh": 0}), ScenarioError, "modes.ebike.battery_wh", "0"),
    ("energy 0", _modes(escooter={"energy_wh_per_km": 0}), ScenarioError,
     "modes.escooter.energy_wh_per_km", "0"),
    ("vclass unknown", _modes(ecar={"vclass": "spaceship"}), ScenarioError,
     "modes.ecar.vclass", "spaceship"),
    ("speed a bool", _modes(ebike={"speed_mps": True}), ScenarioError, "modes.ebike.speed_mps",
     "True"),
    ("rate 1e12 per hour", _set(demand={"od": "grid_od.csv", "rates": [
        {"begin_s": 0, "end_s": 60, "per_hour": 1e12}]}), ScenarioError,
     "demand.rates[0].per_hour", "1000000000000"),
    ("end_s NaN", _set(sumo={"config": "grid.sumocfg", "end_s": float("nan")}), ScenarioError,
     "sumo.end_s", "nan"),
    ("strict not a bool", _set(strict="yes"), ScenarioError, "strict", "yes"),
    ("seed beyond SUMO's", _set(seed=2**40), ScenarioError, "seed", "1099511627776"),
    ("max_transitions 1000", _set(profiles=[{"name": "n", "share": 1.0,
                                             "max_transitions": 1000}]), ScenarioError,
     "profiles[0].max_transitions", "1000"),
    ("output is a file", lambda tmp, doc: (write(tmp / "taken", "x"), doc.update(
        output="taken")), ScenarioError, "output", "taken"),
    ("output under a file", lambda tmp, doc: (write(tmp / "taken", "x"), doc.update(
        output="taken/sub")), ScenarioError, "output", "taken"),
    ("output overwrites the trips", lambda tmp, doc: (write(tmp / "trips.csv", (
        tmp / "grid_trips.csv").read_text()), doc.update(output=".", demand={
            "trips": "trips.csv"})), ScenarioError, "output", "trips.csv"),
    ("gui without a display", lambda tmp, doc: doc["sumo"].update(gui=True), ScenarioError,
     "sumo.gui", "True"),
    ("O-D file not UTF-8", lambda tmp, doc: (write(tmp / "grid_od.csv", NOT_UTF8), doc.update(
        demand={"od": "grid_od.csv", "rates": [{"begin_s": 0, "end_s": 60, "per_hour": 60}]})),
     ODError, "(contents)", "0xff"),
    ("no O-D pair walkable", lambda tmp, doc: (write(
        tmp / "grid_od.csv", "id,from_edge,to_edge\n1,nope,x00\n"), doc.update(
        demand={"od": "grid_od.csv", "rates": [{"begin_s": 0, "end_s": 60, "per_hour": 60}]})),
     ScenarioError, "demand.od", "1"),
    ("strict and one O-D pair not walkable", lambda tmp, doc: doc.update(
        strict=True, demand={"od": "grid_od.csv", "rates": [
            {"begin_s": 0, "end_s": 60, "per_hour": 60}]}), ScenarioError, "line 4", "bad"),
]


@pytest.mark.parametrize(("what", "spoil", "error", "field", "value"), CASES,
                         ids=[c[0] for c in CASES])
def test_bad_input_names_file_field_and_value(tmp_path, monkeypatch, what, spoil, error,
                                              field, value):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    doc = copy_inputs(tmp_path)
    scenario = tmp_path / "s.yaml"
    write(scenario, doc)
    spoil(tmp_path, doc)
    if not what.startswith("scenario"):
        write(scenario, doc)
    with pytest.raises(error) as err:
        run(load_scenario(scenario), conn=NoSumo)
    e = err.value
    assert (e.file and Path(e.file).is_relative_to(tmp_path)) or e.file == str(NET), e.file
    assert e.field is not None and field in str(e.field), (e.field, str(e))
    assert e.value is not None and value in str(e.value), (e.value, str(e))
    assert main(["run", str(scenario), "--no-progress"]) == 2  # one line, no traceback


def test_the_command_line_prints_one_line_and_exits_2(tmp_path, capsys):
    bad = write(tmp_path / "hubs.yaml", NOT_UTF8)
    code = main(["route", str(NET), "--hubs", str(bad), "--od", str(DATA / "grid_od.csv")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err
    assert str(bad) in err and "(contents)" in err and "0xff" in err


def test_a_utf8_bom_is_accepted_everywhere(tmp_path, grid_net):
    bom = "\ufeff"
    od = write(tmp_path / "od.csv", bom + (DATA / "grid_od.csv").read_text())
    layout = write(tmp_path / "hubs.yaml", bom + (DATA / "grid_hubs.yaml").read_text())
    profile = write(tmp_path / "p.yaml", bom + "alpha: {walk: 2.0}\n")
    assert len(load_layout(layout, grid_net)) == 3
    from ehubsim.modes import Mode

    assert load_profile(profile).factor(Mode.WALK) == 2.0
    from ehubsim.demand import read_od

    assert [p.id for p in read_od(od, grid_net)] == ["long", "short", "bad"]


@pytest.mark.parametrize(("content", "where"), [(NOT_UTF8, "(contents)"), (BINARY, "(contents)"),
                                                (BOMB, "(line 1)")])
def test_a_bad_profile_file_is_a_profile_error(tmp_path, content, where):
    with pytest.raises(ProfileError) as err:
        load_profile(write(tmp_path / "p.yaml", content))
    assert err.value.field == where and err.value.file == str(tmp_path / "p.yaml")


def test_a_binary_net_is_a_network_error(tmp_path):
    from ehubsim.network import Network

    with pytest.raises(NetworkError) as err:
        Network(write(tmp_path / "x.net.xml", BINARY))
    assert err.value.field == "(contents)" and err.value.value


@pytest.mark.parametrize(("args", "why"), [
    (["--out", "{tmp}"], "is a folder"),
    (["--out", "{od}"], "would write over the input"),
])
def test_route_out_must_be_a_new_file(tmp_path, capsys, args, why):
    od = shutil.copy(DATA / "grid_od.csv", tmp_path / "od.csv")
    args = [a.format(tmp=tmp_path, od=od) for a in args]
    code = main(["route", str(NET), "--hubs", str(DATA / "grid_hubs.yaml"), "--od", str(od),
                 *args])
    err = capsys.readouterr().err
    assert code == 2 and why in err and "--out" in err and "Traceback" not in err


def test_route_out_into_a_missing_folder_makes_it(tmp_path):
    out = tmp_path / "new" / "deeper" / "r.jsonl"
    assert main(["route", str(NET), "--hubs", str(DATA / "grid_hubs.yaml"), "--od",
                 str(DATA / "grid_od.csv"), "--out", str(out)]) == 0
    assert len(out.read_text().splitlines()) == 3


@pytest.mark.parametrize("algorithm", ["exact", "milp", "milp-reduced", "paper", "paper-on-foot"])
@pytest.mark.parametrize(("origin", "why"), [
    (Place("no-such-edge", 1.0), "unknown origin edge"),
    (Place("x00", 1e6), "outside edge"),
    (Place("x00", -1.0), "outside edge"),
    (Place("x00", float("nan")), "outside edge"),
])
def test_routers_check_their_places(grid_net, algorithm, origin, why):
    _, _, router = build(grid_net, [HUB], algorithm)
    j = router.route(origin, Place("x33", 5.0), Preferences())
    assert j.status is Status.INVALID and why in j.reason and not j.legs


def test_routers_refuse_an_edge_without_walking(dublin_net):
    from ehubsim.hubs import HubState
    from ehubsim.modes import Mode

    net = dublin_net
    car_only = next(e for i, e in enumerate(net.edge_ids) if not net.allows[Mode.WALK][i])
    walk = next(e for i, e in enumerate(net.edge_ids) if net.main_component[Mode.WALK][i])
    router = make_router(net, HubState([], net.params))
    j = router.route(Place(car_only, 1.0), Place(walk, 1.0), Preferences())
    assert j.status is Status.INVALID and "does not allow walk" in j.reason


def test_every_error_is_an_input_error():
    for cls in (LayoutError, ODError, ProfileError, ScenarioError, NetworkError):
        assert issubclass(cls, InputError)


def test_route_refuses_a_solver_for_a_router_without_one(capsys):
    code = main(["route", str(NET), "--hubs", str(DATA / "grid_hubs.yaml"), "--od",
                 str(DATA / "grid_od.csv"), "--solver", "cbc"])
    err = capsys.readouterr().err
    assert code == 2 and "milp algorithm only" in err and "Traceback" not in err

"""``ehubsim route`` end to end on a shipped test net."""

from __future__ import annotations

import json

import yaml

from ehubsim.cli import main
from ehubsim.preferences import Preferences

from .conftest import NETS, ROOT


def test_route_cli_writes_one_line_per_od(tmp_path, grid_net, grid_oracle):
    layout = tmp_path / "hubs.yaml"
    layout.write_text(yaml.safe_dump({"hubs": [
        {"id": "a", "edge": "x00", "pos": 20, "modes": {"ebike": {"vehicles": 2, "docks": 4}}},
        {"id": "b", "edge": "-y43", "pos": 20, "modes": {"ebike": {"vehicles": 0, "docks": 4}}},
    ]}))
    od = tmp_path / "od.csv"
    od.write_text("id,from_edge,to_edge,from_pos,to_pos\n"
                  "t1,x00,-y43,10,10\n"
                  "t2,nope,-y43,,\n"
                  "t3,x11,x11,5,5\n"
                  "t4,x11,x12,,\n")
    out = tmp_path / "out.jsonl"
    profile = tmp_path / "p.yaml"
    profile.write_text(yaml.safe_dump({"alpha": {"walk": 2.0}, "max_transitions": 3}))
    rc = main(["route", str(NETS / "grid.net.xml"), "--hubs", str(layout), "--od", str(od),
               "--profile", str(profile), "--out", str(out)])
    assert rc == 0
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["id"] for r in rows] == ["t1", "t2", "t3", "t4"]
    assert [r["status"] for r in rows] == ["ok", "invalid", "invalid", "ok"]
    assert "unknown from edge" in rows[1]["reason"]
    assert "origin equals destination" in rows[2]["reason"]
    t1 = rows[0]
    assert t1["modes"] == ["walk", "ebike", "walk"] and t1["transitions"] == 2
    assert {"id", "status", "cost", "travel_time_s", "transitions", "modes", "legs",
            "solve_ms"} <= set(t1)
    assert {"mode", "from_edge", "to_edge", "edges", "from_hub", "to_hub", "distance_m",
            "time_s", "energy_wh"} <= set(t1["legs"][1])
    # the CLI's answer is the brute-force optimum for the profile it read
    from ehubsim.hubs import load_layout

    from .conftest import HubState, stock_of
    hubs = load_layout(layout, grid_net)
    prefs = Preferences.build(alpha={"walk": 2.0}, max_transitions=3)
    want = grid_oracle.optimum(hubs, stock_of(HubState(hubs, grid_net.params)),
                               ("x00", 10.0), ("-y43", 10.0), prefs)
    assert abs(t1["cost"] - want) < 1e-3


def test_bad_layout_is_an_error_exit(tmp_path, capsys):
    layout = tmp_path / "hubs.yaml"
    layout.write_text("hubs:\n  - id: a\n    edge: nope\n"
                      "    modes: {ebike: {vehicles: 1, docks: 1}}\n")
    od = tmp_path / "od.csv"
    od.write_text("id,from_edge,to_edge\nt1,x00,x11\n")
    rc = main(["route", str(NETS / "grid.net.xml"), "--hubs", str(layout), "--od", str(od)])
    assert rc == 2
    err = capsys.readouterr().err
    assert "unknown edge" in err and "hubs[a].edge" in err and "nope" in err


def test_the_readme_example_runs(tmp_path):

    out = tmp_path / "grid.jsonl"
    data = ROOT / "tests" / "data"
    rc = main(["route", str(NETS / "grid.net.xml"), "--hubs", str(data / "grid_hubs.yaml"),
               "--od", str(data / "grid_od.csv"), "--alpha", "walk=2", "--out", str(out)])
    assert rc == 0
    rows = {r["id"]: r for r in map(json.loads, out.read_text().splitlines())}
    assert rows["long"]["status"] == "ok" and rows["long"]["transitions"] >= 2
    assert rows["bad"]["status"] == "invalid"


def test_the_readme_python_example_runs(tmp_path, monkeypatch):
    """The README's 'From Python' example, as written, routes a pair and runs a scenario."""
    text = (ROOT / "README.md").read_text()
    lines = []
    for line in text.split("## From Python", 1)[1].splitlines()[1:]:
        if line and not line.startswith("    "):
            if lines:
                break
            continue
        lines.append(line[4:])
    code = "\n".join(lines)
    assert "make_router" in code and "run(" in code
    monkeypatch.chdir(ROOT)
    shown = []
    exec(compile(code, "README.md", "exec"), {"print": lambda *a: shown.append(a)})
    (status, cost, modes), (rate, statuses) = shown
    assert str(status) == "ok" and cost > 0 and modes[0] == modes[-1] == "walk"
    assert rate == 1.0 and statuses == ["completed"] * 4


def test_milp_output_is_json_lines_only(capfd):
    """HiGHS writes a banner to file descriptor 1 when created; it must not reach stdout."""
    data = ROOT / "tests" / "data"
    rc = main(["route", str(NETS / "grid.net.xml"), "--hubs", str(data / "grid_hubs.yaml"),
               "--od", str(data / "grid_od.csv"), "--algorithm", "milp"])
    out = capfd.readouterr().out
    assert rc == 0 and out
    rows = [json.loads(line) for line in out.splitlines()]  # every line is JSON
    assert [r["algorithm"] for r in rows] == ["milp"] * 3


def test_an_internal_error_is_one_line_and_exit_1(tmp_path, monkeypatch, capsys):
    import pytest

    from ehubsim.loop import EhubPlugin
    from ehubsim.scenario import load_scenario

    from .helpers import scenario

    path = scenario(tmp_path).path
    monkeypatch.setattr(EhubPlugin, "_series", lambda *a, **k: 1 / 0)
    assert main(["run", str(path), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "ZeroDivisionError" in err and "Traceback" not in err
    with pytest.raises(ZeroDivisionError):  # -v shows the traceback
        main(["-v", "run", str(path), "--no-progress"])
    summary = json.loads((load_scenario(path).output / "summary.json").read_text())
    assert summary["outcome"] == "error" and "ZeroDivisionError" in summary["reason"]


def test_sumo_is_found_the_way_sumolib_finds_it(monkeypatch):
    from pathlib import Path

    from ehubsim.sumo_bridge import sumo_command

    monkeypatch.setenv("PATH", "/nonexistent")  # a venv that is not activated
    cmd = sumo_command(Path("x.sumocfg"), end_s=10, seed=3)
    assert Path(cmd[0]).is_absolute() and Path(cmd[0]).name == "sumo"
    assert cmd[1:] == ["-c", "x.sumocfg", "--end", "10", "--seed", "3"]

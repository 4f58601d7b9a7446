"""``ehubsim init`` then ``ehubsim run`` on nets the project was not built around: a netgenerate
grid, a spider web, and a grid under traffic lights with crossings and walking areas (each net
built here by the netgenerate command beside it)."""

from __future__ import annotations

import csv
import json
import re
import subprocess
import xml.etree.ElementTree as ET

import pytest
import sumolib
import yaml

from ehubsim.cli import main
from ehubsim.network import Network
from ehubsim.study import load_study

from .helpers import CHROMIUM, render

NETS = {  # name: (netgenerate arguments, the pedestrian model init must choose)
    "grid": (["--grid", "--grid.number", "4", "--grid.length", "180"], "nonInteracting"),
    "spider": (["--spider", "--spider.arm-number", "5", "--spider.circle-number", "3",
                "--spider.space-radius", "150"], "nonInteracting"),
    "signals": (["--grid", "--grid.number", "4", "--grid.length", "200", "--crossings.guess",
                 "--walkingareas", "-j", "traffic_light"], "striping"),
}


def netgenerate(tmp_path, name: str):
    args, _ = NETS[name]
    out = tmp_path / f"{name}.net.xml"
    subprocess.run([sumolib.checkBinary("netgenerate"), *args, "--sidewalks.guess",
                    "--no-warnings", "--seed", "1", "-o", str(out)], check=True,
                   capture_output=True)
    return out


@pytest.mark.parametrize("name", list(NETS))
def test_init_writes_a_scenario_that_runs_to_completion(tmp_path, name, capsys):
    net = netgenerate(tmp_path, name)
    folder = tmp_path / "city"
    assert main(["init", str(net), "-o", str(folder), "--hubs", "4", "--demand", "240",
                 "--background", "120", "--pairs", "60", "--seed", "5"]) == 0
    assert "next: ehubsim run" in capsys.readouterr().out
    cfg = ET.parse(folder / "scenario.sumocfg").getroot()
    model = cfg.find("processing/pedestrian.model").get("value")
    assert model == NETS[name][1]
    routes = ET.parse(folder / "background.rou.xml").getroot()
    assert len(routes.findall("vehicle")) > 50  # ~120 an hour, only the ones that route
    for k in (2, 4):
        hubs = yaml.safe_load((folder / f"hubs_{k}.yaml").read_text())["hubs"]
        assert len(hubs) == k
    with (folder / "od_pairs.csv").open() as fh:
        assert len(list(csv.DictReader(fh))) == 60
    study = load_study(folder / "study.yaml")
    assert len(study.cells) == 2 and study.kind == "closed-loop"

    assert main(["run", str(folder / "scenario.yaml"), "--end-s", "1200", "--no-progress"]) == 0
    out = folder / "out" / "run"
    summary = json.loads((out / "summary.json").read_text())
    with (out / "trips.csv").open() as fh:
        trips = list(csv.DictReader(fh))
    assert len(trips) == summary["travellers"] > 30  # one final record each
    assert len({t["traveller"] for t in trips}) == len(trips)
    done = [t for t in trips if t["status"] == "completed"]
    early = [t for t in trips if float(t["spawn_s"]) < 600]  # trips take 2-10 min here
    assert sum(t["status"] == "completed" for t in early) >= 0.95 * len(early)
    assert any(t["realised_modes"] != "walk" for t in done)  # someone rode from a hub


def test_init_refuses_a_folder_that_holds_anything(tmp_path, capsys):
    net = netgenerate(tmp_path, "grid")
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("keep me")
    assert main(["init", str(net), "-o", str(folder)]) == 2
    assert "new or empty folder" in capsys.readouterr().err
    assert [p.name for p in folder.iterdir()] == ["notes.txt"]
    assert main(["init", str(net), "-o", str(tmp_path / "x"), "--hubs", "1"]) == 2
    assert "--hubs" in capsys.readouterr().err


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (apt-get "
                    "install chromium; .ci/run installs it)")
def test_the_map_of_a_net_without_projection_draws_its_streets_in_x_y(tmp_path):
    """netgenerate's nets have no projection: the map is drawn in the net's metres, every
    edge a street, the rides along the streets of their routes."""
    net = netgenerate(tmp_path, "signals")
    folder = tmp_path / "city"
    assert main(["init", str(net), "-o", str(folder), "--hubs", "4", "--demand", "300",
                 "--background", "60", "--pairs", "60"]) == 0
    assert main(["run", str(folder / "scenario.yaml"), "--end-s", "900", "--no-progress",
                 "--report"]) == 0
    done = render(folder / "out" / "run" / "report" / "map.html", tmp_path / "profile")
    dom = done.stdout
    assert "<title>ehubsim: 4 hubs</title>" in dom  # the page's script ran to its end
    assert len(re.findall(r'class="ehub-street"', dom)) == Network(net).n_edges
    assert len(re.findall(r'class="ehub-ride leaflet-interactive"', dom)) > 0
    assert "L.CRS.Simple" in (folder / "out" / "run" / "report" / "map.html").read_text()
    assert not [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln]

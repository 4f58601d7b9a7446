"""Frictions a new user met on a net the project was not built around: numpy's warnings, sites
off the street, silence on a net without sidewalks, options that swallowed the net."""

from __future__ import annotations

import csv
import subprocess
import warnings

import pytest
import sumolib

from ehubsim.cli import main
from ehubsim.hubs import HubState, parse_hubs
from ehubsim.network import Network
from ehubsim.routing.tables import HubTables

from .helpers import DATA, NET

# a one-way triangle of streets and a footway that netconvert lists first (its id sorts first):
# every hub's far side is missing, and edge 0 takes no vehicle
NODES = """<nodes>
  <node id="n0" x="0" y="0"/><node id="n1" x="100" y="0"/><node id="n2" x="200" y="0"/>
  <node id="n3" x="100" y="100"/>
</nodes>"""
EDGES = """<edges>
  <edge id="-0foot" from="n3" to="n1" numLanes="1" speed="2" allow="pedestrian"/>
  <edge id="r1" from="n0" to="n1" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="r2" from="n1" to="n2" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="r3" from="n2" to="n0" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
</edges>"""
CURVED = """<edges>
  <edge id="arc" from="n0" to="n2" numLanes="1" speed="13.89" sidewalkWidth="2.0"
        shape="0,0 100,80 200,0"/>
</edges>"""
NO_SIDEWALKS = """<edges>
  <edge id="road" from="n0" to="n2" numLanes="1" speed="13.89" allow="passenger"/>
</edges>"""


def _net(tmp_path, edges: str) -> str:
    """netconvert -n nodes -e edges -o net (the sources are the test's own)."""
    (tmp_path / "n.nod.xml").write_text(NODES)
    (tmp_path / "n.edg.xml").write_text(edges)
    out = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "n.nod.xml"), "-e",
                    str(tmp_path / "n.edg.xml"), "-o", str(out)], check=True,
                   capture_output=True)
    return str(out)


def test_hub_tables_on_one_way_streets_beside_a_footway_raise_no_numpy_warning(tmp_path):
    """Sides that do not exist were priced as inf - inf (RuntimeWarning: invalid value
    encountered in subtract, on nearly every command on a foreign net)."""
    net = Network(_net(tmp_path, EDGES))
    assert net.edge_ids[0] == "-0foot"
    hubs = parse_hubs([{"id": h, "edge": e, "pos": 50, "modes": {"ebike": {"vehicles": 1,
                                                                           "docks": 2}}}
                       for h, e in (("h", "r1"), ("g", "r2"))], net)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tables = HubTables(net, HubState(hubs, net.params))
    assert 0 < tables.ride[next(iter(tables.ride))].T[0, 1] < float("inf")


def test_sites_stand_on_the_street_not_on_the_chord_of_its_ends(tmp_path, capsys):
    path = _net(tmp_path, CURVED)
    out = tmp_path / "sites.csv"
    assert main(["sites", path, "-o", str(out)]) == 0
    with out.open() as fh:
        rows = {r["edge"]: r for r in csv.DictReader(fh)}
    # halfway along the arc (0,0)-(100,80)-(200,0) is its top, 80 m off the chord's midpoint
    # (within the lanes' offset from the drawn shape)
    assert float(rows["arc"]["x"]) == pytest.approx(100, abs=1)
    assert float(rows["arc"]["y"]) == pytest.approx(80, abs=5)
    # a layout from these points snaps within the 50 m limit
    hubs = parse_hubs([{"id": "s", "x": float(rows["arc"]["x"]), "y": float(rows["arc"]["y"]),
                        "modes": {"ebike": {"vehicles": 1, "docks": 1}}}], Network(path))
    assert hubs[0].edge == "arc"


def test_sites_on_a_net_without_sidewalks_say_why_nothing_qualifies(tmp_path, capsys):
    assert main(["sites", _net(tmp_path, NO_SIDEWALKS)]) == 0
    err = capsys.readouterr().err
    assert "0 of 1 edges" in err and "hint: no edge of the net takes pedestrians" in err
    assert "--sidewalks.guess" in err


def test_ban_and_alpha_take_one_value_a_flag_and_never_swallow_the_net(tmp_path):
    """``route --hubs H --od O --ban ecar NET`` took NET for a mode; now a flag takes one value
    (comma-separated, or the flag again) and NET stays the net."""
    out = tmp_path / "r.jsonl"
    assert main(["route", "--hubs", str(DATA / "grid_hubs.yaml"), "--od",
                 str(DATA / "grid_od.csv"), "--ban", "ecar,escooter", "--alpha", "walk=2",
                 "--ban", "ebike", str(NET), "--out", str(out)]) == 0
    import json

    legs = [leg for line in out.read_text().splitlines()
            for leg in json.loads(line).get("legs", [])]
    assert legs and all(leg["mode"] == "walk" for leg in legs)  # every vehicle banned


def test_od_sample_fits_its_default_bands_to_the_net_and_says_how_far_it_reaches(tmp_path,
                                                                                capsys):
    """The default bands were Dublin's on any net (a cryptic failure on a smaller one); now a
    net that does not span them gets five bands over its own extent, and a band no net can
    fill names the net's longest walkable straight line."""
    from ehubsim.errors import InputError

    out = tmp_path / "od.csv"
    assert main(["od", "sample", str(NET), "-n", "25", "--seed", "3", "-o", str(out)]) == 0
    assert "bands 50-200,200-350,350-500,500-650,650-800 m" in capsys.readouterr().out
    with out.open() as fh:
        assert len(list(csv.DictReader(fh))) == 25
    from ehubsim.tools import DEFAULT_BANDS, fitted_bands, longest_walk_line, sample_od

    grid = Network(NET)
    assert 900 < longest_walk_line(grid) < 1100  # the 5 x 5 grid of 200 m blocks: 800 m x 2
    with pytest.raises(InputError) as err:
        import numpy as np

        sample_od(grid, 10, np.random.default_rng(0), DEFAULT_BANDS, max_tries=5)
    assert "longest straight line between walkable edges of the net is 1,0" in str(err.value)
    assert fitted_bands(grid) != DEFAULT_BANDS


def test_the_help_says_what_ehubsim_is_and_points_at_no_source_module(capsys):
    for argv in (["--help"], ["study", "--help"]):
        with pytest.raises(SystemExit):
            main(argv)
        text = capsys.readouterr().out
        assert "later issues" not in text and "ehubsim.study.spec" not in text
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert "closed loop in SUMO" in text and "report" in text


def test_each_command_names_the_extra_it_needs_when_it_is_missing(tmp_path, monkeypatch,
                                                                 capsys):
    """The install is a small core and extras (studies, plots, cbc): a command that needs a
    missing one says which, and how to install it, before it starts any work."""
    import importlib.util

    from ehubsim._extras import MissingExtra, need

    real = importlib.util.find_spec
    gone = {"pandas", "matplotlib"}
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name in gone else real(name, *a))
    with pytest.raises(MissingExtra, match=r"needs the 'studies' extra \(pandas not installed\)"
                       r": pip install 'ehubsim\[studies\]'"):
        need("studies", "a study")
    need("cbc", "the CBC solver")  # installed: nothing said
    folder = tmp_path / "run"
    folder.mkdir()
    assert main(["report", str(folder)]) == 1
    assert "the run report needs the 'plots' extra" in capsys.readouterr().err
    from .helpers import SCEN

    study = tmp_path / "s.yaml"
    study.write_text(f"kind: closed-loop\nbase: {SCEN / 'grid.yaml'}\n"
                     "factors: {dismount_s: [120]}\n")
    assert main(["study", str(study)]) == 1
    assert "a study needs the 'studies' extra" in capsys.readouterr().err

"""ehubsim od sample / od check / sites on the test grid."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from ehubsim.cli import main
from ehubsim.errors import InputError
from ehubsim.hubs import parse_hubs
from ehubsim.modes import Mode
from ehubsim.tools import parse_bands, sample_od, sites

from .conftest import NETS, ROOT

NET = NETS / "grid.net.xml"


def test_sampled_pairs_can_be_walked_fill_their_bands_and_follow_the_seed(tmp_path, grid_net):
    out = tmp_path / "od.csv"
    args = ["od", "sample", str(NET), "-n", "21", "--seed", "5", "--bands", "0-200,200-500,500-",
            "-o", str(out)]
    assert main(args) == 0
    assert main(["od", "check", str(NET), str(out)]) == 0  # every row can be walked
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    a, b = grid_net.edge_endpoints_xy()
    mid = (a + b) / 2
    dist = [math.dist(mid[grid_net.edge_index[r["from_edge"]]],
                      mid[grid_net.edge_index[r["to_edge"]]]) for r in rows]
    counts = [sum(lo <= d < hi for d in dist) for lo, hi in parse_bands("0-200,200-500,500-")]
    assert len(rows) == 21 and counts == [7, 7, 7]
    again = tmp_path / "again.csv"
    main([*args[:-1], str(again)])
    assert again.read_text() == out.read_text()


def test_od_check_lists_the_rows_that_cannot_be_walked(capsys):
    assert main(["od", "check", str(NET), str(ROOT / "tests" / "data" / "grid_od.csv")]) == 1
    out = capsys.readouterr().out
    assert "bad: unknown from edge 'nope'" in out and "1 of 3 rows cannot be walked" in out


def test_a_band_the_net_cannot_fill_is_a_typed_error(grid_net):
    with pytest.raises(InputError) as err:
        sample_od(grid_net, 4, np.random.default_rng(0), parse_bands("50000-60000"))
    assert err.value.field == "--bands" and err.value.value == "50000-60000"
    for bad in ("500-100", "x-5", "12"):
        with pytest.raises(InputError):
            parse_bands(bad)


def test_sites_are_edges_a_hub_with_those_modes_may_use(tmp_path, grid_net):
    edges = sites(grid_net, [Mode.EBIKE, Mode.ECAR])
    assert edges and set(edges) <= set(sites(grid_net, [Mode.EBIKE]))
    hubs = [{"id": f"h{n}", "edge": grid_net.edge_ids[e],
             "modes": {"ebike": {"vehicles": 1, "docks": 1}, "ecar": {"vehicles": 1, "docks": 1}}}
            for n, e in enumerate(edges)]
    assert len(parse_hubs(hubs, grid_net)) == len(edges)  # every site is a valid hub
    out, geo = tmp_path / "sites.csv", tmp_path / "sites.geojson"
    assert main(["sites", str(NET), "--modes", "ebike,ecar", "-o", str(out), "--geojson",
                 str(geo)]) == 0
    with out.open() as fh:
        assert [r["edge"] for r in csv.DictReader(fh)] == [grid_net.edge_ids[e] for e in edges]
    doc = json.loads(geo.read_text())
    assert len(doc["features"]) == len(edges)
    lon, lat = doc["features"][0]["geometry"]["coordinates"][0]
    assert -180 <= lon <= 180 and -90 <= lat <= 90

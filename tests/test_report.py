"""ehubsim report: plots and a map of a run, the map checked in a real headless browser."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest

from ehubsim.cli import main
from ehubsim.network import Network
from ehubsim.report import write_report
from ehubsim.runner import run

from .helpers import CHROMIUM, dublin_scenario, render, scenario

PLOTS = {"stock_busiest_hubs.png", "stock_heatmap.png", "stockouts_full_docks.png",
         "mode_combinations.png", "travel_time_cdf.png", "realised_against_planned.png"}


def test_run_report_writes_the_plots_and_a_map(tmp_path):
    sc = scenario(tmp_path)
    assert main(["run", str(sc.path), "--no-progress", "--report"]) == 0
    out = sc.output / "report"
    assert {p.name for p in out.glob("*.png")} == PLOTS
    assert all((out / p).stat().st_size > 5000 for p in PLOTS)
    page = (out / "map.html").read_text()
    assert "L.circleMarker" in page and '"id": "west"' in page  # Leaflet inlined, hubs in
    summary = json.loads((sc.output / "summary.json").read_text())
    with (out / "fidelity.csv").open(newline="") as fh:  # the run's own fidelity, from its files
        table = {r["what"]: r for r in csv.DictReader(fh)}
    for what, ratio in summary["fidelity"].items():
        assert int(table[what]["legs"]) == ratio["legs"]
        if ratio["legs"]:
            assert float(table[what]["median_realised_over_planned"]) == ratio["median"]
    assert summary["fidelity"]["walk"]["legs"] > 0 and summary["fidelity"]["journey"]["legs"] > 0


def test_a_run_whose_net_is_gone_gets_the_plots_and_a_map_of_its_hubs(tmp_path):
    sc = scenario(tmp_path)
    run(sc)
    summary = sc.output / "summary.json"
    doc = json.loads(summary.read_text())
    assert Path(doc["net"]).is_file()  # the report finds the net's streets here
    summary.write_text(json.dumps({**doc, "net": str(tmp_path / "moved.net.xml")}))
    files, note = write_report(sc.output)
    assert {f.name for f in files} == PLOTS | {"fidelity.csv", "map.html"}
    assert "net was not found" in note
    assert '"streets": []' in (sc.output / "report" / "map.html").read_text()


def test_report_of_a_folder_that_is_no_run_is_a_typed_error(tmp_path, capsys):
    assert main(["report", str(tmp_path)]) == 2
    assert "trips.csv" in capsys.readouterr().err




@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (apt-get "
                    "install chromium; .ci/run installs it)")
def test_the_dublin_map_shows_one_marker_per_hub_in_headless_chromium(tmp_path):
    sc = dublin_scenario(tmp_path, 900)
    run(sc)
    write_report(sc.output)
    page = sc.output / "report" / "map.html"
    done = render(page, tmp_path / "profile")
    dom = done.stdout
    assert len(re.findall(r'class="ehub-hub leaflet-interactive"', dom)) == 100
    assert "<title>ehubsim: 100 hubs</title>" in dom
    # every edge of the net drawn as a street (offline: no tiles needed), rides along them
    streets = len(re.findall(r'class="ehub-street"', dom))
    assert streets == Network(sc.net_file).n_edges == int(
        re.search(r'data-streets="(\d+)"', dom).group(1))
    assert int(re.search(r'data-rides="(\d+)"', dom).group(1)) == len(
        re.findall(r'class="ehub-ride leaflet-interactive"', dom)) > 50
    errors = [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln]
    assert not errors, errors[:3]


def test_the_heat_map_names_hubs_by_their_ids():
    """Rows were labelled 0..k-1 by index; now by id, every hub up to 40, else spread."""
    from ehubsim.report import hub_ticks

    ticks, labels = hub_ticks(["west", "middle", "east"])
    assert labels == ["west", "middle", "east"] and ticks == [0.5, 1.5, 2.5]
    many = [f"db{n:03d}" for n in range(100)]
    ticks, labels = hub_ticks(many)
    assert len(labels) <= 40 and labels[0] == "db000" and set(labels) <= set(many)
    assert all(many[int(t - 0.5)] == lab for t, lab in zip(ticks, labels, strict=True))

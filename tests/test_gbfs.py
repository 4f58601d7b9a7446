"""GBFS import: the schema project's example feeds (v2.3, v3.0) onto a net built through their
stations, a feed built from the Dublin Bikes list onto Dublin, and bad feeds."""

from __future__ import annotations

import json
import shutil

import pytest
import yaml

from ehubsim.cli import main
from ehubsim.errors import GBFSError
from ehubsim.gbfs import import_feed
from ehubsim.hubs import load_layout
from ehubsim.modes import Mode

from .conftest import ROOT
from .helpers import FEEDS, net_through, stations


@pytest.fixture(scope="module")
def paris(tmp_path_factory):
    return net_through(stations("v3.0"), tmp_path_factory.mktemp("gbfs") / "paris.net.xml")


def test_a_gbfs_3_feed_imports_with_stock_docks_and_types(paris, tmp_path):
    out = tmp_path / "layout.yaml"
    assert main(["gbfs-import", str(FEEDS / "v3.0" / "gbfs.json"), "--net", str(paris.path),
                 "-o", str(out)]) == 0
    hubs = load_layout(out, paris)  # a valid layout, ready for a scenario
    # the feed's 90 km e-bike range, as the battery that gives it (9.29 Wh/km, 5 % reserve)
    assert "modes: {ebike: {battery_wh: 880}}" in out.read_text()
    assert len(hubs) == 23 and all(set(h.modes) == {Mode.EBIKE} for h in hubs)
    doc = json.loads((FEEDS / "v3.0" / "station_information.json").read_text())
    capacity = {s["station_id"]: s.get("capacity") for s in doc["data"]["stations"]}
    for h in hubs:
        if capacity[h.id]:
            assert h.modes[Mode.EBIKE].docks == capacity[h.id]
    named = next(h for h in hubs if h.id == "6efbec5a-6b8c-455b-bed2-8d66be6d6a4b")
    assert named.name == "2 ROUES" and named.modes[Mode.EBIKE].vehicles == 0  # its status


def test_a_gbfs_2_3_feed_maps_types_and_skips_a_human_bike(tmp_path):
    net = net_through(stations("v2.3"), tmp_path / "t.net.xml")
    imported = import_feed(FEEDS / "v2.3", net)
    assert ("TST:VehicleType:CityBike", "bicycle / human is not an e-bike, e-scooter or "
            "e-car") in imported.skipped_types
    by_id = {h["id"]: h for h in imported.hubs}
    assert set(by_id) == {"TST:Station:1", "TST:Station:2"}
    # station 2: 2 scooters available, 6 scooter docks available -> 8 docks at least
    scooters = by_id["TST:Station:2"]["modes"]["escooter"]
    assert scooters["vehicles"] == 2 and scooters["docks"] == 8
    assert imported.version == "2.3"


def test_the_dublin_bikes_list_and_a_feed_built_from_it_import_onto_dublin(tmp_path,
                                                                           dublin_net):
    src = ROOT / "sumo_scenarios" / "dublin_cc" / "source" / "dublinbikes_stations.json"
    listed = import_feed(src, dublin_net)
    assert len(listed.hubs) + len(listed.skipped_stations) == 100 and len(listed.hubs) >= 95
    raw = json.loads(src.read_text())
    feed = tmp_path / "feed"
    feed.mkdir()
    stamp = {"last_updated": "2026-12-15T08:00:00Z", "ttl": 60, "version": "3.0"}
    info = [{"station_id": str(s["number"]), "name": [{"text": s["name"], "language": "en"}],
             "lat": s["latitude"], "lon": s["longitude"], "capacity": 20} for s in raw]
    status = [{"station_id": str(s["number"]), "num_vehicles_available": 5,
               "vehicle_types_available": [{"vehicle_type_id": "eb", "count": 5}],
               "num_docks_available": 15, "is_installed": True, "is_renting": True,
               "is_returning": True, "last_reported": stamp["last_updated"]} for s in raw]
    vehicles = [{"vehicle_id": f"{s['number']}-{k}", "station_id": str(s["number"]),
                 "vehicle_type_id": "eb", "current_range_meters": 9000 * (k + 1),
                 "is_reserved": False, "is_disabled": False} for s in raw for k in range(5)]
    for name, data in (("gbfs", {"feeds": []}), ("station_information", {"stations": info}),
                       ("station_status", {"stations": status}),
                       ("vehicle_types", {"vehicle_types": [{
                           "vehicle_type_id": "eb", "form_factor": "bicycle",
                           "propulsion_type": "electric_assist", "max_range_meters": 45000}]}),
                       ("vehicle_status", {"vehicles": vehicles})):
        (feed / f"{name}.json").write_text(json.dumps({**stamp, "data": data}))
    imported = import_feed(feed / "gbfs.json", dublin_net)
    assert len(imported.hubs) == len(listed.hubs)
    bikes = imported.hubs[0]["modes"]["ebike"]
    assert bikes["vehicles"] == 5 and bikes["docks"] == 20
    assert bikes["soc"] == [0.2, 0.4, 0.6, 0.8, 1.0]  # current over max range, per vehicle
    out = tmp_path / "dublin.yaml"
    out.write_text(yaml.safe_dump(imported.layout()))
    assert len(load_layout(out, dublin_net)) == len(imported.hubs)


def _feed(tmp_path, spoil):
    feed = tmp_path / "feed"
    shutil.copytree(FEEDS / "v3.0", feed)
    spoil(feed)
    return feed


def _edit(name, change):
    def spoil(feed):
        doc = json.loads((feed / name).read_text())
        change(doc)
        (feed / name).write_text(json.dumps(doc))
    return spoil


BAD = [
    ("missing station_information", lambda f: (f / "station_information.json").unlink(),
     "station_information"),
    ("wrong version", _edit("gbfs.json", lambda d: d.update(version="1.1")), "version"),
    ("no version", _edit("gbfs.json", lambda d: d.pop("version")), "version"),
    ("not JSON", lambda f: (f / "station_status.json").write_text("{ nope"), "(line 1)"),
    ("binary", lambda f: (f / "vehicle_types.json").write_bytes(b"\x00\x01"), "(contents)"),
    ("stations not a list", _edit("station_information.json",
                                  lambda d: d["data"].update(stations={})), "data.stations"),
]


@pytest.mark.parametrize(("what", "spoil", "field"), BAD, ids=[b[0] for b in BAD])
def test_bad_feeds_name_file_field_and_value(tmp_path, paris, what, spoil, field):
    feed = _feed(tmp_path, spoil)
    with pytest.raises(GBFSError) as err:
        import_feed(feed / "gbfs.json", paris)
    assert err.value.file and err.value.field == field


def test_stations_without_a_place_or_a_known_type_are_listed_and_the_rest_imports(tmp_path,
                                                                                 paris):
    def spoil(feed):
        _edit("station_information.json",
              lambda d: d["data"]["stations"][0].pop("lat"))(feed)
        _edit("vehicle_types.json", lambda d: d["data"]["vehicle_types"].append(
            {"vehicle_type_id": "moped", "form_factor": "moped",
             "propulsion_type": "combustion"}))(feed)

    imported = import_feed(_feed(tmp_path, spoil) / "gbfs.json", paris)
    assert len(imported.hubs) == 22
    assert imported.skipped_stations[0][1] == "no lat/lon"
    assert imported.skipped_types == [("moped", "moped / combustion is not an e-bike, "
                                                "e-scooter or e-car")]


# ----------------------------------------------------------------------- export
SCHEMAS = FEEDS / "schema" / "v3.0"


def _validate(doc, name):
    from jsonschema import Draft7Validator

    schema = json.loads((SCHEMAS / f"{name}.json").read_text())
    errors = sorted(Draft7Validator(schema).iter_errors(doc), key=lambda e: list(e.path))
    assert not errors, (name, [f"{list(e.path)}: {e.message}" for e in errors[:3]])


def test_the_closed_loop_writes_a_valid_gbfs_3_feed_that_imports_back(tmp_path, grid_net):
    from ehubsim.runner import run

    from .helpers import scenario

    sc = scenario(tmp_path, policies={"reservation": "none", "gbfs_interval_s": 60,
                                      "gbfs_start": "2026-12-15T08:00:00Z"})
    seen = []
    run(sc, on_step=lambda plugin, conn: seen.append(plugin) if not seen else None)
    state = seen[0].state
    feed = sc.output / "gbfs"
    names = ["gbfs", "system_information", "vehicle_types", "station_information",
             "station_status", "vehicle_status"]
    for name in names:
        _validate(json.loads((feed / f"{name}.json").read_text()), name)
    # the index lists its files by name, relative to itself: the folder moves or is served
    # as it is (it gave absolute file:// URLs)
    urls = {f["name"]: f["url"] for f in json.loads((feed / "gbfs.json").read_text())
            ["data"]["feeds"]}
    assert urls == {n: f"{n}.json" for n in names[1:]}
    snapshots = 0
    for name in ("station_status", "vehicle_status"):
        lines = (feed / "history" / f"{name}.jsonl").read_text().splitlines()
        for line in lines:
            _validate(json.loads(line), name)
        snapshots = len(lines)
    assert snapshots >= 3  # every 60 s, and the last one at the end
    first = json.loads((feed / "history" / "station_status.jsonl").read_text().splitlines()[0])
    assert first["last_updated"] == "2026-12-15T08:00:01Z"  # after the first 1 s step
    # the round trip: the feed imports back with the stock, docks and charge of the end
    back = {h["id"]: h for h in import_feed(feed / "gbfs.json", grid_net).hubs}
    assert set(back) == {h.id for h in state.hubs}
    for i, h in enumerate(state.hubs):
        for m in h.modes:
            got = back[h.id]["modes"][m.value]
            assert got["vehicles"] == state.stock(i, m) and got["docks"] == state.docks(i, m)
            socs = sorted(round(state.soc[v], 4) for v in state.docked(i, m))
            assert sorted(got["soc"] if isinstance(got["soc"], list) else []) == socs


def test_a_feed_served_from_a_base_url_lists_its_files_under_it(tmp_path, grid_net):
    from ehubsim.errors import ScenarioError
    from ehubsim.policies import parse_policies
    from ehubsim.runner import run

    from .helpers import scenario

    sc = scenario(tmp_path, policies={"reservation": "none", "gbfs_interval_s": 300,
                                      "gbfs_base_url": "https://hubs.example.org/gbfs/"})
    run(sc)
    feeds = json.loads((sc.output / "gbfs" / "gbfs.json").read_text())["data"]["feeds"]
    assert {f["url"] for f in feeds} >= {"https://hubs.example.org/gbfs/station_status.json"}
    _validate(json.loads((sc.output / "gbfs" / "gbfs.json").read_text()), "gbfs")
    for bad in ("file:///tmp/x", "hubs.example.org", 3):
        with pytest.raises(ScenarioError) as err:
            parse_policies({"gbfs_base_url": bad})
        assert err.value.field == "policies.gbfs_base_url"


def test_map_type_imports_pedal_bikes_as_a_mode_in_typed_and_classic_feeds(tmp_path):
    """A human-powered bike was skipped with no way round it; ``--map-type`` maps it (by type
    id, form/propulsion or form), and a feed without vehicle types (a classic bike system)
    imports its stations' bikes under the ``bicycle`` key."""
    from ehubsim.errors import GBFSError
    from ehubsim.gbfs import parse_type_map

    net = net_through(stations("v2.3"), tmp_path / "t.net.xml")
    for key in ("TST:VehicleType:CityBike", "bicycle/human", "bicycle"):
        imported = import_feed(FEEDS / "v2.3", net, type_map=parse_type_map([f"{key}=ebike"]))
        assert not imported.skipped_types
        by_id = {h["id"]: h for h in imported.hubs}
        assert "ebike" in by_id["TST:Station:1"]["modes"]
    # the same feed with no vehicle_types.json: its stations' bikes, all of one kind
    classic = tmp_path / "classic"
    classic.mkdir()
    for f in (FEEDS / "v2.3").glob("*.json"):
        if f.name not in ("vehicle_types.json", "free_bike_status.json"):
            doc = json.loads(f.read_text())
            for st in doc.get("data", {}).get("stations", []):
                for k in ("vehicle_types_available", "vehicle_docks_available",
                          "vehicle_type_capacity", "vehicle_capacity"):
                    st.pop(k, None)
            (classic / f.name).write_text(json.dumps(doc))
    assert not import_feed(classic, net).hubs  # nothing says what a bike is
    out = tmp_path / "classic.yaml"
    assert main(["gbfs-import", str(classic), "--net", str(net.path), "--map-type",
                 "bicycle=ebike", "-o", str(out)]) == 0
    status = json.loads((classic / "station_status.json").read_text())["data"]["stations"]
    layout = yaml.safe_load(out.read_text())["hubs"]
    bikes = {h["id"]: h["modes"]["ebike"]["vehicles"] for h in layout}
    assert bikes and all(bikes[s["station_id"]] == s["num_bikes_available"] for s in status
                         if s["station_id"] in bikes)
    for bad in ("bicycle", "bicycle=walk", "=ebike"):
        with pytest.raises(GBFSError):
            parse_type_map([bad])

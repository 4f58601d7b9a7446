"""Hub layouts: the documented form loads; every kind of bad layout fails with a typed error
naming the file, hub, field and value."""

from __future__ import annotations

import math

import pytest
import yaml

from ehubsim.errors import LayoutError
from ehubsim.hubs import HubState, load_layout
from ehubsim.modes import Mode

GOOD = {"hubs": [
    {"id": "h1", "edge": "x11", "pos": 12.5, "modes": {
        "ebike": {"vehicles": 8, "docks": 15, "soc": 0.9},
        "escooter": {"vehicles": 5, "docks": 10, "soc": [0.9, 0.5, 0.2, 1.0, 0.7]},
        "ecar": {"vehicles": 2, "docks": 3, "soc": 0.8}}},
    {"id": "h2", "lon": -6.2671, "lat": 53.3418, "modes": {"ebike": {"vehicles": 1, "docks": 2}}},
]}


def write(tmp_path, doc, name="layout.yaml"):
    p = tmp_path / name
    p.write_text(doc if isinstance(doc, str) else yaml.safe_dump(doc))
    return p


def test_the_documented_form_loads(tmp_path, grid_net):
    hubs = load_layout(write(tmp_path, GOOD), grid_net)
    assert [h.id for h in hubs] == ["h1", "h2"]
    assert hubs[0].modes[Mode.ESCOOTER].soc == (0.9, 0.5, 0.2, 1.0, 0.7)
    assert hubs[0].pos_m == 12.5
    # lon/lat snaps to an edge that allows walking and the hub's modes
    i = grid_net.edge_index[hubs[1].edge]
    assert grid_net.allows[Mode.EBIKE][i] and grid_net.allows[Mode.WALK][i]
    state = HubState(hubs, grid_net.params)
    assert state.stock(0, Mode.ESCOOTER) == 5
    assert math.isclose(state.best_soc[Mode.ESCOOTER][0], 1.0)
    assert state.free_docks[Mode.ECAR][0] == 1


def mutate(path, value):
    doc = yaml.safe_load(yaml.safe_dump(GOOD))
    target = doc
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return doc


BAD = [
    ("unknown edge", ("hubs", 0, "edge"), "nope", "h1", "edge", "nope"),
    ("edge without a mode", ("hubs", 0, "edge"), "y31", "h1", "edge", "y31"),
    ("pos beyond edge", ("hubs", 0, "pos"), 5000.0, "h1", "pos", 5000.0),
    ("vehicles > docks", ("hubs", 0, "modes", "ebike", "vehicles"), 16, "h1", "vehicles", 16),
    ("negative docks", ("hubs", 0, "modes", "ecar", "docks"), -1, "h1", "docks", -1),
    ("negative vehicles", ("hubs", 0, "modes", "ecar", "vehicles"), -2, "h1", "vehicles", -2),
    ("soc above 1", ("hubs", 0, "modes", "ebike", "soc"), 1.5, "h1", "soc", 1.5),
    ("soc NaN", ("hubs", 0, "modes", "ebike", "soc"), float("nan"), "h1", "soc", None),
    ("soc list item", ("hubs", 0, "modes", "escooter", "soc"), [0.9, 0.5, -0.2, 1.0, 0.7],
     "h1", "soc", -0.2),
    ("unknown mode", ("hubs", 0, "modes", "hoverboard"), {"vehicles": 1, "docks": 1}, "h1",
     "modes", "hoverboard"),
    ("unknown key", ("hubs", 0, "colour"), "red", "h1", "colour", "colour"),
    ("unknown mode key", ("hubs", 0, "modes", "ebike", "wheels"), 2, "h1", "wheels", "wheels"),
    ("duplicate id", ("hubs", 1, "id"), "h1", "h1", "id", "h1"),
]


@pytest.mark.parametrize(("what", "path", "value", "hub", "field", "shown"), BAD,
                         ids=[b[0] for b in BAD])
def test_bad_layouts(tmp_path, grid_net, what, path, value, hub, field, shown):
    p = write(tmp_path, mutate(path, value))
    with pytest.raises(LayoutError) as err:
        load_layout(p, grid_net)
    e = err.value
    assert e.file == str(p)
    assert f"hubs[{hub}]" in e.field and e.field.endswith(field)
    if shown is not None:
        assert e.value == shown
    assert str(p) in str(e) and hub in str(e)


def test_empty_file(tmp_path, grid_net):
    with pytest.raises(LayoutError, match="empty"):
        load_layout(write(tmp_path, ""), grid_net)


def test_lonlat_on_a_net_without_projection(tmp_path, range_net):
    doc = {"hubs": [{"id": "g", "lon": -6.26, "lat": 53.34,
                     "modes": {"ebike": {"vehicles": 1, "docks": 1}}}]}
    with pytest.raises(LayoutError, match="projection") as err:
        load_layout(write(tmp_path, doc), range_net)
    assert err.value.field == "hubs[g].lon"


def test_missing_file(tmp_path, grid_net):
    with pytest.raises(LayoutError, match="not found"):
        load_layout(tmp_path / "missing.yaml", grid_net)

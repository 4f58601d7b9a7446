"""The net's topology cache: the same arrays as a fresh parse, rebuilt when the net changes."""

from __future__ import annotations

import gc
import shutil
import weakref

import numpy as np
import sumolib

from ehubsim.modes import Mode, mode_params
from ehubsim.network import Network

from .conftest import NETS


def test_a_cached_net_equals_a_parsed_one_and_a_changed_net_is_parsed_again(tmp_path):
    net = tmp_path / "grid.net.xml"
    shutil.copy(NETS / "grid.net.xml", net)
    parsed = Network(net, cache=False)
    assert not (tmp_path / "grid.net.xml.ehubsim.npz").exists()
    Network(net)  # writes the cache
    assert (tmp_path / "grid.net.xml.ehubsim.npz").is_file()
    cached = Network(net)
    assert cached.edge_ids == parsed.edge_ids and cached.node_ids == parsed.node_ids
    for m in Mode:
        assert np.array_equal(cached.allows[m], parsed.allows[m])
        assert np.array_equal(cached.main_component[m], parsed.main_component[m])
    for m in (Mode.EBIKE, Mode.ECAR):
        a, b = cached.ride_graph(m), parsed.ride_graph(m)
        assert np.array_equal(a.indptr, b.indptr) and np.array_equal(a.data, b.data)
    ref = sumolib.net.readNet(str(net))
    for i, eid in enumerate(cached.edge_ids):
        assert np.array_equal(cached.edge_shape(i), np.asarray(ref.getEdge(eid).getShape())[:, :2])
    assert cached.lonlat_to_xy(-6.26, 53.35) == ref.convertLonLat2XY(-6.26, 53.35)
    assert cached.xy_to_lonlat(100.0, 100.0) == ref.convertXY2LonLat(100.0, 100.0)
    # the net changes (an edge 10 m longer): the key no longer matches, the net is parsed
    text = net.read_text()
    edge = cached.edge_ids[0]
    old = f'length="{ref.getEdge(edge).getLength():.2f}"'
    assert old in text
    net.write_text(text.replace(old, f'length="{ref.getEdge(edge).getLength() + 10:.2f}"', 1))
    changed = Network(net)
    assert changed.length_m[0] != cached.length_m[0]
    # other mode parameters (a speed cap changes the junction crossing times) have their own key
    slow = mode_params({"ebike": {"speed_mps": 2.0}})
    assert not np.array_equal(Network(net, slow).via(Mode.EBIKE)[1],
                              changed.via(Mode.EBIKE)[1])


def test_an_unwritable_cache_leaves_no_file_and_the_same_net(tmp_path, monkeypatch):
    import ehubsim.network as network

    shutil.copy(NETS / "grid.net.xml", tmp_path / "grid.net.xml")

    def refuse(*args):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(network.os, "replace", refuse)  # as a read-only folder would
    net = Network(tmp_path / "grid.net.xml")
    assert net.edge_ids == Network(NETS / "grid.net.xml", cache=False).edge_ids
    assert sorted(p.name for p in tmp_path.iterdir()) == ["grid.net.xml"]


def test_a_parsed_net_frees_sumolibs_objects_before_it_returns(tmp_path, monkeypatch):
    """sumolib's edges, lanes and nodes are reference cycles: left to the collector they
    outlived the parse (with collections off, as when none comes in time, the old code kept
    every edge)."""
    import ehubsim.network as network

    shutil.copy(NETS / "grid.net.xml", tmp_path / "grid.net.xml")
    read, alive = sumolib.net.readNet, []

    def read_and_watch(*args, **kwargs):
        net = read(*args, **kwargs)
        alive.extend(weakref.ref(e) for e in net.getEdges(withInternal=True))
        return net

    monkeypatch.setattr(network.sumolib.net, "readNet", read_and_watch)
    gc.disable()
    try:
        net = Network(tmp_path / "grid.net.xml", cache=False)
        assert alive and not [ref for ref in alive if ref() is not None]
    finally:
        gc.enable()
    assert net.edge_ids == Network(NETS / "grid.net.xml").edge_ids

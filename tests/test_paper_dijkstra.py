"""The study's modified Dijkstra in its two readings (ehubsim/routing/dijkstra.py): ``paper`` as
published returns on reaching the destination in any mode, so a ride may end there, its vehicle
left off a hub; ``paper-on-foot`` only on foot. Every journey of either is recomputed from its
legs by the oracle, on the grid and on nets whose junctions have walking areas (more walking
nodes than junctions)."""

from __future__ import annotations

import numpy as np
import pytest

from ehubsim.errors import InputError
from ehubsim.modes import mode_params, planning_params
from ehubsim.network import Network
from ehubsim.preferences import Preferences

from .conftest import NETS, build
from .helpers import cross_check, random_layout, random_place
from .oracle import Oracle


@pytest.mark.parametrize("net_name", ["grid", "corners", "crossings"])
def test_the_published_reading_leaves_vehicles_at_the_destination_the_on_foot_one_docks(
        net_name):
    net_file = NETS / f"{net_name}.net.xml"
    params = planning_params(mode_params(), "striping", 1.0)
    net = Network(net_file, params)
    oracle = Oracle(net_file, params)
    rng = np.random.default_rng(31)
    hubs, state, exact = build(net, random_layout(net, rng, 4))
    off_hub = on_foot_rides = published_rides = 0
    for _ in range(60):
        o, d = random_place(net, rng), random_place(net, rng)
        if o.edge == d.edge:
            continue
        _, (_, _, on_foot, published) = cross_check(net, hubs, state, exact, o, d,
                                                    Preferences(max_transitions=2), oracle)
        assert on_foot.ok and published.ok  # walking only is always a candidate
        assert on_foot.legs[-1].mode.value == "walk"
        ends_off = published.legs[-1].mode.is_vehicle
        if ends_off:
            last = published.legs[-1]
            assert (last.to_edge, last.to_pos_m, last.to_hub) == (d.edge, d.pos_m, None)
        off_hub += ends_off
        published_rides += len(published.legs) > 1
        on_foot_rides += len(on_foot.legs) > 1
        # the fallback is flagged exactly where the search found nothing
        assert not on_foot.fallback or len(on_foot.legs) == 1
    assert off_hub >= 1 and published_rides >= off_hub, (off_hub, published_rides)
    assert on_foot_rides <= published_rides


def test_a_simulation_refuses_the_published_reading(tmp_path):
    from ehubsim.scenario import load_scenario

    from .helpers import grid_scenario

    path = grid_scenario(tmp_path, router={"algorithm": "paper"})
    with pytest.raises(InputError, match="paper-on-foot") as err:
        load_scenario(path)
    assert "router.algorithm" in str(err.value) and str(path) in str(err.value)

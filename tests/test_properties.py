"""Property-based: on random layouts and queries the exact router equals the brute force."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ehubsim.journey import Place, Status
from ehubsim.modes import Mode
from ehubsim.preferences import Preferences

from .conftest import build, stock_of

SOCS = st.sampled_from([0.06, 0.08, 0.12, 0.4, 1.0])


@st.composite
def instances(draw, net):
    edges = [e for i, e in enumerate(net.edge_ids) if all(net.main_component[m][i] for m in Mode)]
    layout = []
    for n in range(draw(st.integers(1, 4))):
        modes = {}
        for m in draw(st.lists(st.sampled_from(["ebike", "escooter", "ecar"]), min_size=1,
                               max_size=3, unique=True)):
            docks = draw(st.integers(0, 3))
            veh = draw(st.integers(0, docks))
            modes[m] = {"vehicles": veh, "docks": docks, "soc": [draw(SOCS) for _ in range(veh)]}
        e = draw(st.sampled_from(edges))
        length = float(net.length_m[net.edge_index[e]])
        layout.append({"id": f"h{n}", "edge": e, "pos": draw(st.floats(0, length)),
                       "modes": modes})
    walk = [e for i, e in enumerate(net.edge_ids) if net.main_component[Mode.WALK][i]]
    o, d = draw(st.sampled_from(walk)), draw(st.sampled_from(walk))
    po = draw(st.floats(0, float(net.length_m[net.edge_index[o]])))
    pd = draw(st.floats(0, float(net.length_m[net.edge_index[d]])))
    prefs = Preferences({Mode.WALK: draw(st.sampled_from([1.0, 3.0])),
                         Mode.ECAR: draw(st.sampled_from([1.0, 2.0]))},
                        frozenset(draw(st.lists(st.sampled_from(list(Mode)[1:]), max_size=1))),
                        draw(st.integers(0, 4)))
    return layout, Place(o, po), Place(d, pd), prefs


@settings(max_examples=60, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_exact_equals_brute_force(grid_net, grid_oracle, data):
    layout, o, d, prefs = data.draw(instances(grid_net))
    hubs, state, router = build(grid_net, layout)
    j = router.route(o, d, prefs)
    want = grid_oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m), prefs)
    assert j.status is Status.OK
    grid_oracle.recompute(j, prefs, {h.id: h for h in hubs})
    assert math.isclose(j.cost, want, rel_tol=1e-6, abs_tol=1e-6), (j.cost, want)

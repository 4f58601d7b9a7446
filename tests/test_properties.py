"""Property-based: on random layouts and queries the exact router equals the brute force."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ehubsim.journey import Status

from .conftest import build, stock_of
from .helpers import instances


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


@settings(max_examples=40, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_exact_equals_brute_force_where_each_edge_walked_costs_a_step(stepped_net,
                                                                       stepped_oracle, data):
    layout, o, d, prefs = data.draw(instances(stepped_net))
    hubs, state, router = build(stepped_net, layout)
    j = router.route(o, d, prefs)
    want = stepped_oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m),
                                  prefs)
    assert j.status is Status.OK
    stepped_oracle.recompute(j, prefs, {h.id: h for h in hubs})  # walk times: + 2 s an edge
    assert math.isclose(j.cost, want, rel_tol=1e-6, abs_tol=1e-6), (j.cost, want)

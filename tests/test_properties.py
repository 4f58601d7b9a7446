"""Property-based: on random layouts and queries the exact router equals the brute force."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ehubsim.journey import Status

from .conftest import build, stock_of
from .helpers import instances

NETS = [("grid_net", "grid_oracle"),  # and a plan for a simulator: SUMO's walking step,
        ("stepped_net", "stepped_oracle")]  # dawdling, starts, calibrated delays


@pytest.mark.parametrize(("net_name", "oracle_name"), NETS, ids=["plain", "stepped"])
@settings(max_examples=50, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_exact_equals_brute_force(request, net_name, oracle_name, data):
    net, oracle = request.getfixturevalue(net_name), request.getfixturevalue(oracle_name)
    layout, o, d, prefs = data.draw(instances(net))
    hubs, state, router = build(net, layout)
    j = router.route(o, d, prefs)
    want = oracle.optimum(hubs, stock_of(state), (o.edge, o.pos_m), (d.edge, d.pos_m), prefs)
    assert j.status is Status.OK
    oracle.recompute(j, prefs, {h.id: h for h in hubs})
    assert math.isclose(j.cost, want, rel_tol=1e-6, abs_tol=1e-6), (j.cost, want)

"""The compiled kernels against the numpy / scipy formulations they replace."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from ehubsim._kernels import minplus_vector
from ehubsim.modes import Mode
from ehubsim.routing.shortest import shortest_rows


@pytest.mark.parametrize("mode", [Mode.WALK, Mode.EBIKE, Mode.ECAR])
def test_compiled_dijkstra_equals_scipy_distances_and_trees(dublin_net, grid_net, mode):
    for net in (grid_net, dublin_net):
        graph = net.ride_graph(mode) if mode is not Mode.WALK else net.ride_length_graph(
            Mode.EBIKE)
        rng = np.random.default_rng(5)
        sources = rng.choice(graph.shape[0], min(40, graph.shape[0]), replace=False)
        dist, pred = shortest_rows(graph, sources)
        want, want_pred = dijkstra(graph, directed=True, indices=sources,
                                   return_predecessors=True)
        assert np.array_equal(dist, want)
        assert np.array_equal(pred, want_pred)


def test_minplus_vector_is_numpys_min_and_first_argmin():
    rng = np.random.default_rng(2)
    m = rng.choice([1.0, 2.0, 3.0, np.inf], size=(30, 25))  # many ties, some inf columns
    m[:, 3] = np.inf
    x = rng.choice([0.5, 1.0, np.inf], size=30)
    rows = np.flatnonzero(np.isfinite(x))
    out, arg = np.empty(25), np.empty(25, dtype=np.int64)
    minplus_vector(x, rows, m, out, arg)
    sub = x[rows, None] + m[rows]
    assert np.array_equal(out, sub.min(axis=0))
    finite = np.isfinite(out)
    assert np.array_equal(arg[finite], rows[sub.argmin(axis=0)][finite])
    assert (arg[~finite] == -1).all()

"""Many one-to-all shortest paths at once: the compiled Dijkstra of :mod:`.._kernels` over a
CSR graph, its sources split over threads (the kernel releases the GIL; scipy's does not)."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.sparse as sp

from .._kernels import dijkstra_rows

THREADS = max(1, min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                     else os.cpu_count() or 1))


def shortest_rows(graph: sp.csr_matrix, sources, pred: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """(dist, pred) of shape (len(sources), n), as ``scipy.sparse.csgraph.dijkstra(graph,
    indices=sources, return_predecessors=True)`` gives them (the same values: the tests
    compare); ``pred``, if given, is the int32 array the trees are written into."""
    n = graph.shape[0]
    sources = np.asarray(sources, dtype=np.int64)
    dist = np.empty((sources.size, n))
    if pred is None:
        pred = np.empty((sources.size, n), dtype=np.int32)
    indptr = graph.indptr.astype(np.int32, copy=False)
    indices = graph.indices.astype(np.int32, copy=False)
    data = graph.data.astype(np.float64, copy=False)

    def part(rows: slice) -> None:  # slices: views the kernel writes into
        dijkstra_rows(indptr, indices, data, sources[rows], dist[rows], pred[rows])

    parts = [slice(int(p[0]), int(p[-1]) + 1)
             for p in np.array_split(np.arange(sources.size), THREADS) if p.size]
    if len(parts) <= 1:
        for p in parts:
            part(p)
    else:
        with ThreadPoolExecutor(len(parts)) as pool:
            list(pool.map(part, parts))
    return dist, pred

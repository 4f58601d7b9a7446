"""What the table modules share: constants, a bounded cache, the CSR builder."""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp

INF = math.inf
_EPS = 1e-9
_KEEP = 50_000  # walks kept per layout (places and pairs of places asked about again)


class Recent(dict):
    """A dict that keeps its newest ``size`` entries: walking results, which never go stale
    (the walking net is fixed), for the places a run asks about again and again (the O-D
    places, the hubs travellers replan from)."""

    def __init__(self, size: int):
        super().__init__()
        self.size = max(int(size), 1)

    def put(self, key, value):
        if len(self) >= self.size:
            del self[next(iter(self))]
        self[key] = value
        return value


def csr_min(src, dst, w, n) -> sp.csr_matrix:
    """CSR matrix keeping the smallest weight of duplicate arcs."""
    order = np.lexsort((w, dst, src))
    src, dst, w = src[order], dst[order], w[order]
    keep = np.ones(len(src), dtype=bool)
    keep[1:] = (src[1:] != src[:-1]) | (dst[1:] != dst[:-1])
    return sp.csr_matrix((w[keep], (src[keep], dst[keep])), shape=(n, n))

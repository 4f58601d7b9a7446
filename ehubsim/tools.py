"""Preparing inputs: O-D pairs drawn on a net's walking network, checked against it, and the
edges where a hub with given modes may stand (``ehubsim od sample | od check``, ``ehubsim
sites``)."""

from __future__ import annotations

import csv
import io
import itertools
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .demand import read_od
from .errors import InputError
from .modes import Mode
from .network import Network
from .outputs import atomic, write_text

MAX_OD_PAIRS = 1_000_000  #: ``od sample -n``: more is a typo (the study drew 500)

#: the Dublin scenario's straight-line bands (m): trip lengths vary as in the study
DEFAULT_BANDS = ((300.0, 1000.0), (1000.0, 1500.0), (1500.0, 2500.0), (2500.0, 3500.0),
                 (3500.0, math.inf))


def parse_bands(text: str) -> tuple[tuple[float, float], ...]:
    """``0-500,500-1500,1500-`` -> ((0, 500), (500, 1500), (1500, inf)), metres."""
    out = []
    for part in text.split(","):
        lo, sep, hi = part.strip().partition("-")
        try:
            a, b = float(lo), (float(hi) if hi.strip() else math.inf)
        except ValueError:
            a = b = math.nan
        if not sep or not (0 <= a < b):
            raise InputError("bands are LOW-HIGH metres, comma-separated (HIGH may be empty)",
                             field="--bands", value=part)
        out.append((a, b))
    return tuple(out)


def _walk_line_lengths(net: Network, sample: int = 2000) -> np.ndarray:
    """Straight lines (m) between the midpoints of distinct edges of the walking network's
    connected part, over at most ``sample`` edges spread evenly over the net's edge order."""
    idx = np.flatnonzero(net.main_component[Mode.WALK])
    if idx.size < 2:
        return np.zeros(0)
    idx = idx[np.linspace(0, idx.size - 1, min(sample, idx.size)).astype(np.int64)]
    a, b = net.edge_endpoints_xy()
    mid = ((a + b) / 2)[idx]
    d2 = ((mid[:, None, :] - mid[None, :, :]) ** 2).sum(axis=2)
    return np.sqrt(d2[np.triu_indices(idx.size, 1)])


def longest_walk_line(net: Network, sample: int = 2000) -> float:
    """The longest straight line (m) between the midpoints of two edges of the walking
    network's connected part (over at most ``sample`` edges: a lower bound within a few
    metres)."""
    d = _walk_line_lengths(net, sample)
    return float(d.max()) if d.size else 0.0


def fitted_bands(net: Network) -> tuple[tuple[float, float], ...]:
    """The default O-D bands for ``net``: the Dublin study's (:data:`DEFAULT_BANDS`) where the
    net spans them (its longest walkable line is at least 1.25 x their last start), else five
    bands over the net's own extent, from 5 % to 80 % of its longest walkable line (the
    farthest pairs are too few to fill a band); where one of those holds almost no pair (a
    regular grid's edges lie at a few fixed distances), five bands between quantiles of the
    net's own pair distances, which each hold a fifth of them."""
    d = _walk_line_lengths(net)
    longest = float(d.max()) if d.size else 0.0
    if longest >= 1.25 * DEFAULT_BANDS[-1][0]:
        return DEFAULT_BANDS
    bands = _cut(longest * np.array([0.05, 0.2, 0.35, 0.5, 0.65, 0.8]))
    positive = d[d > 0]
    if not positive.size or all(((lo <= positive) & (positive < hi)).mean() >= 0.01
                                for lo, hi in bands):
        return bands
    return _cut(np.quantile(positive, [0.0, 0.2, 0.4, 0.6, 0.8, 0.97]))


def _cut(cuts: np.ndarray) -> tuple[tuple[float, float], ...]:
    rounded = [round(float(c), -1) for c in cuts]
    if len(set(rounded)) < len(rounded):  # a net of a few streets: metres, not tens
        rounded = [round(float(c), 1) for c in cuts]
    rounded = sorted(set(rounded))
    return tuple(itertools.pairwise(rounded))


def sample_od(net: Network, n: int, rng, bands: Sequence[tuple[float, float]] = DEFAULT_BANDS,
              *, max_tries: int = 200) -> list[tuple]:
    """``n`` O-D pairs on edges of the walking network's connected part, as many in each
    straight-line band (between the edges' midpoints) as the others, each at the middle of
    its edge: rows (id, from_edge, to_edge, from_pos, to_pos). Raises :class:`InputError` for
    a band the net cannot fill."""
    if isinstance(n, bool) or not isinstance(n, int) or not 0 < n <= MAX_OD_PAIRS:
        raise InputError(f"must be a whole number in [1, {MAX_OD_PAIRS:,}]", field="-n",
                         value=n)
    idx = np.flatnonzero(net.main_component[Mode.WALK])
    if idx.size < 2:
        raise InputError("the net has fewer than two walkable edges", file=net.path,
                         field="edges", value=int(idx.size))
    a, b = net.edge_endpoints_xy()
    mid = (a + b) / 2
    need = {i: n // len(bands) + (i < n % len(bands)) for i in range(len(bands))}
    out = []
    tries = 0
    while any(need.values()):
        tries += 1
        if tries > max_tries * n:
            band = next(bands[i] for i, k in need.items() if k)
            missing = ", ".join(f"{lo:g}-{hi:g} m: {need[i]}" for i, (lo, hi) in
                                enumerate(bands) if need[i])
            raise InputError(f"could not fill this straight-line band: the longest straight "
                             f"line between walkable edges of the net is "
                             f"{longest_walk_line(net):,.0f} m (pairs missing: {missing}); "
                             "give --bands within it", file=net.path, field="--bands",
                             value=f"{band[0]:g}-{band[1]:g}")
        o, d = (int(x) for x in rng.choice(idx, 2, replace=False))
        dist = math.dist(mid[o], mid[d])
        hit = next((i for i, (lo, hi) in enumerate(bands) if lo <= dist < hi), None)
        if hit is None or not need[hit]:
            continue
        need[hit] -= 1
        out.append((net.edge_ids[o], net.edge_ids[d], round(net.length_m[o] / 2, 2),
                    round(net.length_m[d] / 2, 2)))
    return [(f"od{i:03d}", *row) for i, row in enumerate(out)]


def write_od(path: Path, rows) -> Path:
    path = Path(path)
    with atomic(path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "from_edge", "to_edge", "from_pos", "to_pos"])
        w.writerows(rows)
    return path


def check_od(net: Network, path, *, snap_limit_m: float | None = None) -> list:
    """Every row of an O-D file as :class:`~ehubsim.demand.ODPair`: its reason where it
    cannot be walked, and for rows given by lon/lat how far each point snapped."""
    from .demand import SNAP_LIMIT_M

    return read_od(path, net, snap_limit_m=SNAP_LIMIT_M if snap_limit_m is None
                   else snap_limit_m)


def sites(net: Network, modes: Sequence[Mode] = ()) -> list[int]:
    """Edge indices where a hub offering ``modes`` may stand: the edge takes walking and every
    mode, in each one's connected part (as a layout's hub must)."""
    ok = net.main_component[Mode.WALK].copy()
    for m in modes:
        ok &= net.main_component[m]
    return np.flatnonzero(ok).tolist()


def write_sites(net: Network, edges: list[int], csv_path=None, geojson=None) -> None:
    """A CSV (edge, length, and the point halfway along the street in x/y and lon/lat: a hub's
    default position) and/or a GeoJSON of the edges' shapes in lon/lat (which needs a net with
    a projection)."""
    if geojson is not None and not net.has_geo:
        raise InputError("GeoJSON is in lon/lat, and the network has no geo projection",
                         file=net.path, field="--geojson", value=str(geojson))
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(["edge", "length_m", "x", "y", "lon", "lat"])
    for e in edges:
        x, y = net.point_xy(e, float(net.length_m[e]) / 2)  # on the street, not the chord
        lonlat = [round(v, 7) for v in net.xy_to_lonlat(x, y)] if net.has_geo else ["", ""]
        w.writerow([net.edge_ids[e], round(float(net.length_m[e]), 2), round(x, 2),
                    round(y, 2), *lonlat])
    if csv_path is not None:
        with atomic(csv_path, newline="") as fh:
            fh.write(buf.getvalue())
    elif geojson is None:
        sys.stdout.write(buf.getvalue())
    if geojson is not None:
        features = [{"type": "Feature",
                     "properties": {"edge": net.edge_ids[e],
                                    "length_m": round(float(net.length_m[e]), 2)},
                     "geometry": {"type": "LineString", "coordinates": [
                         [round(c, 7) for c in net.xy_to_lonlat(x, y)]
                         for x, y in net.edge_shape(e)]}} for e in edges]
        write_text(geojson, json.dumps({"type": "FeatureCollection",
                                        "features": features}) + "\n")

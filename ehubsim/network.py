"""Per-mode graphs built from a SUMO network, with live edge speeds.

Two kinds of graph, chosen so that every planned leg is one SUMO accepts:

* Vehicle modes ride on an *edge graph*: nodes are SUMO edges, arcs are SUMO connections whose
  from-lane, to-lane, own permissions and internal lanes allow the mode's vClass. The weight
  of an arc e -> e' is the time to cross the junction on the connection's internal lanes (the
  shortest such connection, with SUMO's own routing penalties for turnarounds and minor
  links) and then traverse e'. A
  shortest path from e_a to e_b therefore gives the time from the end of e_a to the end of e_b,
  and the edge list is a route SUMO accepts for that vClass. SUMO vehicles drive the internal
  lanes at their own speed limits (netconvert lowers them for turns); with them, a ride's
  planned length is the distance SUMO reports driven.
* Walking uses the *junction graph*: nodes are junctions, undirected arcs are edges with a lane
  that allows pedestrians. SUMO pedestrians walk an edge in either direction and, on a network
  without walking areas, may move between any two pedestrian edges that meet at a junction
  (SUMO docs, Simulation/Pedestrians), so junction paths are exactly the walks SUMO accepts.
  Where a junction has walking areas and the pedestrian model walks them (striping), each
  sidewalk end there is a node of its own, joined to the others by the shortest way across
  the walking areas and crossings, with the expected waits at signalled crossings
  (:mod:`ehubsim.walkways`; the plan's walk lists the edges, SUMO walks the way between).

Elsewhere walks have no internal lengths: SUMO's nonInteracting pedestrians cross a junction
without walking it (MSPModel_NonInteracting::PState::computeDuration).
"""

from __future__ import annotations

import contextlib
import gc
import hashlib
import json
import logging
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp
import sumolib
from scipy.sparse.csgraph import connected_components

from .errors import NetworkError
from .modes import VEHICLE_MODES, Mode, ModeParams, mode_params
from .walkways import walkways, ways_across

log = logging.getLogger(__name__)

#: Live speeds below this floor (m/s) are raised to it, so a jammed edge is slow, not closed.
MIN_LIVE_SPEED_MPS = 0.5
TURNAROUND_PENALTY_S = 5.0  #: sumo --weights.turnaround-penalty default
MINOR_LINK_PENALTY_S = 1.5  #: sumo --weights.minor-penalty default


@dataclass(frozen=True)
class Snap:
    """A point of the network: an edge and a position along it."""

    edge: str
    pos_m: float
    offset_m: float  #: distance from the snapped point to the point given


class LiveSpeeds:
    """The live half of a network: the last measured mean speed of each edge (m/s; NaN: none,
    the edge is free-flowing), read-only, and a ``version`` that changes whenever they do, so
    that tables built on them know when to refresh. The network's topology never changes."""

    def __init__(self, edge_index: Mapping[str, int], n_edges: int):
        self._index = edge_index
        self.version = 0
        self.values = _frozen(np.full(n_edges, np.nan))
        #: each vehicle mode's pace: its ride times are planned times this (the closed loop
        #: learns it from its own rides, :mod:`ehubsim.loop.pace`; 1: as the speeds give)
        self.pace: Mapping[Mode, float] = dict.fromkeys(VEHICLE_MODES, 1.0)

    def read(self, speeds: Mapping[str, float] | Sequence[float] | np.ndarray) -> np.ndarray:
        """The speeds :meth:`set` would hold after a reading; nothing changes here.
        ``speeds`` maps edge id -> m/s, or is an array aligned with the network's edges. Edges
        not named keep their reading; NaN and negative values are ignored."""
        n = len(self.values)
        if isinstance(speeds, Mapping):
            idx = np.fromiter((self._index.get(k, -1) for k in speeds), dtype=np.int64,
                              count=len(speeds))
            val = np.fromiter(speeds.values(), dtype=float, count=len(speeds))
            keep = idx >= 0
            idx, val = idx[keep], val[keep]
        else:
            val = np.asarray(speeds, dtype=float)
            if val.shape != (n,):
                raise ValueError(f"speeds array must have shape ({n},), got {val.shape}")
            idx = np.arange(n)
        ok = np.isfinite(val) & (val >= 0)
        out = self.values.copy()
        out[idx[ok]] = val[ok]
        return out

    def set(self, measured: np.ndarray, pace: Mapping[Mode, float] | None = None) -> None:
        """Hold ``measured`` (one value per edge, NaN: none) as the current speeds, and
        ``pace`` (per vehicle mode; None: as it is)."""
        self.values = _frozen(np.array(measured, dtype=float))
        if pace is not None:  # never below 1: no ride is planned faster than free flow
            self.pace = {m: max(float(pace.get(m, 1.0)), 1.0) for m in VEHICLE_MODES}
        self.version += 1

    def reset(self) -> None:
        self.set(np.full(len(self.values), np.nan), dict.fromkeys(VEHICLE_MODES, 1.0))


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


class NetGeometry:
    """Where things are on the net: edge shapes, points along edges, lon/lat, and snapping a
    point to the nearest edge (a base of :class:`Network`, which sets what it reads)."""

    path: Path
    edge_ids: list[str]
    edge_index: dict[str, int]
    from_node: np.ndarray
    to_node: np.ndarray
    length_m: np.ndarray
    has_geo: bool
    main_component: dict[Mode, np.ndarray]
    _topo: dict
    _proj: Any
    _segments: np.ndarray | None

    @property
    def n_edges(self) -> int:
        return len(self.edge_ids)

    def index_of(self, edge_id: str) -> int | None:
        return self.edge_index.get(edge_id)

    def lonlat_to_xy(self, lon: float, lat: float, *, file=None, field=None) -> tuple[float, float]:
        if not self.has_geo:
            raise NetworkError("lon/lat given but the network has no geo projection",
                               file=file, field=field, value=(lon, lat))
        x, y = self._projection()(lon, lat)
        return float(x + self._topo["offset"][0]), float(y + self._topo["offset"][1])

    def xy_to_lonlat(self, x: float, y: float) -> tuple[float, float]:
        """Longitude and latitude of a network point (the net must have a projection)."""
        if not self.has_geo:
            raise NetworkError("the network has no geo projection", file=self.path,
                               field="location.projParameter", value="!")
        off = self._topo["offset"]
        lon, lat = self._projection()(x - off[0], y - off[1], inverse=True)
        return float(lon), float(lat)

    def _projection(self):
        """The net's projection, as sumolib builds it (``location.projParameter``; the
        ``netOffset`` is added to its x/y)."""
        if self._proj is None:
            import pyproj

            self._proj = pyproj.Proj(projparams=str(self._topo["proj"]))
        return self._proj

    def edge_shape(self, edge: int) -> np.ndarray:
        """(n, 2) network coordinates of an edge's shape."""
        start = self._topo["shape_start"]
        return self._topo["shape_xy"][start[edge]:start[edge + 1]]

    def point_xy(self, edge: int, pos_m: float) -> tuple[float, float]:
        """Network coordinates of the point ``pos_m`` along an edge (its shape, scaled to the
        edge's length as SUMO does)."""
        shape = self.edge_shape(edge)
        seg = np.hypot(*np.diff(shape, axis=0).T)
        total = float(seg.sum())
        if total <= 0:
            return float(shape[0, 0]), float(shape[0, 1])
        d = min(max(pos_m, 0.0), float(self.length_m[edge])) * total / float(self.length_m[edge])
        k = min(int(np.searchsorted(np.cumsum(seg), d)), len(seg) - 1)
        before = float(seg[:k].sum())
        t = (d - before) / seg[k] if seg[k] > 0 else 0.0
        x, y = shape[k] + t * (shape[k + 1] - shape[k])
        return float(x), float(y)

    def _segment_table(self):
        if self._segments is None:
            rows = []
            for i in range(self.n_edges):
                shape = self.edge_shape(i)
                seglen = np.hypot(*np.diff(shape, axis=0).T)
                total = seglen.sum()
                scale = self.length_m[i] / total if total > 0 else 0.0
                start = np.concatenate([[0.0], np.cumsum(seglen)[:-1]]) * scale
                for k in range(len(shape) - 1):
                    rows.append((i, *shape[k], *shape[k + 1], start[k], seglen[k] * scale))
            self._segments = np.array(rows, dtype=float)
        return self._segments

    def snap(self, x: float, y: float, modes: Sequence[Mode] = (Mode.WALK,)) -> Snap:
        """The nearest point on an edge that allows every mode in ``modes`` and lies in each
        mode's largest connected component."""
        seg = self._segment_table()
        ok = np.ones(self.n_edges, dtype=bool)
        for mode in modes:
            ok &= self.main_component[mode]
        seg = seg[ok[seg[:, 0].astype(int)]]
        if seg.size == 0:
            raise NetworkError(f"no edge allows all of {[str(m) for m in modes]}",
                               file=self.path)
        p0, p1 = seg[:, 1:3], seg[:, 3:5]
        d = p1 - p0
        dd = np.einsum("ij,ij->i", d, d)
        t = np.clip(np.einsum("ij,ij->i", np.array([x, y]) - p0, d) / np.where(dd > 0, dd, 1), 0, 1)
        proj = p0 + d * t[:, None]
        dist = np.hypot(proj[:, 0] - x, proj[:, 1] - y)
        k = int(np.argmin(dist))
        edge = int(seg[k, 0])
        pos = float(np.clip(seg[k, 5] + t[k] * seg[k, 6], 0.0, self.length_m[edge]))
        return Snap(self.edge_ids[edge], pos, float(dist[k]))

    def edge_endpoints_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """(E, 2) arrays of the from- and to-junction coordinates of every edge."""
        xy = self._topo["node_xy"]
        return xy[self.from_node], xy[self.to_node]


class Network(NetGeometry):
    """The SUMO network as graphs per mode: its fixed topology (read-only arrays, built once
    per net file and cached) and its :class:`LiveSpeeds` (:attr:`speeds`).

    Parameters
    ----------
    net_file : path of a SUMO ``.net.xml`` (or ``.net.xml.gz``).
    params : per-mode parameters (see :func:`ehubsim.modes.mode_params`).
    """

    def __init__(self, net_file: str | Path, params: Mapping[Mode, ModeParams] | None = None, *,
                 cache: bool = True):
        self.path = Path(net_file)
        if not self.path.is_file():
            raise NetworkError("network file not found", file=self.path, field="(path)",
                               value=str(self.path))
        self.params = dict(params or mode_params())
        topo = load_topology(self.path, self.params, cache=cache)
        self._topo = topo
        self.edge_ids: list[str] = topo["edge_ids"].tolist()
        self.edge_index: dict[str, int] = {eid: i for i, eid in enumerate(self.edge_ids)}
        self.node_ids: list[str] = topo["node_ids"].tolist()
        self.from_node = topo["from_node"]
        self.to_node = topo["to_node"]
        self.length_m = topo["length_m"]
        self.has_geo = bool(topo["has_geo"])
        #: walking areas on the net (SUMO's pedestrian network; the walking graph here joins
        #: any two pedestrian edges at a junction instead)
        self.walkingareas = int(topo["walkingareas"])
        self._proj: Any = None  # a pyproj.Proj, made on first use
        self.allows = {m: topo[f"allows/{m.value}"] for m in Mode}
        #: edge id -> length (m) of the edges pedestrians may use: every query's places are
        #: looked up here (``routing.base.invalid_query``)
        self.walk_length_m: dict[str, float] = {
            e: float(x) for e, x, ok in zip(self.edge_ids, self.length_m.tolist(),
                                            self.allows[Mode.WALK].tolist(), strict=True) if ok}
        self.lane_speed_mps = {m: topo[f"lane_speed/{m.value}"] for m in Mode}
        self._arcs = {m: (topo[f"arc_src/{m.value}"], topo[f"arc_dst/{m.value}"])
                      for m in VEHICLE_MODES}
        self._via_m = {m: topo[f"via_m/{m.value}"] for m in VEHICLE_MODES}
        self._via_s = {m: topo[f"via_s/{m.value}"] for m in VEHICLE_MODES}
        self._arc_keys: dict[Mode, np.ndarray] = {}
        self._in_arcs: dict[Mode, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        #: the walking node at each end of every edge (a junction, or on a net with walking
        #: areas each sidewalk end), and the junction of every walking node
        #: (:mod:`ehubsim.walkways`)
        walk = self.params[Mode.WALK]
        through = walk.walking_areas is not False
        key = "walk" if through else "plain_walk"  # SUMO's pedestrian model decides
        self.walk_from, self.walk_to = topo[f"{key}_from"], topo[f"{key}_to"]
        self.walk_junction = topo["walk_junction"] if through else np.arange(self.n_nodes)
        #: metres of walking each edge walked costs on top of its length (``edge_s`` at the
        #: walking speed): every piece of an edge walked is one edge, so a walk's planned
        #: time is (metres + walk_edge_m x edges) / speed (:meth:`walked_m`)
        self.walk_edge_m = float(walk.edge_s or 0.0) * walk.plan_speed_mps
        walk_edge = topo[f"{key}_edge"]
        metres = self.length_m[walk_edge]
        arcs = [(topo[f"{key}_u"], topo[f"{key}_v"], metres + self.walk_edge_m, metres,
                 walk_edge)]
        if through:  # the ways across junctions: metres, and the lights' waits at walking pace
            iu, iv, cost = ways_across(
                topo["walk_point_node"], topo["walk_point_junction"], topo["walk_piece_a"],
                topo["walk_piece_b"],
                topo["walk_piece_m"] + topo["walk_piece_wait_s"] * walk.plan_speed_mps)
            arcs.append((iu, iv, cost, cost, np.full(iu.size, -1, dtype=np.int64)))
        (self._walk_u, self._walk_v, self._walk_cost, self.walk_arc_m,
         self.walk_arc_edge) = _cheapest(arcs)
        #: the edge of each walking arc between two walking nodes, -1 for a way across a
        #: junction (SUMO walks its walking areas and crossings itself)
        self.walk_pair_edge: dict[tuple[int, int], int] = dict(zip(
            zip(self._walk_u.tolist(), self._walk_v.tolist(), strict=True),
            self.walk_arc_edge.tolist(), strict=True))
        self.opposite = _opposites(self.from_node, self.to_node, self.length_m)
        for a in (self.from_node, self.to_node, self.length_m, self.opposite, self._walk_u,
                  self.walk_from, self.walk_to, self.walk_junction, self.walk_arc_edge,
                  self.walk_arc_m, self._walk_v, self._walk_cost, *self.allows.values(),
                  *self.lane_speed_mps.values(), *self._via_m.values(), *self._via_s.values(),
                  *(a for pair in self._arcs.values() for a in pair)):
            a.flags.writeable = False

        self.speeds = LiveSpeeds(self.edge_index, self.n_edges)
        # free flow: the lane limit, at most the mode's top speed, less what its driver loses
        self._free = {m: np.maximum(np.minimum(self.lane_speed_mps[m], self.params[m].speed_mps)
                                    - self.params[m].cruise_loss_mps, MIN_LIVE_SPEED_MPS)
                      for m in VEHICLE_MODES}
        self._free_time: dict[Mode, tuple[float, np.ndarray]] = {}  # (pace, at free flow)
        self._length_graphs = {m: self._edge_graph(m, length=True) for m in VEHICLE_MODES}
        self._graphs: dict[Mode, tuple[int, sp.csr_matrix]] = {}  # (speeds' version, graph)
        self.main_component = self._components()
        self._segments: np.ndarray | None = None

    # ----------------------------------------------------------------- graphs
    @property
    def n_nodes(self) -> int:
        return len(self.node_ids)

    @property
    def n_walk_nodes(self) -> int:
        """Nodes of the walking graph: the junctions, then the further walking nodes of
        junctions whose walking areas do not all join (:attr:`walk_from`)."""
        return len(self.walk_junction)

    def ride_speed_mps(self, mode: Mode, measured: np.ndarray | None = None,
                       pace: float | None = None) -> np.ndarray:
        """Planning speed per edge for a vehicle mode (0 where the mode may not go): its
        free-flow speed (the lane limit, at most the mode's own speed), capped by the edge's
        measured mean speed (:meth:`update_speeds`; default the current ones) but never below
        :data:`MIN_LIVE_SPEED_MPS`, times the mode's calibrated ``speed_factor``, over its
        ``pace`` (default the current one, :attr:`LiveSpeeds.pace`)."""
        m = self.speeds.values if measured is None else measured
        pace = self.speeds.pace[mode] if pace is None else pace
        free = self._free[mode]
        speed = np.where(np.isnan(m), free, np.maximum(np.fmin(free, m), MIN_LIVE_SPEED_MPS))
        # x / 1.0 is x exactly: at pace 1 the speeds are the unpaced ones to the bit
        return np.where(self.allows[mode], speed * self.params[mode].speed_factor / pace, 0.0)

    def edge_time_s(self, mode: Mode, measured: np.ndarray | None = None,
                    pace: float | None = None) -> np.ndarray:
        """Time to traverse each edge by ``mode`` (inf where not allowed), under ``measured``
        speeds (:meth:`measured_speeds`) and ``pace`` (default the current ones)."""
        if mode is Mode.WALK:
            return np.where(self.allows[Mode.WALK],
                            self.length_m / self.params[mode].plan_speed_mps,
                            np.inf)
        speed = self.ride_speed_mps(mode, measured, pace)
        with np.errstate(divide="ignore"):
            return np.where(speed > 0, self.length_m / np.where(speed > 0, speed, 1.0), np.inf)

    def delay_s(self, mode: Mode) -> np.ndarray:
        """Seconds each edge takes by ``mode`` now beyond its free-flow time at the mode's
        pace (0 where the mode may not go): what the live speeds add."""
        pace = self.speeds.pace[mode]
        held = self._free_time.get(mode)
        if held is None or held[0] != pace:
            held = self._free_time[mode] = (pace, self.edge_time_s(
                mode, np.full(self.n_edges, np.nan)))
        free = held[1]
        now = self.edge_time_s(mode)
        return np.where(self.allows[mode], now - np.where(self.allows[mode], free, 0.0), 0.0)

    def arc_times(self, mode: Mode, measured: np.ndarray | None = None,
                  pace: float | None = None) -> np.ndarray:
        """A ride graph's arc times (s, in its data order) under ``measured`` speeds
        (:meth:`measured_speeds`) and ``pace`` (default the current ones): the junction's
        time and the next edge's, both at the pace."""
        pace = self.speeds.pace[mode] if pace is None else pace
        return self.edge_time_s(mode, measured, pace)[self._arcs[mode][1]] \
            + (self._via_s[mode] + self.params[mode].junction_s) * pace

    def _edge_graph(self, mode: Mode, *, length: bool = False) -> sp.csr_matrix:
        src, dst = self._arcs[mode]
        w = self.length_m[dst] + self._via_m[mode] if length else self.arc_times(mode)
        indptr = np.zeros(self.n_edges + 1, dtype=np.int64)
        np.add.at(indptr, src + 1, 1)
        indptr = np.cumsum(indptr)
        return sp.csr_matrix((w, dst, indptr), shape=(self.n_edges, self.n_edges))

    def ride_graph(self, mode: Mode) -> sp.csr_matrix:
        """Edge graph of a vehicle mode under the current speeds; an arc weighs the time (s)
        across the junction and along its target edge. Its data are in arc order
        (:meth:`arc_positions`). A new graph for each version of the speeds (sharing the
        structure of the length graph), never one rewritten in place."""
        held = self._graphs.get(mode)
        if held is None or held[0] != self.speeds.version:
            shape = self._length_graphs[mode]
            graph = sp.csr_matrix((_frozen(self.arc_times(mode)), shape.indices, shape.indptr),
                                  shape=shape.shape)
            held = self._graphs[mode] = (self.speeds.version, graph)
        return held[1]

    def top_speed_mps(self, mode: Mode) -> float:
        """No ride of ``mode`` is planned faster than this (m/s), on an edge or a junction (a
        pace is never below 1)."""
        return float(max(self.params[mode].speed_mps,
                         self._free[mode].max(initial=0.0) * self.params[mode].speed_factor))

    @property
    def speed_version(self) -> int:
        """The version of :attr:`speeds` (tables built on other speeds are stale)."""
        return self.speeds.version

    def ride_length_graph(self, mode: Mode) -> sp.csr_matrix:
        """The same edge graph weighted by length (m): internal lanes and the target edge."""
        return self._length_graphs[mode]

    def via(self, mode: Mode) -> tuple[np.ndarray, np.ndarray]:
        """(metres, seconds) across the junction of each arc, in arc order."""
        return self._via_m[mode], self._via_s[mode]

    def in_arcs(self, mode: Mode) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Arcs by target edge: (indptr, source edge, arc position); the arcs into edge f are
        ``indptr[f]:indptr[f + 1]``."""
        if mode not in self._in_arcs:
            src, dst = self._arcs[mode]
            order = np.argsort(dst, kind="stable")
            indptr = np.concatenate([[0], np.cumsum(np.bincount(dst, minlength=self.n_edges))])
            self._in_arcs[mode] = (indptr, src[order], order)
        return self._in_arcs[mode]

    def arc_positions(self, mode: Mode, edges: Sequence[int]) -> np.ndarray:
        """Positions, in the data of both ride graphs of ``mode``, of the arcs between
        consecutive ``edges`` (arcs are sorted by (from, to), so their keys are too)."""
        keys = self._arc_keys.get(mode)
        if keys is None:
            src, dst = self._arcs[mode]
            keys = self._arc_keys[mode] = src * self.n_edges + dst
        e = np.asarray(edges, dtype=np.int64)
        return np.searchsorted(keys, e[:-1] * self.n_edges + e[1:])

    def ride_length(self, mode: Mode, edges: Sequence[int], from_pos: float,
                    to_pos: float) -> float:
        """Metres of a ride over edge indices ``edges`` from ``from_pos`` on the first to
        ``to_pos`` on the last, junctions included."""
        if len(edges) == 1:
            return float(to_pos - from_pos)
        junctions = self._length_graphs[mode].data[self.arc_positions(mode, edges)].sum()
        return float(self.length_m[edges[0]] - from_pos + junctions
                     - (self.length_m[edges[-1]] - to_pos))

    def far_side(self, edges: np.ndarray, pos: np.ndarray, mode: Mode
                 ) -> tuple[np.ndarray, np.ndarray]:
        """The same points of two-way streets seen from their other edge: (edge, position) on
        the :attr:`opposite` edge at the same distance from each junction (-1 and NaN where
        the street has no opposite edge that ``mode`` and pedestrians may both use)."""
        edges = np.asarray(edges, dtype=np.int64)
        other = self.opposite[edges]
        o = np.maximum(other, 0)
        ok = (other >= 0) & self.allows[mode][o] & self.allows[Mode.WALK][o] \
            & ((self.walk_to[edges] == self.walk_from[o])  # a walker crosses to it at a
               | (self.walk_from[edges] == self.walk_to[o]))  # junction SUMO joins them at
        other = np.where(ok, other, -1)
        back = self.length_m[np.maximum(other, 0)]
        mirrored = np.clip(back - np.asarray(pos, dtype=float), 0.0, back)
        return other, np.where(ok, mirrored, np.nan)

    def walk_arcs(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Undirected arcs (u, v, planning metres) between walking nodes (:attr:`walk_from`):
        an edge's length plus :attr:`walk_edge_m`, or a way across a junction's walking areas
        and crossings with its lights' expected waits at the walking speed
        (:attr:`walk_arc_edge` -1)."""
        return self._walk_u, self._walk_v, self._walk_cost

    def walked_m(self, edges: int, cost_m: float) -> float:
        """The metres walked of a walk over ``edges`` edges whose planning length (each
        edge's metres plus :attr:`walk_edge_m`, the ways across junctions) is ``cost_m``
        (a signalled crossing's wait counts as the metres walked in it)."""
        return max(float(cost_m) - self.walk_edge_m * edges, 0.0)

    def walk_edge_between(self, u: int, v: int) -> int:
        """Index of the shortest pedestrian edge joining walking nodes u and v, -1 where they
        are joined across a junction."""
        return self.walk_pair_edge[(min(u, v), max(u, v))]

    # ------------------------------------------------------------ live speeds
    def measured_speeds(self, speeds: Mapping[str, float] | Sequence[float] | np.ndarray
                        ) -> np.ndarray:
        """The measured edge speeds (m/s per edge, NaN: not measured) that
        :meth:`update_speeds` would set; nothing changes here (:meth:`LiveSpeeds.read`). A
        reading is an edge's mean speed over every vehicle on it (SUMO gives an empty edge's
        limit): it caps each mode's free-flow speed there."""
        return self.speeds.read(speeds)

    def update_speeds(self, speeds: Mapping[str, float] | Sequence[float] | np.ndarray,
                      pace: Mapping[Mode, float] | None = None) -> None:
        """Set the measured edge speeds (see :meth:`measured_speeds`) and, given, each vehicle
        mode's pace (:attr:`LiveSpeeds.pace`); the ride graphs follow."""
        self.speeds.set(self.speeds.read(speeds), pace)

    def reset_speeds(self) -> None:
        """Forget every reading: each mode rides at its free-flow speed again."""
        self.speeds.reset()

    # -------------------------------------------------------------- components
    def _components(self) -> dict[Mode, np.ndarray]:
        """Edges in the largest strongly connected component of each mode."""
        comp: dict[Mode, np.ndarray] = {}
        for mode in VEHICLE_MODES:
            allowed = self.allows[mode]
            graph = self._length_graphs[mode]
            if not allowed.any():
                comp[mode] = allowed.copy()
                continue
            _, labels = connected_components(graph, directed=True, connection="strong")
            counts = np.bincount(labels[allowed])
            comp[mode] = allowed & (labels == counts.argmax())
        allowed = self.allows[Mode.WALK]
        if allowed.any():
            u, v, _ = self.walk_arcs()
            n = self.n_walk_nodes
            g = sp.coo_matrix((np.ones(u.size), (u, v)), shape=(n, n))
            _, labels = connected_components(g, directed=False)
            big = np.bincount(labels[self.walk_from[allowed]]).argmax()
            comp[Mode.WALK] = allowed & (labels[self.walk_from] == big)
        else:
            comp[Mode.WALK] = allowed.copy()
        return comp

    def shared_lane_share(self, mode: Mode) -> float:
        """The share of the edges ``mode`` may ride (by length) where it has one lane, and
        shares it with another vehicle mode: there, in SUMO's lane model, it cannot pass."""
        allowed = self.allows[mode]
        shared = self._topo[f"shared/{mode.value}"] & allowed
        total = float(self.length_m[allowed].sum())
        return float(self.length_m[shared].sum()) / total if total > 0 else 0.0

    def component_shares(self) -> dict[Mode, float]:
        """Share of each mode's edges that lie in its largest strongly connected component."""
        return {m: float(self.main_component[m].sum() / max(self.allows[m].sum(), 1))
                for m in Mode}

    def __repr__(self) -> str:
        return f"Network({self.path.name!r}, edges={self.n_edges}, junctions={self.n_nodes})"


def _cheapest(arcs: Sequence[tuple[np.ndarray, ...]]) -> tuple[np.ndarray, ...]:
    """(u, v, cost, metres, edge) undirected arcs, u < v, the cheapest of each pair, sorted."""
    u, v, cost, metres, edge = (np.concatenate(x) for x in zip(*arcs, strict=True))
    lo, hi = np.minimum(u, v), np.maximum(u, v)
    order = np.lexsort((edge, cost, hi, lo))
    lo, hi, cost, metres, edge = (x[order] for x in (lo, hi, cost, metres, edge))
    first = np.ones(lo.size, dtype=bool)
    first[1:] = (lo[1:] != lo[:-1]) | (hi[1:] != hi[:-1])
    return (lo[first].astype(np.int64), hi[first].astype(np.int64),
            cost[first].astype(float), metres[first].astype(float),
            edge[first].astype(np.int64))


def _opposites(from_node: np.ndarray, to_node: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Per edge, the edge of the same street the other way (from its end junction back to
    its start, of a length within 5 % or 2 m of its own; the nearest in length where there are
    several), -1 where there is none: the two edges of a two-way street."""
    out = np.full(from_node.size, -1, dtype=np.int64)
    by_ends: dict[tuple[int, int], list[int]] = {}
    for e, key in enumerate(zip(from_node.tolist(), to_node.tolist(), strict=True)):
        by_ends.setdefault(key, []).append(e)
    for e, (u, v) in enumerate(zip(from_node.tolist(), to_node.tolist(), strict=True)):
        back = by_ends.get((v, u), [])
        near = [f for f in back if f != e
                and abs(length[f] - length[e]) <= max(2.0, 0.05 * length[e])]
        if near:
            out[e] = min(near, key=lambda f: (abs(length[f] - length[e]), f))
    mutual = out >= 0
    mutual[mutual] = out[out[mutual]] == np.flatnonzero(mutual)
    return np.where(mutual, out, -1)


def _turn_penalty_s(direction: str, state: str, signalised: bool) -> float:
    """SUMO's routing penalty (s) for a connection: direction 't' is a turnaround; an upper-case
    link state has priority."""
    if direction == "t":
        return TURNAROUND_PENALTY_S
    return 0.0 if signalised or state.isupper() else MINOR_LINK_PENALTY_S


#: link states at which an arriving vehicle stops: red, yellow (it stops if it can), red-yellow
_STOP_STATES = frozenset("ryu")


def signal_wait_s(phases: Sequence[tuple[float, str]], link: int) -> float:
    """The expected wait (s) at a traffic light's link for a vehicle arriving at a uniformly
    random moment of its cycle: each uninterrupted stretch of ``r`` seconds in which the link
    stops traffic (cyclically: the last phase runs on into the first) makes an arrival in it
    wait ``r / 2`` on average, so the cycle's mean wait is the sum of r^2 / 2 over the cycle C.
    ``phases`` are the programme's (duration, state); a link that never lets traffic go waits
    half a cycle (SUMO would teleport it; no plan should count on it)."""
    cycle = sum(d for d, _ in phases)
    stop = [(d, len(s) > link and s[link] in _STOP_STATES) for d, s in phases]
    if cycle <= 0 or not any(stop_ for _, stop_ in stop):
        return 0.0
    if all(stop_ for _, stop_ in stop):
        return cycle / 2
    first_go = next(n for n, (_, stop_) in enumerate(stop) if not stop_)
    stop = stop[first_go:] + stop[:first_go]  # start on a green: no stretch is cut in two
    total, run = 0.0, 0.0
    for d, stop_ in [*stop, (0.0, False)]:
        if stop_:
            run += d
        else:
            total, run = total + run * run / 2, 0.0
    return total / cycle


def _signal_wait(net, conn, waits: dict, link: int | None = None) -> float:
    """:func:`signal_wait_s` of the connection's link (or its ``link``-th) in its traffic
    light's first programme (0 for a link no traffic light controls); ``waits`` keeps them
    per (light, link)."""
    tls = conn.getTLSID()
    if not tls:
        return 0.0
    key = (tls, conn.getTLLinkIndex() if link is None else link)
    if key not in waits:
        programs = net.getTLS(tls).getPrograms()
        program = programs.get("0") or next(iter(programs.values()), None)
        phases = [(float(p.duration), p.state) for p in program.getPhases()] if program else []
        waits[key] = signal_wait_s(phases, key[1]) if key[1] >= 0 else 0.0
    return waits[key]


def _via(net, conn, vclass: str, cap_mps: float, waits: dict) -> tuple[float, float] | None:
    """(metres, seconds) along a connection's internal lanes, each driven at its speed limit
    or the mode's top speed (an internal junction splits them into a chain), plus the
    expected wait at its traffic light (:func:`signal_wait_s`) and SUMO's own
    routing penalties: 5 s for a turnaround, 1.5 s for a minor link without a traffic light
    (sumo's --weights.turnaround-penalty and --weights.minor-penalty defaults). None where
    ``vclass`` may not take it: SUMO checks the from- and to-lane, the connection's own
    ``allow``/``disallow`` (netconvert writes them, e.g. at joined junctions) and every
    internal lane."""
    if not (conn.allows(vclass) and conn.getFromLane().allows(vclass)
            and conn.getToLane().allows(vclass)):
        return None
    metres = 0.0
    secs = _turn_penalty_s(conn.getDirection(), conn.getState(), bool(conn.getTLSID())) \
        + _signal_wait(net, conn, waits)
    via = conn.getViaLaneID()
    while via:
        lane = net.getLane(via)
        if not lane.allows(vclass):
            return None
        metres += lane.getLength()
        secs += lane.getLength() / min(lane.getSpeed(), cap_mps)
        nxt = lane.getOutgoing()
        via = nxt[0].getViaLaneID() if nxt else ""
    return metres, secs



# ------------------------------------------------------------------ topology and its cache
CACHE_VERSION = 10  #: bump when the topology's arrays change meaning (10: shared lanes)


def load_topology(path: Path, params: Mapping[Mode, ModeParams], *, cache: bool = True) -> dict:
    """The fixed part of a net (edges, junctions, lanes per vClass, connections with their
    junction crossings, walking pairs, shapes, projection) as arrays: read from the cache
    beside the net (``<net>.ehubsim.npz``) when its key (the net file's SHA-256, the modes'
    vClasses and top speeds, :data:`CACHE_VERSION`) matches, else parsed with sumolib and
    cached there (where the folder is writable)."""
    key = _cache_key(path, params)
    where = path.with_name(path.name + ".ehubsim.npz")
    if cache and where.is_file():
        try:
            with np.load(where, allow_pickle=False) as z:
                if str(z["key"]) == key:
                    return {k: z[k] for k in z.files}
        except (OSError, ValueError, KeyError) as exc:
            log.info("net cache %s unreadable (%s): parsing the net", where, exc)
    topo = _parse(path, params)
    # sumolib's net is one web of reference cycles (edges, lanes, nodes, connections) that
    # only a full collection frees, and none came for the run: on the 57,120-edge city its
    # ~3.4 GB stayed beside SUMO's own net through the first closed loop (9.15 GB peak, 5.73
    # from the cache); on Dublin 330 MB
    gc.collect()
    if cache:
        tmp = where.with_name(f".{where.name}.{os.getpid()}.tmp.npz")
        try:
            np.savez(tmp, key=np.array(key), **topo)
            os.replace(tmp, where)
        except OSError as exc:  # a read-only folder: no cache, same result
            log.info("net cache not written (%s)", exc)
            with contextlib.suppress(OSError):
                tmp.unlink()
    return topo


def _cache_key(path: Path, params: Mapping[Mode, ModeParams]) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    modes = {m.value: [params[m].vclass, params[m].speed_mps] for m in Mode}
    return f"{CACHE_VERSION}:{digest.hexdigest()}:{json.dumps(modes, sort_keys=True)}"


def _parse(path: Path, params: Mapping[Mode, ModeParams]) -> dict:
    """The topology arrays of a SUMO net, read with sumolib."""
    try:
        net = sumolib.net.readNet(str(path), withConnections=True, withInternal=True,
                                  withPedestrianConnections=True, withPrograms=True)
    except Exception as exc:  # sumolib raises bare Exceptions and SAX errors
        raise NetworkError("cannot read SUMO network", file=path, field="(contents)",
                           value=str(exc)[:200]) from None
    edges = [e for e in net.getEdges(withInternal=False) if e.getFunction() == ""]
    if not edges:
        raise NetworkError("network has no normal edges", file=path, field="edges", value=0)
    edge_ids = [e.getID() for e in edges]
    edge_index = {eid: i for i, eid in enumerate(edge_ids)}
    nodes = sorted({e.getFromNode().getID() for e in edges}
                   | {e.getToNode().getID() for e in edges})
    node_index = {n: i for i, n in enumerate(nodes)}
    topo: dict[str, np.ndarray] = {
        "edge_ids": np.array(edge_ids, dtype=str), "node_ids": np.array(nodes, dtype=str),
        "from_node": np.array([node_index[e.getFromNode().getID()] for e in edges],
                              dtype=np.int64),
        "to_node": np.array([node_index[e.getToNode().getID()] for e in edges], dtype=np.int64),
        "length_m": np.array([e.getLength() for e in edges], dtype=float),
        "has_geo": np.array(bool(net.hasGeoProj())),
        "walkingareas": np.array(sum(e.getFunction() == "walkingarea"
                                     for e in net.getEdges(withInternal=True))),
        "proj": np.array(net._location.get("projParameter", "!") if net.hasGeoProj() else "!"),
        "offset": np.array(net.getLocationOffset(), dtype=float),
        "node_xy": np.array([net.getNode(n).getCoord()[:2] for n in nodes], dtype=float),
    }
    shapes = [np.asarray(e.getShape(), dtype=float)[:, :2] for e in edges]
    topo["shape_start"] = np.concatenate([[0], np.cumsum([len(sh) for sh in shapes])]
                                         ).astype(np.int64)
    topo["shape_xy"] = np.concatenate(shapes) if shapes else np.zeros((0, 2))
    vclasses = {m: params[m].vclass for m in Mode}
    for mode, vclass in vclasses.items():
        allow = np.zeros(len(edges), dtype=bool)
        speed = np.zeros(len(edges))
        for i, e in enumerate(edges):
            lanes = [ln for ln in e.getLanes() if ln.allows(vclass)]
            if lanes:
                allow[i] = True
                speed[i] = max(ln.getSpeed() for ln in lanes)
        topo[f"allows/{mode.value}"] = allow
        topo[f"lane_speed/{mode.value}"] = speed
    for mode in VEHICLE_MODES:  # edges where the mode has one lane, shared with another mode
        others = [vclasses[m] for m in VEHICLE_MODES if m is not mode]
        topo[f"shared/{mode.value}"] = np.array([
            len(own := [ln for ln in e.getLanes() if ln.allows(vclasses[mode])]) == 1
            and any(own[0].allows(v) for v in others) for e in edges], dtype=bool)
    # vehicle edge graphs: unique (from edge, to edge) pairs per mode, in row order, each with
    # the length and time of its shortest connection's internal lanes
    for mode in VEHICLE_MODES:
        vclass, cap = vclasses[mode], params[mode].speed_mps
        allow = topo[f"allows/{mode.value}"]
        pairs: dict[tuple[int, int], tuple[float, float]] = {}
        waits: dict[tuple[str, int], float] = {}
        for i, e in enumerate(edges):
            if not allow[i]:
                continue
            for to_edge, conns in e.getOutgoing().items():
                j = edge_index.get(to_edge.getID())
                if j is None or not allow[j]:
                    continue
                vias = [v for c in conns if (v := _via(net, c, vclass, cap, waits)) is not None]
                if vias:
                    pairs[(i, j)] = min(vias)
        keys = sorted(pairs)
        arr = np.array(keys, dtype=np.int64).reshape(-1, 2)
        topo[f"arc_src/{mode.value}"] = arr[:, 0].copy()
        topo[f"arc_dst/{mode.value}"] = arr[:, 1].copy()
        topo[f"via_m/{mode.value}"] = np.array([pairs[k][0] for k in keys], dtype=float)
        topo[f"via_s/{mode.value}"] = np.array([pairs[k][1] for k in keys], dtype=float)
    # walking graphs, undirected, the shortest pedestrian edge per pair of walking nodes: through
    # the walking areas (walk_*), and by the junction rule (plain_walk_*: junctions only)
    lights: dict[tuple[str, int], float] = {}
    ways = walkways(net, edges, node_index, topo["allows/walk"],
                    lambda c, link: _signal_wait(net, c, lights, link))
    walk_from, walk_to = ways.walk_from, ways.walk_to
    topo["walk_junction"] = ways.junction
    for name in ("point_node", "point_junction", "piece_a", "piece_b", "piece_m",
                 "piece_wait_s"):
        topo[f"walk_{name}"] = getattr(ways, name)
    length = topo["length_m"]
    for key, ends in (("walk", (walk_from, walk_to)),
                      ("plain_walk", (topo["from_node"], topo["to_node"]))):
        topo[f"{key}_from"], topo[f"{key}_to"] = ends
        best: dict[tuple[int, int], int] = {}
        for i in np.flatnonzero(topo["allows/walk"]).tolist():
            ju, jv = int(ends[0][i]), int(ends[1][i])
            if ju == jv:
                continue
            pair = (min(ju, jv), max(ju, jv))
            if pair not in best or length[i] < length[best[pair]]:
                best[pair] = i
        keys = sorted(best)
        topo[f"{key}_u"] = np.array([k[0] for k in keys], dtype=np.int64)
        topo[f"{key}_v"] = np.array([k[1] for k in keys], dtype=np.int64)
        topo[f"{key}_edge"] = np.array([best[k] for k in keys], dtype=np.int64)
    return topo

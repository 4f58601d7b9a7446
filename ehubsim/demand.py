"""Demand: origin-destination rows for routing, and travellers for the simulation."""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path

from ._files import read_csv
from .errors import ODError, ScenarioError
from .journey import Place
from .modes import Mode
from .network import Network

log = logging.getLogger(__name__)
_EDGE_COLS = ("id", "from_edge", "to_edge")
_GEO_COLS = ("id", "from_lon", "from_lat", "to_lon", "to_lat")


@dataclass(frozen=True)
class ODPair:
    """One O-D row: a valid query, or (``reason`` set) an invalid one with its reason."""

    id: str
    origin: Place | None
    destination: Place | None
    reason: str = ""
    #: metres from each given lon/lat to the point it snapped to (rows by coordinates)
    snap_m: tuple[float, float] | None = None

    @property
    def valid(self) -> bool:
        return not self.reason

    @property
    def places(self) -> tuple[Place, Place]:
        """(origin, destination) of a valid row (an invalid one has none: a ValueError)."""
        if self.origin is None or self.destination is None:
            raise ValueError(f"O-D row {self.id} is not valid: {self.reason}")
        return self.origin, self.destination


SNAP_LIMIT_M = 50.0  #: an O-D point given by lon/lat may lie this far from a walkable edge


def read_od(path: str | Path, network: Network, *,
            snap_limit_m: float = SNAP_LIMIT_M) -> list[ODPair]:
    """Read an O-D CSV: ``id,from_edge,to_edge[,from_pos,to_pos]`` or
    ``id,from_lon,from_lat,to_lon,to_lat``.

    A bad file (missing, no usable header, lon/lat on a net without projection) raises
    :class:`ODError`; a bad row becomes an invalid :class:`ODPair` with its reason, a point
    given by lon/lat farther than ``snap_limit_m`` from a walkable edge among them (as hubs
    are held to their snap limit).
    """
    path = Path(path)
    cols, rows = read_csv(path, ODError, "O-D")
    if all(c in cols for c in _EDGE_COLS):
        geo = False
    elif all(c in cols for c in _GEO_COLS):
        geo = True
        if not network.has_geo:
            raise ODError("lon/lat columns given but the network has no geo projection",
                          file=path, field="from_lon")
    else:
        raise ODError(f"header must have columns {list(_EDGE_COLS)} or {list(_GEO_COLS)}",
                      file=path, field="header", value=cols)
    if not rows:
        raise ODError("O-D file has no rows, only a header", file=path, field="rows", value=0)
    pairs = []
    seen = set()
    for n, row in enumerate(rows, start=2):
        rid = (row.get("id") or "").strip() or f"line{n}"
        if rid in seen:
            raise ODError("duplicate O-D id", file=path, field=f"line {n}: id", value=rid)
        seen.add(rid)
        snap = None
        try:
            if geo:
                (o, so), (d, sd) = (_geo_place(network, row, s, snap_limit_m)
                                    for s in ("from", "to"))
                snap = (so, sd)
            else:
                o = _edge_place(network, row, "from")
                d = _edge_place(network, row, "to")
        except _BadRow as bad:
            pairs.append(ODPair(rid, None, None, str(bad), bad.snap_m))
            continue
        if o.edge == d.edge and abs(o.pos_m - d.pos_m) < 1e-6:
            pairs.append(ODPair(rid, o, d, "origin equals destination", snap))
            continue
        pairs.append(ODPair(rid, o, d, snap_m=snap))
    return pairs


class _BadRow(Exception):
    snap_m: tuple[float, float] | None = None


def check_place(network: Network, edge: str, pos: float | None, what: str) -> Place:
    """A walkable place, or :class:`ValueError` saying why not."""
    idx = network.index_of(edge)
    if idx is None:
        raise ValueError(f"unknown {what} edge {edge!r}")
    if not network.allows[Mode.WALK][idx]:
        raise ValueError(f"{what} edge {edge!r} does not allow pedestrians")
    if not network.main_component[Mode.WALK][idx]:
        raise ValueError(f"{what} edge {edge!r} is not connected to the rest of the "
                         "walking network")
    length = float(network.length_m[idx])
    if pos is None:
        pos = length / 2
    if not (math.isfinite(pos) and 0 <= pos <= length):
        raise ValueError(f"{what} position {pos} is beyond edge {edge!r} "
                         f"(length {length:.2f} m)")
    return Place(edge, float(pos))


def _edge_place(network: Network, row, side: str) -> Place:
    edge = (row.get(f"{side}_edge") or "").strip()
    raw = (row.get(f"{side}_pos") or "").strip()
    try:
        pos = float(raw) if raw else None
    except ValueError:
        raise _BadRow(f"{side}_pos is not a number: {raw!r}") from None
    try:
        return check_place(network, edge, pos, side)
    except ValueError as exc:
        raise _BadRow(str(exc)) from None


def _geo_place(network: Network, row, side: str, limit_m: float) -> tuple[Place, float]:
    try:
        lon = float(row[f"{side}_lon"])
        lat = float(row[f"{side}_lat"])
    except (TypeError, ValueError):
        raise _BadRow(f"{side}_lon/{side}_lat are not numbers") from None
    if not (-180 <= lon <= 180 and -90 <= lat <= 90):
        raise _BadRow(f"{side} lon/lat out of range: {lon}, {lat}")
    x, y = network.lonlat_to_xy(lon, lat)
    snap = network.snap(x, y, (Mode.WALK,))
    if not snap.offset_m <= limit_m:
        bad = _BadRow(f"{side} point lies {snap.offset_m:,.0f} m from the nearest walkable "
                      f"edge (limit {limit_m:g} m): is it on this net?")
        bad.snap_m = (snap.offset_m, math.nan) if side == "from" else (math.nan,
                                                                        snap.offset_m)
        raise bad
    return Place(snap.edge, snap.pos_m), snap.offset_m


@dataclass(frozen=True)
class TravellerSpec:
    """A traveller due to enter the simulation."""

    id: str
    depart_s: float
    origin: Place
    destination: Place
    profile: str
    #: the traveller's walking speed as a multiple of the walk mode's (SUMO's speedFactor)
    walk_speed_factor: float = 1.0


@dataclass
class Demand:
    """The travellers of a run, and what was left out of it and why."""

    travellers: list[TravellerSpec]
    #: reason -> number of travellers left out before the run (departure outside the run)
    not_spawned: dict[str, int]
    #: O-D pairs or trip rows that cannot be walked: {"count": n, "first": [[id, reason], ...]}
    invalid_od: dict


def travellers(scenario, network: Network) -> Demand:
    """Every traveller of the run, in departure order, drawn from the scenario's seed.

    Rates give a Poisson process per period; each arrival takes an O-D pair uniformly and a
    profile by the profiles' shares. A trips file gives the travellers explicitly (a missing
    ``profile`` is drawn). Each traveller's walking speed factor is drawn like SUMO's default
    pedestrian speedFactor, normc(1, 0.1, 0.2, 2), from a second stream of the same seed, so
    SUMO's own generator (which background traffic consumes) decides nothing about travellers.
    All draws happen here, before SUMO starts.

    O-D pairs and trip rows that cannot be walked are left out and reported, as ``ehubsim
    route`` does (``strict: true`` in the scenario makes them an error); trips departing
    outside [0, end_s) are left out with a warning and counted in ``not_spawned``.
    """
    import numpy as np

    rng = np.random.default_rng(scenario.seed)
    walk_rng = np.random.default_rng([scenario.seed, 1])
    names = [p.name for p in scenario.profiles]
    shares = np.array([p.share for p in scenario.profiles])
    out: list[TravellerSpec] = []
    bad: list[tuple[str, str]] = []
    skipped: dict[str, int] = {}
    source = scenario.trips if scenario.trips is not None else scenario.od

    def invalid(rid: str, where: str, reason: str) -> None:
        if scenario.strict:
            raise ScenarioError(f"cannot be walked: {reason} (strict: true)", file=source,
                                field=where, value=rid)
        bad.append((rid, reason))

    if scenario.trips is not None:
        _, rows = read_csv(scenario.trips, ScenarioError, "trips")
        for n, row in enumerate(rows, start=2):
            depart = float(row["depart_s"])  # checked with the scenario
            prof = (row.get("profile") or "").strip() or names[rng.choice(len(names), p=shares)]
            if prof not in names:
                raise ScenarioError(f"unknown profile; expected one of {names}",
                                    file=scenario.trips, field=f"line {n}: profile", value=prof)
            factor = _speed_factor(walk_rng)
            try:
                o = check_place(network, row["from_edge"], _opt(row.get("from_pos")), "from")
                d = check_place(network, row["to_edge"], _opt(row.get("to_pos")), "to")
            except ValueError as exc:
                invalid(row["id"], f"line {n}", str(exc))
                continue
            if not 0 <= depart < scenario.end_s:
                why = "departs before 0 s" if depart < 0 else \
                    f"departs at or after the end of the run ({scenario.end_s:g} s)"
                skipped[why] = skipped.get(why, 0) + 1
                continue
            out.append(TravellerSpec(row["id"], depart, o, d, prof, factor))
        out.sort(key=lambda t: (t.depart_s, t.id))
    else:
        pairs = []
        for n, pair in enumerate(read_od(scenario.od, network), start=2):
            if pair.valid:
                pairs.append(pair)
            else:
                invalid(pair.id, f"line {n}", pair.reason)
        if not pairs:
            raise ScenarioError("no O-D pair can be walked", file=scenario.od,
                                field="demand.od", value=len(bad))
        count = 0
        for rate in scenario.rates:
            t = rate.begin_s
            while rate.per_hour > 0:
                t += rng.exponential(3600.0 / rate.per_hour)
                if t >= rate.end_s:
                    break
                pair = pairs[int(rng.integers(len(pairs)))]
                prof = names[int(rng.choice(len(names), p=shares))]
                out.append(TravellerSpec(f"t{count:05d}", round(float(t), 3), *pair.places,
                                         prof, _speed_factor(walk_rng)))
                count += 1
        late = [t for t in out if t.depart_s >= scenario.end_s]
        if late:
            why = f"departs at or after the end of the run ({scenario.end_s:g} s)"
            skipped[why] = len(late)
            out = out[:len(out) - len(late)]
    if bad:
        log.warning("%d %s cannot be walked and are left out, e.g. %s: %s", len(bad),
                    "trip rows" if scenario.trips is not None else "O-D pairs", *bad[0])
    for why, n in skipped.items():
        log.warning("%d travellers are left out: %s", n, why)
    return Demand(out, skipped, {"count": len(bad), "first": [list(b) for b in bad[:5]]})


def _speed_factor(rng) -> float:
    """One draw of normc(1, 0.1, 0.2, 2): SUMO redraws values outside the bounds."""
    while True:
        f = float(rng.normal(1.0, 0.1))
        if 0.2 <= f <= 2.0:
            return round(f, 4)


def _opt(value):
    value = (value or "").strip()
    return float(value) if value else None

"""GBFS (General Bikeshare Feed Specification) in: an operator's feed as a hub layout.

    ehubsim gbfs-import FEED --net NET.net.xml -o layout.yaml

FEED is a ``gbfs.json`` (v2.3 or v3.0) with its files beside it, a folder of them, or a plain
JSON list of stations with ``latitude``/``longitude`` (as Dublin Bikes publishes its list).
Read: ``station_information`` (id, name, lat/lon, capacity, per-type dock capacities),
``station_status`` (vehicles available per type; docks available per type, which with the
stock gives the docks where no capacity per type is given), ``vehicle_types``
(``form_factor`` + ``propulsion_type`` -> mode: an electric-assist bicycle is an e-bike, an
electric standing scooter an e-scooter, an electric car an e-car; others are reported and
skipped) and ``vehicle_status`` / ``free_bike_status`` (each docked vehicle's
``current_fuel_percent``, or ``current_range_meters`` over its type's ``max_range_meters``, as its
charge). Stations snap to the net like hubs given by lon/lat; those that cannot be placed are
listed with the reason, and the import succeeds for the rest.
"""

from __future__ import annotations

import json
import math
from collections import Counter, defaultdict
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeGuard

import yaml

from ._files import read_text
from .errors import GBFSError, LayoutError
from .hubs import SNAP_LIMIT_M, parse_hubs
from .modes import Mode
from .network import Network

#: (form_factor, propulsion_type) -> mode; GBFS 2.3 calls a standing scooter "scooter"
MODES = {("bicycle", "electric_assist"): Mode.EBIKE, ("bicycle", "electric"): Mode.EBIKE,
         ("scooter_standing", "electric"): Mode.ESCOOTER, ("scooter", "electric"): Mode.ESCOOTER,
         ("car", "electric"): Mode.ECAR}


@dataclass
class Imported:
    """The layout's hub entries, and what was left out and why."""

    hubs: list[dict]
    skipped_stations: list[tuple[str, str]] = field(default_factory=list)
    skipped_types: list[tuple[str, str]] = field(default_factory=list)
    version: str = ""
    ranges: dict = field(default_factory=dict)  #: mode -> the feed's max_range_meters
    far_m: list[float] = field(default_factory=list)  #: stations beyond the snap limit: how far

    def layout(self) -> dict:
        return {"hubs": self.hubs}

    def diagnosis(self) -> str:
        """One line on why no station was placed."""
        n = len(self.skipped_stations)
        if not n:
            return "the feed lists no station"
        if len(self.far_m) == n:
            near = min(self.far_m)
            return (f"none of the feed's {n} stations lies near the net (the nearest is "
                    f"{near / 1000:,.1f} km from a usable edge): is it the right net?"
                    if near >= 1000 else f"none of the feed's {n} stations lies within the "
                    f"snap limit of a usable edge (the nearest is {near:,.0f} m away; "
                    "--snap-limit M)")
        reasons = Counter(why if "m away" not in why else "beyond the snap limit"
                          for _, why in self.skipped_stations)
        top = ", ".join(f"{k}: {v}" for k, v in reasons.most_common(3))
        return f"none of the feed's {n} stations could be placed ({top})"


MAX_DEPTH = 64  #: a GBFS document nests 5 deep; a deeper one is no feed


def _json(path: Path):
    text = read_text(path, GBFSError, "GBFS")
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise GBFSError("not JSON", file=path, field=f"(line {exc.lineno})",
                        value=exc.msg) from None
    except RecursionError:
        raise GBFSError(f"JSON nested deeper than {MAX_DEPTH} levels", file=path,
                        field="(contents)", value="depth") from None
    if _depth(doc) > MAX_DEPTH:
        raise GBFSError(f"JSON nested deeper than {MAX_DEPTH} levels", file=path,
                        field="(contents)", value="depth")
    return doc


def _depth(doc) -> int:
    """How deep a parsed JSON document nests (iteratively: any depth is measured)."""
    deepest, stack = 0, [(doc, 1)]
    while stack:
        node, d = stack.pop()
        deepest = max(deepest, d)
        if deepest > MAX_DEPTH:
            return deepest
        if isinstance(node, dict):
            stack.extend((v, d + 1) for v in node.values())
        elif isinstance(node, list):
            stack.extend((v, d + 1) for v in node)
    return deepest


def _count(value, path, where, *, default: int = 0) -> int:
    """A GBFS count (vehicles, docks, capacity): a whole number >= 0, else ``GBFSError``."""
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value) or value < 0 or value != int(value) or value > 10**6:
        raise GBFSError("a count must be a whole number >= 0", file=path, field=where,
                        value=value)
    return int(value)


def _objects(items: list, path: Path, where: str) -> list[dict]:
    for n, item in enumerate(items):
        if not isinstance(item, dict):
            raise GBFSError("must be an object", file=path, field=f"{where}[{n}]",
                            value=type(item).__name__)
    return items


def _data(doc, path: Path, key: str) -> list:
    if not isinstance(doc, dict) or not isinstance(doc.get("data"), dict):
        raise GBFSError("a GBFS file has a 'data' object", file=path, field="data",
                        value=type(doc.get("data") if isinstance(doc, dict) else doc).__name__)
    items = doc["data"].get(key, [])
    if not isinstance(items, list):
        raise GBFSError("must be a list", file=path, field=f"data.{key}",
                        value=type(items).__name__)
    return items


def _text(value) -> str:
    """A GBFS 3.0 localised string (a list of {text, language}) or a 2.x plain string."""
    if isinstance(value, list):
        return next((str(v.get("text", "")) for v in value if isinstance(v, dict)), "")
    return "" if value is None else str(value)


def read_feed(feed: str | Path) -> tuple[str, dict[str, Path]]:
    """(version, {feed name: file}) of a gbfs.json or a folder of GBFS files."""
    feed = Path(feed)
    folder = feed if feed.is_dir() else feed.parent
    index = feed / "gbfs.json" if feed.is_dir() else feed
    files = {p.stem: p for p in folder.glob("*.json")}
    version = ""
    if index.is_file():
        doc = _json(index)
        version = str(doc.get("version", "")) if isinstance(doc, dict) else ""
        if not version:
            raise GBFSError("gbfs.json names no version", file=index, field="version",
                            value=None)
    elif not feed.is_dir():
        raise GBFSError("GBFS feed not found", file=feed, field="(path)", value=str(feed))
    if version and not (version.startswith("2.") or version.startswith("3.")):
        raise GBFSError("unsupported GBFS version; this reads 2.x and 3.x", file=index,
                        field="version", value=version)
    if "station_information" not in files:
        raise GBFSError("the feed has no station_information.json", file=folder,
                        field="station_information", value=sorted(files))
    return version, files


def parse_type_map(items) -> dict[str, Mode]:
    """``gbfs-import --map-type`` values (``KEY=MODE``; KEY a vehicle_type_id, a form factor
    such as ``bicycle``, or ``form_factor/propulsion_type`` such as ``bicycle/human``) as
    {KEY: vehicle mode}."""
    out: dict[str, Mode] = {}
    for item in items:
        key, sep, mode = str(item).partition("=")
        if not sep or not key.strip():
            raise GBFSError("must be KEY=MODE (a vehicle type id, a form factor, or "
                            "form_factor/propulsion_type)", field="--map-type", value=item)
        m = Mode.parse(mode.strip(), field="--map-type", error=GBFSError)
        if not m.is_vehicle:
            raise GBFSError("must map to a vehicle mode", field="--map-type", value=item)
        out[key.strip()] = m
    return out


def _mapped(type_map: Mapping[str, Mode], tid: str, form, prop) -> Mode | None:
    """A vehicle type's mode: the user's map first (type id, form/propulsion, form), then the
    feed's own form factor and propulsion (:data:`MODES`)."""
    for key in (tid, f"{form}/{prop}", str(form)):
        if key in type_map:
            return type_map[key]
    return MODES.get((form, prop))


CLASSIC = "(classic)"  #: the one vehicle type of a feed without vehicle_types.json


def import_feed(feed: str | Path, network: Network, *, snap_limit_m: float = SNAP_LIMIT_M,
                type_map: Mapping[str, Mode] | None = None) -> Imported:
    """The hubs of a GBFS feed (or a plain station list) snapped onto ``network``.
    ``type_map`` maps vehicle types to modes beyond the e-bikes, e-scooters and e-cars the
    feed says (:func:`parse_type_map`); a feed without vehicle types (a classic bike system)
    imports its bikes as the mode its ``bicycle`` key names."""
    type_map = dict(type_map or {})
    path = Path(feed)
    if path.is_file() and path.name != "gbfs.json":
        doc = _json(path)
        if isinstance(doc, list):
            return _import_list(doc, path, network, snap_limit_m)
    version, files = read_feed(path)
    out = Imported([], version=version)
    types: dict[str, tuple[Mode, float | None]] = {}
    if "vehicle_types" in files:
        vt = files["vehicle_types"]
        for t in _objects(_data(_json(vt), vt, "vehicle_types"), vt, "data.vehicle_types"):
            tid = str(t.get("vehicle_type_id", ""))
            key = (t.get("form_factor"), t.get("propulsion_type"))
            mode = _mapped(type_map, tid, *key)
            if mode is not None:
                rng = t.get("max_range_meters")
                types[tid] = (mode, float(rng) if isinstance(rng, (int, float))
                              and not isinstance(rng, bool) and math.isfinite(rng)
                              and rng > 0 else None)
                if types[tid][1]:
                    out.ranges[mode.value] = types[tid][1]
            else:
                out.skipped_types.append((tid, f"{key[0]} / {key[1]} is not an e-bike, "
                                               "e-scooter or e-car"))
    else:  # a classic feed: every vehicle is a bike (GBFS's default type); mapped, it counts
        classic = _mapped(type_map, CLASSIC, "bicycle", "human")
        if classic is not None:
            types[CLASSIC] = (classic, None)
    status = {}
    if "station_status" in files:
        sf = files["station_status"]
        for s in _objects(_data(_json(sf), sf, "stations"), sf, "data.stations"):
            status[str(s.get("station_id"))] = (s, sf)
    socs: dict[tuple[str, Mode], list[float]] = defaultdict(list)
    vfile = files.get("vehicle_status") or files.get("free_bike_status")
    if vfile is not None:
        doc = _json(vfile)
        vehicles = _data(doc, vfile, "vehicles") or _data(doc, vfile, "bikes")
        for v in _objects(vehicles, vfile, "data.vehicles"):
            sid, tid = v.get("station_id"), str(v.get("vehicle_type_id", ""))
            if sid is None or tid not in types or v.get("is_disabled"):
                continue
            mode, max_range = types[tid]
            soc = v.get("current_fuel_percent")
            if soc is None and max_range and isinstance(v.get("current_range_meters"),
                                                       (int, float)):
                soc = v["current_range_meters"] / max_range
            if isinstance(soc, (int, float)) and not isinstance(soc, bool) \
                    and math.isfinite(soc):
                socs[(str(sid), mode)].append(round(min(max(float(soc), 0.0), 1.0), 4))
    info = files["station_information"]
    seen: dict[str, int] = {}
    for n, st in enumerate(_objects(_data(_json(info), info, "stations"), info,
                                    "data.stations")):
        sid = str(st.get("station_id", f"#{n}"))
        if sid in seen:
            out.skipped_stations.append((sid, f"station id repeated (first at data.stations"
                                              f"[{seen[sid]}])"))
            continue
        seen[sid] = n
        lat, lon = st.get("lat"), st.get("lon")
        if not (_coordinate(lat) and _coordinate(lon)):
            out.skipped_stations.append((sid, "no lat/lon"))
            continue
        st_status, sfile = status.get(sid, ({}, None))
        modes, shared = _station_modes(st, st_status, types, socs, sid,
                                       (info, f"data.stations[{n}]"), sfile)
        if not modes:
            out.skipped_stations.append((sid, "offers no e-bike, e-scooter or e-car"))
            continue
        entry = {"id": sid, "lon": float(lon), "lat": float(lat), "modes": modes}
        if shared:
            entry["shared_docks"] = shared[0] if len(shared) == 1 else shared
        name = _text(st.get("name"))
        if name:
            entry["name"] = name
        _place(entry, network, snap_limit_m, info, out)
    return out


def _coordinate(x) -> TypeGuard[float]:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _ids(value) -> list:
    return value if isinstance(value, list) else []


def _type_sets(value, types, path, where) -> list[tuple[frozenset, int]]:
    """(modes, count) of a GBFS per-type list ``[{vehicle_type_ids, count}]`` (3.0) or object
    ``{vehicle_type_id: count}`` (2.3), for the types that map to a mode."""
    out = []
    if isinstance(value, dict):
        value = [{"vehicle_type_ids": [t], "count": c} for t, c in value.items()]
    for k, d in enumerate(value if isinstance(value, list) else []):
        if not isinstance(d, dict):
            continue
        modes = frozenset(types[str(t)][0] for t in _ids(d.get("vehicle_type_ids"))
                          if str(t) in types)
        count = _count(d.get("count"), path, f"{where}[{k}].count")
        if modes:
            out.append((modes, count))
    return out


def _station_modes(st, status, types, socs, sid, where, sfile) -> tuple[dict, list]:
    """({mode: {vehicles, docks, soc}}, shared docks) of one station; see :func:`station_docks`."""
    info, at = where
    available: Counter = Counter()
    if CLASSIC in types:  # no types: the station's bikes (2.x) or vehicles (3.0) available
        n = status.get("num_bikes_available", status.get("num_vehicles_available"))
        if n is not None:
            available[types[CLASSIC][0]] = _count(n, sfile, f"station {sid}: "
                                                  "num_bikes_available")
    for k, v in enumerate(status.get("vehicle_types_available") or []):
        if isinstance(v, dict) and str(v.get("vehicle_type_id")) in types:
            available[types[str(v["vehicle_type_id"])][0]] += _count(
                v.get("count"), sfile, f"station {sid}: vehicle_types_available[{k}].count")
    # the docks per type set, from the first field the station gives (see station_docks)
    sets: list = []
    for key in ("vehicle_docks_capacity", "vehicle_type_capacity", "vehicle_types_capacity",
                "vehicle_capacity"):
        sets = _type_sets(st.get(key), types, info, f"{at}.{key}")
        if sets:
            break
    free_sets = _type_sets(status.get("vehicle_docks_available"), types, sfile,
                           f"station {sid}: vehicle_docks_available")
    offered = set(available) | {m for ms, _ in sets for m in ms} | \
        {m for ms, _ in free_sets for m in ms}
    if not offered and types and not status:  # no status: every known mode at the station
        offered = {m for m, _ in types.values()}
    if not sets and free_sets:  # the docks free now and the vehicles there
        sets = [(ms, c + (sum(available[m] for m in ms) if len(ms) == 1 else 0))
                for ms, c in free_sets]
    capacity = _count(st.get("capacity"), info, f"{at}.capacity", default=-1)
    free_now = _count(status.get("num_docks_available"), sfile,
                      f"station {sid}: num_docks_available", default=-1)
    total = capacity if capacity >= 0 else \
        free_now + sum(available.values()) if free_now >= 0 else None
    own, shared = station_docks(sorted(offered, key=lambda m: m.value), sets, total, available)
    out = {}
    for mode in sorted(offered, key=lambda m: m.value):
        n = available.get(mode, 0)
        soc = socs.get((sid, mode), [])
        out[mode.value] = {"vehicles": n, "docks": own[mode],
                           "soc": soc[:n] + [1.0] * (n - len(soc[:n])) if n else 1.0}
    groups = [{"modes": sorted(m.value for m in ms), "docks": d} for ms, d in shared]
    return out, groups


def station_docks(offered: list[Mode], sets: list[tuple[frozenset, int]], total: int | None,
                  vehicles) -> tuple[dict, list]:
    """A station's own docks per mode and its shared docks ([(modes, docks)]).

    Which field wins: ``vehicle_docks_capacity`` (3.0: docks per set of types; a set of two or
    more modes is a shared row), else ``vehicle_type_capacity`` (2.3: docks per type), else
    ``vehicle_types_capacity`` (3.0) or ``vehicle_capacity`` (2.3: parking per type), else the
    docks free now per type (``vehicle_docks_available``) with the vehicles there. ``total``
    is the most docks the station has: its ``capacity``, else the docks free now
    (``num_docks_available``) with its vehicles. Per-type counts that add up to more
    than that share docks: a shared row of S = ceil(excess / (n - 1)) docks and each mode's
    own docks its count less S, so that no mode may use more than its count and the station
    holds no more than ``total``; a per-set field that gives more docks than ``total`` loses
    free docks, the largest pool first. With no per-type field, ``total`` is one mode's docks, or a
    row shared by all the station's modes. With nothing at all, the docks are the vehicles.
    Never fewer docks than the vehicles there (a feed may be inconsistent)."""
    own = dict.fromkeys(offered, 0)
    shared: list[list] = []
    for ms, count in sets:
        ms = frozenset(m for m in ms if m in own)
        if len(ms) == 1:
            own[next(iter(ms))] += count
        elif ms:
            hit = [g for g in shared if g[0] & ms]
            for g in hit:  # overlapping sets are one row
                shared.remove(g)
                ms, count = ms | g[0], count + g[1]
            shared.append([ms, count])
    if not sets and total is not None:
        if len(offered) == 1:
            own[offered[0]] = total
        elif offered:
            shared.append([frozenset(offered), total])
    elif not sets:
        own = {m: vehicles.get(m, 0) for m in offered}
    if total is not None and sum(own.values()) + sum(d for _, d in shared) > total:
        excess = sum(own.values()) + sum(d for _, d in shared) - total
        singles = [m for m in offered if own[m] > 0 and not any(m in g[0] for g in shared)]
        if not shared and len(singles) >= 2:  # per-type counts that overlap: a shared row
            row = -(-excess // (len(singles) - 1))
            for m in singles:
                own[m] = max(0, own[m] - row)
            shared.append([frozenset(singles), max(0, min(row, total - sum(own.values())))])
        else:  # more docks than the station has: the free ones go, largest first
            def spare(p):
                if p[0] == "own":
                    return own[p[1]] - vehicles.get(p[1], 0)
                return shared[p[1]][1] - sum(max(0, vehicles.get(m, 0) - own[m])
                                             for m in shared[p[1]][0])

            pools: list[tuple[str, Any]] = [("own", m) for m in offered] + \
                [("shared", i) for i in range(len(shared))]
            while excess > 0:
                best = max(pools, key=spare)
                cut = min(excess, spare(best))
                if cut <= 0:
                    break
                if best[0] == "own":
                    own[best[1]] -= cut
                else:
                    shared[best[1]][1] -= cut
                excess -= cut
    for m in offered:  # the vehicles there always fit
        pool: list | None = next((g for g in shared if m in g[0]), None)
        room = own[m] + (pool[1] if pool else 0)
        if vehicles.get(m, 0) > room:
            own[m] += vehicles[m] - room
    for g in shared:
        over = sum(max(0, vehicles.get(m, 0) - own[m]) for m in g[0])
        g[1] = max(g[1], over)
    return own, [(frozenset(ms), d) for ms, d in shared if d > 0]


def _place(entry: dict, network: Network, limit: float, file, out: Imported) -> None:
    try:
        hub = parse_hubs([entry], network, file=file, snap_limit_m=limit)[0]
    except LayoutError as exc:
        out.skipped_stations.append((entry["id"], str(exc).split(" (file")[0]))
        if "m away" in str(exc):
            x, y = network.lonlat_to_xy(entry["lon"], entry["lat"])
            out.far_m.append(network.snap(x, y).offset_m)
        return
    placed = {k: v for k, v in entry.items() if k not in ("lon", "lat")}
    out.hubs.append({"id": placed["id"], "edge": hub.edge, "pos": round(hub.pos_m, 2),
                     **({"name": placed["name"]} if "name" in placed else {}),
                     "modes": placed["modes"],
                     **({"shared_docks": placed["shared_docks"]} if "shared_docks" in placed
                        else {})})


def _import_list(doc: list, path: Path, network: Network, limit: float, *,
                 modes=(("ebike", 10, 20),)) -> Imported:
    """A plain station list (Dublin Bikes' JSON): every station an e-bike hub."""
    out = Imported([], version="station list")
    seen: dict[str, int] = {}
    for n, st in enumerate(doc):
        if not isinstance(st, dict):
            raise GBFSError("a station list holds objects", file=path, field=f"[{n}]",
                            value=type(st).__name__)
        sid = str(st.get("number", st.get("station_id", n)))
        if sid in seen:
            out.skipped_stations.append((sid, f"station id repeated (first at [{seen[sid]}])"))
            continue
        seen[sid] = n
        lat, lon = st.get("latitude", st.get("lat")), st.get("longitude", st.get("lon"))
        if not (_coordinate(lat) and _coordinate(lon)):
            out.skipped_stations.append((sid, "no latitude/longitude"))
            continue
        entry = {"id": sid, "lon": float(lon), "lat": float(lat),
                 "modes": {m: {"vehicles": v, "docks": d} for m, v, d in modes}}
        if st.get("name"):
            entry["name"] = str(st["name"])
        _place(entry, network, limit, path, out)
    return out


def write_layout(imported: Imported, out: Path, source: str, params=None) -> Path:
    """The layout YAML; its header gives each mode's range as the feed states it and the
    battery that gives that range under the mode's energy rate and reserve (the scenario's
    ``modes: {MODE: {battery_wh: ...}}``)."""
    from .modes import mode_params

    params = params or mode_params()
    from .outputs import write_text

    header = (f"# Imported from {source} (GBFS {imported.version}) by ehubsim gbfs-import;\n"
              f"# {len(imported.skipped_stations)} stations skipped.\n")
    for mode, rng in sorted(imported.ranges.items()):
        p = params[Mode(mode)]
        wh = rng / 1000 * p.energy_wh_per_km / (1 - p.reserve_soc)
        header += (f"# {mode}: the feed's max range {rng:,.0f} m; for it in a scenario, "
                   f"modes: {{{mode}: {{battery_wh: {wh:.0f}}}}}\n")
    return write_text(out, header + yaml.safe_dump(imported.layout(), sort_keys=False,
                                                   default_flow_style=None, width=100))


# ----------------------------------------------------------------------------- out
#: mode -> (form_factor, propulsion_type) as GBFS 3.0 names them
FORMS = {Mode.EBIKE: ("bicycle", "electric_assist"), Mode.ESCOOTER: ("scooter_standing",
                                                                      "electric"),
         Mode.ECAR: ("car", "electric")}


class FeedWriter:
    """A GBFS 3.0 feed of the closed loop's hubs under ``folder``: ``gbfs.json``,
    ``system_information``, ``vehicle_types`` and ``station_information`` once, and at each
    :meth:`snapshot` the current ``station_status`` and ``vehicle_status`` (the files hold the
    latest snapshot, so the folder is always a valid feed; every snapshot is also appended, one
    JSON document a line, to ``history/station_status.jsonl`` and
    ``history/vehicle_status.jsonl``). Simulated time 0 is ``start`` (UTC)."""

    def __init__(self, folder: Path, state, network: Network, *, start, ttl_s: float,
                 system_id: str = "ehubsim", base_url: str | None = None):
        import datetime as dt

        self.folder = Path(folder)
        (self.folder / "history").mkdir(parents=True, exist_ok=True)
        for f in self.files(self.folder)[-2:]:  # the previous run's history (no other file)
            f.write_text("")
        self.state, self.net = state, network
        self.start = start if isinstance(start, dt.datetime) else dt.datetime.fromisoformat(
            str(start).replace("Z", "+00:00"))
        self.interval_s = ttl_s  #: how often the feed is written
        self.ttl = round(ttl_s)
        self.modes = sorted({m for h in state.hubs for m in h.modes}, key=lambda m: m.value)
        stamp = self._stamp(0.0)
        feeds = ["system_information", "vehicle_types", "station_information",
                 "station_status", "vehicle_status"]
        self._write("gbfs", stamp, {"feeds": [
            {"name": f, "url": f"{base_url.rstrip('/')}/{f}.json" if base_url else f"{f}.json"}
            for f in feeds]})
        self._write("system_information", stamp, {
            "system_id": system_id, "languages": ["en"],
            "name": [{"text": "ehubsim closed loop", "language": "en"}],
            "opening_hours": "24/7", "feed_contact_email": "ehubsim@example.org",
            "timezone": "Etc/UTC"})
        self._write("vehicle_types", stamp, {"vehicle_types": [
            {"vehicle_type_id": m.value, "form_factor": FORMS[m][0],
             "propulsion_type": FORMS[m][1], "name": [{"text": m.value, "language": "en"}],
             "max_range_meters": round(network.params[m].range_m(1.0), 1)}
            for m in self.modes]})
        stations = []
        for h in state.hubs:
            lon, lat = network.xy_to_lonlat(*network.point_xy(network.edge_index[h.edge],
                                                               h.pos_m))
            stations.append({
                "station_id": h.id, "name": [{"text": h.name or h.id, "language": "en"}],
                "lat": round(lat, 7), "lon": round(lon, 7),
                "capacity": h.total_docks,
                "vehicle_docks_capacity": [{"vehicle_type_ids": [m.value], "count": spec.docks}
                                           for m, spec in h.modes.items()]
                + [{"vehicle_type_ids": [m.value for m in g.modes], "count": g.docks}
                   for g in h.shared]})
        self._write("station_information", stamp, {"stations": stations})

    FEEDS = ("gbfs", "system_information", "vehicle_types", "station_information",
             "station_status", "vehicle_status")

    @classmethod
    def files(cls, folder: Path) -> list[Path]:
        """Every file the feed writes under ``folder`` (it replaces these and no other)."""
        folder = Path(folder)
        return [*(folder / f"{name}.json" for name in cls.FEEDS),
                folder / "history" / "station_status.jsonl",
                folder / "history" / "vehicle_status.jsonl"]

    def _stamp(self, now_s: float) -> str:
        import datetime as dt

        t = self.start + dt.timedelta(seconds=float(now_s))
        return t.astimezone(dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")

    def _doc(self, stamp: str, data: dict) -> dict:
        return {"last_updated": stamp, "ttl": self.ttl, "version": "3.0", "data": data}

    def _write(self, name: str, stamp: str, data: dict) -> str:
        """Write one feed file whole (a reader never sees half of it); returns its JSON."""
        from .outputs import write_text

        text = json.dumps(self._doc(stamp, data), separators=(",", ":"))
        write_text(self.folder / f"{name}.json", text)
        return text

    def snapshot(self, now_s: float) -> None:
        """The hubs' stock, docks and vehicles as they are now."""
        st, stamp = self.state, self._stamp(now_s)
        stations, vehicles = [], []
        for i, h in enumerate(st.hubs):
            avail = [(m, st.available(i, m)) for m in h.modes]
            free = [([m.value], st.docks(i, m) - st.stock(i, m) - st.dock_holds(i, m))
                    for m in h.modes]  # each mode's own docks, then each shared row
            free += [([m.value for m in g.modes], st.shared_free(i, g.modes[0]))
                     for g in h.shared]
            stations.append({
                "station_id": h.id, "num_vehicles_available": sum(n for _, n in avail),
                "vehicle_types_available": [{"vehicle_type_id": m.value, "count": n}
                                            for m, n in avail],
                "num_docks_available": sum(max(n, 0) for _, n in free),
                "vehicle_docks_available": [{"vehicle_type_ids": ids, "count": max(n, 0)}
                                            for ids, n in free],
                "is_installed": True, "is_returning": True,
                "is_renting": not all(st.closed(i, m) for m in h.modes),
                "last_reported": stamp})
            for m in h.modes:
                held = set(st.held_vehicles(i, m))
                for vid in st.docked(i, m):
                    soc = st.soc[vid]
                    vehicles.append({
                        "vehicle_id": vid, "station_id": h.id, "vehicle_type_id": m.value,
                        "is_reserved": vid in held, "is_disabled": False,
                        "current_range_meters": round(self.net.params[m].range_m(soc), 1),
                        "current_fuel_percent": round(soc, 4), "last_reported": stamp})
        for name, data in (("station_status", {"stations": stations}),
                           ("vehicle_status", {"vehicles": vehicles})):
            text = self._write(name, stamp, data)
            with (self.folder / "history" / f"{name}.jsonl").open("a") as fh:
                fh.write(text + "\n")

"""GBFS (General Bikeshare Feed Specification) in: an operator's feed as a hub layout.

    ehubsim gbfs-import FEED --net NET.net.xml -o layout.yaml

FEED is a ``gbfs.json`` (v2.3 or v3.0) with its files beside it, a folder of them, or a plain
JSON list of stations with ``latitude``/``longitude`` (as Dublin Bikes publishes its list).
Read: ``station_information`` (id, name, lat/lon, capacity, per-type dock capacities),
``station_status`` (vehicles available per type, docks available), ``vehicle_types``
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
from dataclasses import dataclass, field
from pathlib import Path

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

    def layout(self) -> dict:
        return {"hubs": self.hubs}


def _json(path: Path):
    text = read_text(path, GBFSError, "GBFS")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise GBFSError("not JSON", file=path, field=f"(line {exc.lineno})",
                        value=exc.msg) from None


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


def import_feed(feed: str | Path, network: Network, *,
                snap_limit_m: float = SNAP_LIMIT_M) -> Imported:
    """The hubs of a GBFS feed (or a plain station list) snapped onto ``network``."""
    path = Path(feed)
    if path.is_file() and path.name != "gbfs.json":
        doc = _json(path)
        if isinstance(doc, list):
            return _import_list(doc, path, network, snap_limit_m)
    version, files = read_feed(path)
    out = Imported([], version=version)
    types: dict[str, tuple[Mode, float | None]] = {}
    if "vehicle_types" in files:
        for t in _data(_json(files["vehicle_types"]), files["vehicle_types"], "vehicle_types"):
            tid = str(t.get("vehicle_type_id", ""))
            key = (t.get("form_factor"), t.get("propulsion_type"))
            if key in MODES:
                rng = t.get("max_range_meters")
                types[tid] = (MODES[key], float(rng) if isinstance(rng, (int, float))
                              and rng > 0 else None)
            else:
                out.skipped_types.append((tid, f"{key[0]} / {key[1]} is not an e-bike, "
                                               "e-scooter or e-car"))
    status = {}
    if "station_status" in files:
        for s in _data(_json(files["station_status"]), files["station_status"], "stations"):
            status[str(s.get("station_id"))] = s
    socs: dict[tuple[str, Mode], list[float]] = defaultdict(list)
    vfile = files.get("vehicle_status") or files.get("free_bike_status")
    if vfile is not None:
        doc = _json(vfile)
        vehicles = _data(doc, vfile, "vehicles") or _data(doc, vfile, "bikes")
        for v in vehicles:
            sid, tid = v.get("station_id"), str(v.get("vehicle_type_id", ""))
            if sid is None or tid not in types or v.get("is_disabled"):
                continue
            mode, max_range = types[tid]
            soc = v.get("current_fuel_percent")
            if soc is None and max_range and isinstance(v.get("current_range_meters"),
                                                       (int, float)):
                soc = v["current_range_meters"] / max_range
            if isinstance(soc, (int, float)) and math.isfinite(soc):
                socs[(str(sid), mode)].append(round(min(max(float(soc), 0.0), 1.0), 4))
    info = files["station_information"]
    for n, st in enumerate(_data(_json(info), info, "stations")):
        sid = str(st.get("station_id", f"#{n}"))
        lat, lon = st.get("lat"), st.get("lon")
        if not all(isinstance(x, (int, float)) for x in (lat, lon)):
            out.skipped_stations.append((sid, "no lat/lon"))
            continue
        modes = _station_modes(st, status.get(sid, {}), types, socs, sid)
        if not modes:
            out.skipped_stations.append((sid, "offers no e-bike, e-scooter or e-car"))
            continue
        entry = {"id": sid, "lon": float(lon), "lat": float(lat), "modes": modes}
        name = _text(st.get("name"))
        if name:
            entry["name"] = name
        _place(entry, network, snap_limit_m, info, out)
    return out


def _station_modes(st, status, types, socs, sid) -> dict:
    """{mode: {vehicles, docks, soc}} of one station from its capacities and status."""
    available: Counter = Counter()
    for v in status.get("vehicle_types_available") or []:
        if isinstance(v, dict) and str(v.get("vehicle_type_id")) in types:
            available[types[str(v["vehicle_type_id"])][0]] += int(v.get("count") or 0)
    docks: Counter = Counter()
    per_type = st.get("vehicle_docks_capacity") or []
    for d in per_type if isinstance(per_type, list) else []:
        for tid in d.get("vehicle_type_ids", []):
            if str(tid) in types:
                docks[types[str(tid)][0]] += int(d.get("count") or 0)
                break
    caps = st.get("vehicle_types_capacity") or st.get("vehicle_type_capacity") or {}
    if isinstance(caps, list):  # 3.0: [{vehicle_type_ids, count}]
        caps = {str(t): c.get("count", 0) for c in caps for t in c.get("vehicle_type_ids", [])}
    offered = set(available) | set(docks) | {types[str(t)][0] for t in caps
                                              if str(t) in types}
    if not offered and types and not status:  # no status: every known mode at the station
        offered = {m for m, _ in types.values()}
    capacity = st.get("capacity")
    out = {}
    for mode in sorted(offered, key=lambda m: m.value):
        n = available.get(mode, 0)
        d = docks.get(mode) or (int(capacity) if isinstance(capacity, (int, float)) else n)
        d = max(d, n)
        soc = socs.get((sid, mode), [])
        out[mode.value] = {"vehicles": n, "docks": d,
                           "soc": soc[:n] + [1.0] * (n - len(soc[:n])) if n else 1.0}
    return out


def _place(entry: dict, network: Network, limit: float, file, out: Imported) -> None:
    try:
        hub = parse_hubs([entry], network, file=file, snap_limit_m=limit)[0]
    except LayoutError as exc:
        out.skipped_stations.append((entry["id"], str(exc).split(" (file")[0]))
        return
    placed = {k: v for k, v in entry.items() if k not in ("lon", "lat")}
    out.hubs.append({"id": placed["id"], "edge": hub.edge, "pos": round(hub.pos_m, 2),
                     **({"name": placed["name"]} if "name" in placed else {}),
                     "modes": placed["modes"]})


def _import_list(doc: list, path: Path, network: Network, limit: float, *,
                 modes=(("ebike", 10, 20),)) -> Imported:
    """A plain station list (Dublin Bikes' JSON): every station an e-bike hub."""
    out = Imported([], version="station list")
    for n, st in enumerate(doc):
        if not isinstance(st, dict):
            raise GBFSError("a station list holds objects", file=path, field=f"[{n}]",
                            value=type(st).__name__)
        sid = str(st.get("number", st.get("station_id", n)))
        lat, lon = st.get("latitude", st.get("lat")), st.get("longitude", st.get("lon"))
        if not all(isinstance(x, (int, float)) for x in (lat, lon)):
            out.skipped_stations.append((sid, "no latitude/longitude"))
            continue
        entry = {"id": sid, "lon": float(lon), "lat": float(lat),
                 "modes": {m: {"vehicles": v, "docks": d} for m, v, d in modes}}
        if st.get("name"):
            entry["name"] = str(st["name"])
        _place(entry, network, limit, path, out)
    return out


def write_layout(imported: Imported, out: Path, source: str) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    header = (f"# Imported from {source} (GBFS {imported.version}) by ehubsim gbfs-import;\n"
              f"# {len(imported.skipped_stations)} stations skipped.\n")
    out.write_text(header + yaml.safe_dump(imported.layout(), sort_keys=False,
                                           default_flow_style=None, width=100))
    return out

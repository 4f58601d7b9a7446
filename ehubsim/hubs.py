"""Hub layouts (YAML, validated against the network) and live hub state.

Layout format::

    hubs:
      - id: h1
        edge: "-123#0"        # or  lon: .. lat: ..   or  x: .. y: ..  (snapped, see below)
        pos: 12.5             # metres along the edge; default: the middle
        modes:
          ebike:    {vehicles: 8, docks: 15, soc: 0.9}
          escooter: {vehicles: 5, docks: 10, soc: [0.9, 0.5, 0.2, 1.0, 0.7]}
          ecar:     {vehicles: 2, docks: 3, soc: 0.8, charge_power_w: 11000, chargers: 1}
        shared_docks: {modes: [ebike, escooter], docks: 16}   # optional, or a list of them

``shared_docks`` are docks that several of the hub's modes share (one row of docks that takes
e-bikes and e-scooters alike), besides each mode's own ``docks`` (which may then be 0). A
vehicle docks in a dock of its own mode while one is free, else in a free shared one; a
drop-off needs either. A mode is in at most one group.

A hub given by coordinates snaps to the nearest edge that allows every mode the hub offers
(and walking) and lies in each mode's largest strongly connected component. ``soc`` is one value
for all vehicles or a list with one value per vehicle, each in [0, 1]. ``charge_power_w`` is
optional (default: the mode's ``charge_power_w``). ``chargers`` (optional; default: one per
dock) is how many of the mode's vehicles charge at once: the rest wait for a charger in the order
they arrived.
"""

from __future__ import annotations

import contextlib
import math
import weakref
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._files import read_yaml
from .errors import LayoutError
from .modes import VEHICLE_MODES, Mode, ModeParams
from .network import Network

_HUB_KEYS = {"id", "edge", "pos", "lon", "lat", "x", "y", "modes", "name", "shared_docks"}
_MODE_KEYS = {"vehicles", "docks", "soc", "charge_power_w", "chargers"}
MAX_DOCKS = 10_000  #: per hub and mode; the largest real stations have a few hundred
SNAP_LIMIT_M = 50.0  #: default: a hub given by coordinates may lie this far from its edge


@dataclass(frozen=True)
class HubMode:
    """What a hub offers of one vehicle mode at the start."""

    docks: int
    soc: tuple[float, ...]  #: one state of charge (0..1) per vehicle present
    charge_power_w: float
    chargers: int | None = None  #: vehicles that charge at once (None: every docked one)

    @property
    def vehicles(self) -> int:
        return len(self.soc)


@dataclass(frozen=True)
class SharedDocks:
    """Docks that several modes of one hub share."""

    modes: tuple[Mode, ...]
    docks: int


@dataclass(frozen=True)
class Hub:
    """A hub: a point of the network and the vehicle modes it offers."""

    id: str
    edge: str
    pos_m: float
    modes: Mapping[Mode, HubMode]
    name: str = ""
    shared: tuple[SharedDocks, ...] = ()  #: docks several of its modes share

    def offers(self, mode: Mode) -> bool:
        return mode is Mode.WALK or mode in self.modes

    def shared_of(self, mode: Mode) -> SharedDocks | None:
        """The shared docks ``mode`` may use, if any."""
        return next((g for g in self.shared if mode in g.modes), None)

    def capacity(self, mode: Mode) -> int:
        """The docks ``mode`` may use: its own and the shared ones."""
        g = self.shared_of(mode)
        return self.modes[mode].docks + (g.docks if g else 0)

    def fair_capacity(self, mode: Mode) -> int:
        """The mode's own docks and its even part of the shared ones (the first modes of the
        group take the remainder): filling every mode to this never overfills a group."""
        g = self.shared_of(mode)
        if g is None:
            return self.modes[mode].docks
        return self.modes[mode].docks + split_shared(g.docks, len(g.modes))[g.modes.index(mode)]

    def room(self, mode: Mode) -> int:
        """How many more ``mode`` vehicles the layout's hub can take (own and shared docks)."""
        spec = self.modes[mode]
        own = max(0, spec.docks - spec.vehicles)
        g = self.shared_of(mode)
        if g is None:
            return spec.docks - spec.vehicles
        over = sum(max(0, self.modes[m].vehicles - self.modes[m].docks) for m in g.modes)
        return own + g.docks - over

    @property
    def total_docks(self) -> int:
        """Every dock of the hub, each counted once."""
        return sum(spec.docks for spec in self.modes.values()) + sum(g.docks for g in self.shared)


def has_chargers(hubs: Sequence[Hub]) -> bool:
    """Whether any hub mode limits how many of its vehicles charge at once."""
    return any(spec.chargers is not None for h in hubs for spec in h.modes.values())


def split_shared(docks: int, n: int) -> list[int]:
    """``docks`` split as evenly as whole docks go among ``n`` modes."""
    return [docks // n + (i < docks % n) for i in range(n)]


def _number(value, *, file, field, integer=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise LayoutError("must be a number", file=file, field=field, value=value)
    if isinstance(value, float) and not math.isfinite(value):
        raise LayoutError("must be a finite number", file=file, field=field, value=value)
    if integer and (not float(value).is_integer()):
        raise LayoutError("must be a whole number", file=file, field=field, value=value)
    return int(value) if integer else float(value)


def load_layout(path: str | Path, network: Network, *,
                snap_limit_m: float | None = None) -> list[Hub]:
    """Read and validate a hub layout against ``network``.

    A hub given by coordinates must lie within ``snap_limit_m`` of an edge it can use: the
    layout's own top-level ``snap_limit_m``, else this argument, else 50 m.

    Raises
    ------
    LayoutError
        naming the file, hub id, field and value of the first problem found.
    """
    path = Path(path)
    doc = read_yaml(path, LayoutError, "hub layout")
    if not isinstance(doc, Mapping) or set(doc) - {"hubs", "snap_limit_m"}:
        raise LayoutError("a layout is a mapping with the key 'hubs' (and 'snap_limit_m')",
                          file=path, field="(top level)",
                          value=sorted(map(str, doc)) if isinstance(doc, Mapping)
                          else type(doc).__name__)
    entries = doc.get("hubs")
    if not isinstance(entries, list) or not entries:
        raise LayoutError("'hubs' must be a non-empty list", file=path, field="hubs",
                          value=entries)
    limit = doc.get("snap_limit_m", snap_limit_m)
    if limit is not None:
        limit = _number(limit, file=path, field="snap_limit_m")
        if limit <= 0:
            raise LayoutError("must be > 0", file=path, field="snap_limit_m", value=limit)
    return parse_hubs(entries, network, file=path, snap_limit_m=limit)


def parse_hubs(entries: Sequence[Mapping], network: Network, *, file=None,
               snap_limit_m: float | None = None) -> list[Hub]:
    """Validate hub entries (the items of a layout's ``hubs`` list); see :func:`load_layout`
    for ``snap_limit_m``."""
    limit = SNAP_LIMIT_M if snap_limit_m is None else float(snap_limit_m)
    hubs: list[Hub] = []
    seen: set[str] = set()
    for n, entry in enumerate(entries):
        if not isinstance(entry, Mapping):
            raise LayoutError("each hub must be a mapping", file=file, field=f"hubs[{n}]",
                              value=entry)
        hid = entry.get("id")
        if hid is None or (isinstance(hid, str) and not hid.strip()):
            raise LayoutError("hub without id", file=file, field=f"hubs[{n}].id", value=hid)
        if isinstance(hid, bool) or not isinstance(hid, (str, int)):
            raise LayoutError("a hub id is a string (quote it)", file=file,
                              field=f"hubs[{n}].id", value=hid)
        hid = str(hid)
        where = f"hubs[{hid}]"
        if hid in seen:
            raise LayoutError("duplicate hub id", file=file, field=f"{where}.id", value=hid)
        seen.add(hid)
        unknown = set(entry) - _HUB_KEYS
        if unknown:
            raise LayoutError(f"unknown key; expected some of {sorted(_HUB_KEYS)}", file=file,
                              field=f"{where}.{sorted(unknown)[0]}", value=sorted(unknown)[0])
        modes_doc = entry.get("modes")
        if not isinstance(modes_doc, Mapping) or not modes_doc:
            raise LayoutError("'modes' must be a non-empty mapping", file=file,
                              field=f"{where}.modes", value=modes_doc)
        modes: dict[Mode, HubMode] = {}
        for name, spec in modes_doc.items():
            mode = Mode.parse(name, file=file, field=f"{where}.modes", error=LayoutError)
            if mode is Mode.WALK:
                raise LayoutError("walking is offered everywhere; a hub lists vehicle modes",
                                  file=file, field=f"{where}.modes", value=name)
            modes[mode] = _parse_mode(spec, network.params[mode], file=file,
                                      where=f"{where}.modes.{mode}")
        shared = _parse_shared(entry.get("shared_docks"), modes, file=file,
                               where=f"{where}.shared_docks")
        for mode, spec in modes.items():
            group = next((g for g in shared if mode in g.modes), None)
            if spec.vehicles > spec.docks + (group.docks if group else 0):
                raise LayoutError(f"more vehicles than docks ({spec.docks}"
                                  + (f" + {group.docks} shared" if group else "") + ")",
                                  file=file, field=f"{where}.modes.{mode}.vehicles",
                                  value=spec.vehicles)
        listed = isinstance(entry.get("shared_docks"), list)
        for n, g in enumerate(shared):
            over = sum(max(0, modes[m].vehicles - modes[m].docks) for m in g.modes)
            if over > g.docks:
                raise LayoutError(f"the vehicles beyond their modes' own docks ({over}) do not "
                                  f"fit the shared docks", file=file,
                                  field=f"{where}.shared_docks{f'[{n}]' if listed else ''}"
                                  ".docks", value=g.docks)
        edge, pos = _place(entry, list(modes), network, file=file, where=where, limit=limit)
        hubs.append(Hub(hid, edge, pos, modes, str(entry.get("name", "")), shared))
    return hubs


def _parse_shared(doc, modes: Mapping[Mode, HubMode], *, file, where
                  ) -> tuple[SharedDocks, ...]:
    """A hub's ``shared_docks``: one ``{modes, docks}`` or a list of them, each naming two or
    more of the hub's modes, no mode in two groups."""
    if doc is None:
        return ()
    items = doc if isinstance(doc, list) else [doc]
    out, taken = [], set()
    for n, item in enumerate(items):
        at = f"{where}[{n}]" if isinstance(doc, list) else where
        if not isinstance(item, Mapping) or set(item) != {"modes", "docks"}:
            raise LayoutError("must be {modes: [MODE, MODE, ...], docks: N} (or a list of them)",
                              file=file, field=at, value=item)
        names = item["modes"]
        if not isinstance(names, list) or len(names) < 2:
            raise LayoutError("must list two or more of the hub's modes", file=file,
                              field=f"{at}.modes", value=names)
        group = []
        for name in names:
            mode = Mode.parse(str(name), file=file, field=f"{at}.modes", error=LayoutError)
            if mode not in modes:
                raise LayoutError("not one of the hub's modes", file=file, field=f"{at}.modes",
                                  value=name)
            if mode in taken or mode in group:
                raise LayoutError("a mode shares docks in one group only", file=file,
                                  field=f"{at}.modes", value=name)
            group.append(mode)
        taken.update(group)
        docks = _number(item["docks"], file=file, field=f"{at}.docks", integer=True)
        if not 0 <= docks <= MAX_DOCKS:
            raise LayoutError(f"must be in [0, {MAX_DOCKS}]", file=file, field=f"{at}.docks",
                              value=docks)
        out.append(SharedDocks(tuple(sorted(group, key=lambda m: m.value)), docks))
    return tuple(out)


def _parse_mode(spec, params: ModeParams, *, file, where) -> HubMode:
    if not isinstance(spec, Mapping):
        raise LayoutError("mode entry must be a mapping", file=file, field=where, value=spec)
    unknown = set(spec) - _MODE_KEYS
    if unknown:
        key = sorted(unknown)[0]
        raise LayoutError(f"unknown key; expected some of {sorted(_MODE_KEYS)}", file=file,
                          field=f"{where}.{key}", value=key)
    for key in ("vehicles", "docks"):
        if key not in spec:
            raise LayoutError("missing", file=file, field=f"{where}.{key}")
    vehicles = _number(spec["vehicles"], file=file, field=f"{where}.vehicles", integer=True)
    docks = _number(spec["docks"], file=file, field=f"{where}.docks", integer=True)
    for key, value in (("vehicles", vehicles), ("docks", docks)):
        if not 0 <= value <= MAX_DOCKS:
            raise LayoutError(f"must be in [0, {MAX_DOCKS}]", file=file, field=f"{where}.{key}",
                              value=value)
    soc_doc = spec.get("soc", 1.0)
    if isinstance(soc_doc, list):
        if len(soc_doc) != vehicles:
            raise LayoutError(f"soc list must have one value per vehicle ({vehicles})",
                              file=file, field=f"{where}.soc", value=soc_doc)
        given = [_number(s, file=file, field=f"{where}.soc") for s in soc_doc]
        socs = given
    else:
        given = [_number(soc_doc, file=file, field=f"{where}.soc")]
        socs = given * vehicles
    for s in given:
        if not 0.0 <= s <= 1.0:
            raise LayoutError("soc must be in [0, 1]", file=file, field=f"{where}.soc", value=s)
    power = spec.get("charge_power_w", params.charge_power_w)
    power = _number(power, file=file, field=f"{where}.charge_power_w")
    if power < 0 or not math.isfinite(power):
        raise LayoutError("must be a finite number >= 0", file=file,
                          field=f"{where}.charge_power_w", value=power)
    chargers = spec.get("chargers")
    if chargers is not None:
        chargers = _number(chargers, file=file, field=f"{where}.chargers", integer=True)
        if not 0 <= chargers <= MAX_DOCKS:
            raise LayoutError(f"must be in [0, {MAX_DOCKS}]", file=file,
                              field=f"{where}.chargers", value=chargers)
    return HubMode(docks=docks, soc=tuple(float(s) for s in socs), charge_power_w=power,
                   chargers=chargers)


def _place(entry, modes: list[Mode], network: Network, *, file, where,
           limit: float) -> tuple[str, float]:
    has_edge = "edge" in entry
    has_geo = "lon" in entry or "lat" in entry
    has_xy = "x" in entry or "y" in entry
    if has_edge + has_geo + has_xy != 1:
        raise LayoutError("give exactly one of edge, lon/lat or x/y", file=file, field=where,
                          value={k: entry[k] for k in ("edge", "lon", "lat", "x", "y")
                                 if k in entry})
    needed = [Mode.WALK, *modes]
    if has_edge:
        edge = str(entry["edge"])
        idx = network.index_of(edge)
        if idx is None:
            raise LayoutError("unknown edge", file=file, field=f"{where}.edge", value=edge)
        for mode in needed:
            if not network.allows[mode][idx]:
                raise LayoutError(f"edge does not allow {mode} "
                                  f"(vClass {network.params[mode].vclass})", file=file,
                                  field=f"{where}.edge", value=edge)
            if not network.main_component[mode][idx]:
                raise LayoutError(f"edge is outside the largest connected part of the {mode} "
                                  "network; trips could not leave or reach it", file=file,
                                  field=f"{where}.edge", value=edge)
        length = float(network.length_m[idx])
        if "pos" in entry:
            pos = _number(entry["pos"], file=file, field=f"{where}.pos")
            if not 0.0 <= pos <= length:
                raise LayoutError(f"pos beyond the edge (length {length:.2f} m)", file=file,
                                  field=f"{where}.pos", value=pos)
        else:
            pos = length / 2
        return edge, pos
    if "pos" in entry:
        raise LayoutError("pos goes with edge, not with coordinates", file=file,
                          field=f"{where}.pos", value=entry["pos"])
    keys = ("lon", "lat") if has_geo else ("x", "y")
    for key in keys:
        if key not in entry:
            raise LayoutError(f"{keys[0]} and {keys[1]} go together", file=file,
                              field=f"{where}.{key}")
    a = _number(entry[keys[0]], file=file, field=f"{where}.{keys[0]}")
    b = _number(entry[keys[1]], file=file, field=f"{where}.{keys[1]}")
    if has_geo:
        if not network.has_geo:
            raise LayoutError("lon/lat given but the network has no geo projection",
                              file=file, field=f"{where}.lon", value=(a, b))
        if not (-180 <= a <= 180 and -90 <= b <= 90):
            raise LayoutError("lon/lat out of range", file=file, field=f"{where}.lon",
                              value=(a, b))
        x, y = network.lonlat_to_xy(a, b)
    else:
        x, y = a, b
    snap = network.snap(x, y, needed)
    if snap.offset_m > limit:
        raise LayoutError(f"the nearest edge with {', '.join(map(str, needed))} is "
                          f"{snap.offset_m:.0f} m away (limit {limit:g} m, snap_limit_m)",
                          file=file, field=f"{where}.{keys[0]}", value=(a, b))
    return snap.edge, snap.pos_m


# ---------------------------------------------------------------------- live state
@dataclass
class _Slot:
    """Live state of one mode at one hub."""

    docks: int
    power_w: float
    chargers: int | None = None  # vehicles charging at once (None: all)
    docked: list[str] = field(default_factory=list)  # vehicle ids, in arrival order
    held: set[str] = field(default_factory=set)       # docked vehicles held for a traveller
    dock_holds: int = 0                               # docks held for riders on their way


class Changed:
    """Per mode, the hubs changed since the reader last emptied its set (``changed[mode]``;
    :meth:`HubState.watch`)."""

    __slots__ = ("__weakref__", "_hubs")

    def __init__(self):
        self._hubs: dict[Mode, set[int]] = {m: set() for m in VEHICLE_MODES}

    def __getitem__(self, mode: Mode) -> set[int]:
        return self._hubs[mode]


class HubState:
    """Stock, charge and holds of every hub, as they are now.

    Vehicles have ids ``<hub>/<mode>/<n>``. The arrays :attr:`best_soc` and :attr:`free_docks`
    (per vehicle mode, one entry per hub) are what routers read; every change is told to the
    readers that :meth:`watch` it, per (hub, mode), so a router refreshes only those.
    """

    def __init__(self, hubs: Sequence[Hub], params: Mapping[Mode, ModeParams]):
        self.hubs = list(hubs)
        self.params = dict(params)
        self.index = {h.id: i for i, h in enumerate(self.hubs)}
        k, n_modes = len(self.hubs), len(VEHICLE_MODES)
        self.soc: dict[str, float] = {}
        self.mode_of: dict[str, Mode] = {}
        self._slots: dict[tuple[int, Mode], _Slot] = {}
        #: (vehicle mode in VEHICLE_MODES order, hub) tables, one compiled query reads them
        #: whole; ``best_soc`` and the others are their rows per mode
        self.query_arrays = (np.full((n_modes, k), -1.0), np.zeros((n_modes, k), dtype=np.int64),
                       np.zeros((n_modes, k), dtype=bool), np.zeros((n_modes, k), dtype=bool))
        self.best_soc = dict(zip(VEHICLE_MODES, self.query_arrays[0], strict=True))
        self.free_docks = dict(zip(VEHICLE_MODES, self.query_arrays[1], strict=True))
        self._watchers: weakref.WeakSet[Changed] = weakref.WeakSet()  # :meth:`watch`
        self._closed: set[tuple[int, Mode]] = set()  # hub modes taking no new rentals
        #: per mode, the hubs a query is to plan no pickup (no drop-off) at: :meth:`expecting`
        self.no_pick = dict(zip(VEHICLE_MODES, self.query_arrays[2], strict=True))
        self.no_drop = dict(zip(VEHICLE_MODES, self.query_arrays[3], strict=True))
        #: (hub, mode) -> (shared docks, the modes sharing them) where the mode shares docks
        self._shared: dict[tuple[int, Mode], tuple[int, tuple[Mode, ...]]] = {}
        for i, hub in enumerate(self.hubs):
            for g in hub.shared:
                for mode in g.modes:
                    self._shared[(i, mode)] = (g.docks, g.modes)
            for mode, spec in hub.modes.items():
                slot = _Slot(spec.docks, spec.charge_power_w, spec.chargers)
                for n, soc in enumerate(spec.soc):
                    vid = f"{hub.id}/{mode}/{n}"
                    self.soc[vid] = soc
                    self.mode_of[vid] = mode
                    slot.docked.append(vid)
                self._slots[(i, mode)] = slot
            for mode in hub.modes:
                self._refresh(i, mode)

    # read -------------------------------------------------------------------
    def offers(self, hub: int, mode: Mode) -> bool:
        return mode is Mode.WALK or (hub, mode) in self._slots

    def stock(self, hub: int, mode: Mode) -> int:
        """Vehicles docked (held or not)."""
        slot = self._slots.get((hub, mode))
        return len(slot.docked) if slot else 0

    def available(self, hub: int, mode: Mode) -> int:
        """Vehicles a traveller may unlock now: docked, not held, the hub mode not closed."""
        slot = self._slots.get((hub, mode))
        if slot is None or (hub, mode) in self._closed:
            return 0
        return len(slot.docked) - len(slot.held)

    def closed(self, hub: int, mode: Mode) -> bool:
        return (hub, mode) in self._closed

    def close(self, hub: int, mode: Mode, closed: bool = True) -> None:
        """Close a hub mode to new rentals, or open it again: its free vehicles are then not
        available (held ones still are; returns are taken as ever)."""
        if self.closed(hub, mode) == closed:
            return
        if closed:
            self._closed.add((hub, mode))
        else:
            self._closed.discard((hub, mode))
        self._refresh(hub, mode)

    def docks(self, hub: int, mode: Mode) -> int:
        """The mode's own docks (without the shared ones; see :meth:`capacity`)."""
        slot = self._slots.get((hub, mode))
        return slot.docks if slot else 0

    def shared_docks(self, hub: int, mode: Mode) -> int:
        """The docks ``mode`` shares with other modes of the hub (0 if none)."""
        return self._shared.get((hub, mode), (0, ()))[0]

    def capacity(self, hub: int, mode: Mode) -> int:
        """The docks ``mode`` may use: its own and the shared ones."""
        return self.docks(hub, mode) + self.shared_docks(hub, mode)

    def free(self, hub: int, mode: Mode) -> int:
        """Docks a returning ``mode`` vehicle may take now: a free own dock, or a free shared
        one (vehicles fill their own mode's docks first; docks held count as taken)."""
        slot = self._slots.get((hub, mode))
        if slot is None:
            return 0
        own = slot.docks - len(slot.docked) - slot.dock_holds
        shared = self._shared.get((hub, mode))
        if shared is None:
            return own
        return max(own, 0) + self.shared_free(hub, mode)

    def shared_free(self, hub: int, mode: Mode) -> int:
        """The free shared docks of ``mode``'s group (0 if it shares none)."""
        docks, modes = self._shared.get((hub, mode), (0, ()))
        used = 0
        for m in modes:
            s = self._slots[(hub, m)]
            used += max(0, len(s.docked) + s.dock_holds - s.docks)
        return docks - used

    def dock_holds(self, hub: int, mode: Mode) -> int:
        slot = self._slots.get((hub, mode))
        return slot.dock_holds if slot else 0

    def held(self, hub: int, mode: Mode) -> int:
        slot = self._slots.get((hub, mode))
        return len(slot.held) if slot else 0

    def held_vehicles(self, hub: int, mode: Mode) -> tuple[str, ...]:
        slot = self._slots.get((hub, mode))
        return tuple(sorted(slot.held)) if slot else ()

    def docked(self, hub: int, mode: Mode) -> tuple[str, ...]:
        slot = self._slots.get((hub, mode))
        return tuple(slot.docked) if slot else ()

    def mean_soc(self, hub: int, mode: Mode) -> float:
        ids = self.docked(hub, mode)
        return float(np.mean([self.soc[v] for v in ids])) if ids else math.nan

    def slots(self) -> list[tuple[int, Mode]]:
        """(hub index, mode) of every hub mode."""
        return list(self._slots)

    # change -----------------------------------------------------------------
    def _slot(self, hub: int, mode: Mode) -> _Slot:
        try:
            return self._slots[(hub, mode)]
        except KeyError:
            raise KeyError(f"hub {self.hubs[hub].id} does not offer {mode}") from None

    def _best(self, slot: _Slot) -> str | None:
        free = [v for v in slot.docked if v not in slot.held]
        return max(free, key=lambda v: (self.soc[v], v)) if free else None

    def _refresh(self, hub: int, mode: Mode) -> None:
        slot = self._slots[(hub, mode)]
        best = None if (hub, mode) in self._closed else self._best(slot)
        self.best_soc[mode][hub] = self.soc[best] if best else -1.0
        self._bump(hub, mode)
        for other in self._shared.get((hub, mode), (0, ()))[1]:
            if other is not mode:  # their free docks changed too
                self._bump(hub, other)

    def _bump(self, hub: int, mode: Mode) -> None:
        self.free_docks[mode][hub] = self.free(hub, mode)
        for changed in self._watchers:
            changed[mode].add(hub)

    def watch(self) -> Changed:
        """Per vehicle mode, the set of hubs whose stock, charge or docks change from now on:
        the reader empties it as it takes them (a router's tables, at each refresh). It is
        kept only while the reader keeps it."""
        changed = Changed()
        self._watchers.add(changed)
        return changed

    def hold_vehicle(self, hub: int, mode: Mode) -> str | None:
        """Hold the best-charged free vehicle for a traveller; None if there is none."""
        slot = self._slot(hub, mode)
        vid = self._best(slot)
        if vid is not None:
            slot.held.add(vid)
            self._refresh(hub, mode)
        return vid

    def release_vehicle(self, hub: int, mode: Mode, vehicle: str) -> None:
        slot = self._slot(hub, mode)
        slot.held.discard(vehicle)
        self._refresh(hub, mode)

    def hold_dock(self, hub: int, mode: Mode) -> bool:
        slot = self._slot(hub, mode)
        if self.free(hub, mode) <= 0:
            return False
        slot.dock_holds += 1
        self._refresh(hub, mode)
        return True

    def release_dock(self, hub: int, mode: Mode) -> None:
        slot = self._slot(hub, mode)
        if slot.dock_holds <= 0:
            raise RuntimeError(f"no dock hold to release at {self.hubs[hub].id} {mode}")
        slot.dock_holds -= 1
        self._refresh(hub, mode)

    def take(self, hub: int, mode: Mode, vehicle: str | None = None) -> str | None:
        """Unlock a vehicle: the held one given, else the best-charged free one."""
        slot = self._slot(hub, mode)
        if vehicle is None:
            vehicle = self._best(slot)
            if vehicle is None:
                return None
        elif vehicle not in slot.docked:
            raise RuntimeError(f"vehicle {vehicle} is not docked at {self.hubs[hub].id}")
        slot.held.discard(vehicle)
        slot.docked.remove(vehicle)
        self._refresh(hub, mode)
        return vehicle

    def can_dock(self, hub: int, mode: Mode, *, held: bool = False) -> bool:
        slot = self._slots.get((hub, mode))
        if slot is None:
            return False
        return held or self.free(hub, mode) > 0

    def dock(self, hub: int, mode: Mode, vehicle: str, soc: float, *, held: bool = False) -> None:
        """Return a vehicle with charge ``soc``; ``held`` uses a dock held for this rider."""
        slot = self._slot(hub, mode)
        if held:
            if slot.dock_holds <= 0:
                raise RuntimeError(f"no dock held at {self.hubs[hub].id} {mode}")
            slot.dock_holds -= 1
        elif self.free(hub, mode) <= 0:
            raise RuntimeError(f"no free dock at {self.hubs[hub].id} {mode}")
        self.soc[vehicle] = min(max(float(soc), 0.0), 1.0)
        slot.docked.append(vehicle)
        self._refresh(hub, mode)

    def pickable(self, mode: Mode) -> np.ndarray:
        """Per hub: a vehicle of ``mode`` may be planned to be picked up there (one is free,
        and the query does not expect it gone)."""
        return (self.best_soc[mode] >= 0) & ~self.no_pick[mode]

    def droppable(self, mode: Mode) -> np.ndarray:
        """Per hub: a vehicle of ``mode`` may be planned to dock there."""
        return (self.free_docks[mode] > 0) & ~self.no_drop[mode]

    @contextlib.contextmanager
    def expecting(self, no_pick, no_drop):
        """For the queries inside: no pickup planned at the (hub, mode) pairs of ``no_pick``,
        no drop-off at those of ``no_drop`` (what is expected at arrival, not what is there
        now). Routers read :meth:`pickable` and :meth:`droppable`; the stock, its versions and
        the tables built on them stay as they are."""
        for hub, mode in no_pick:
            self.no_pick[mode][hub] = True
        for hub, mode in no_drop:
            self.no_drop[mode][hub] = True
        try:
            yield
        finally:
            self.query_arrays[2][:] = False
            self.query_arrays[3][:] = False

    def _on_charge(self, slot: _Slot) -> tuple[list[str], int]:
        """(the vehicles charging, how many wait for a charger): of the docked vehicles not
        yet full, the first ``chargers`` to arrive (all without a limit)."""
        if slot.power_w <= 0:
            return [], 0
        low = [v for v in slot.docked if self.soc[v] < 1.0]
        n = len(low) if slot.chargers is None else min(len(low), slot.chargers)
        return low[:n], len(low) - n

    def charging(self, hub: int, mode: Mode) -> tuple[int, int]:
        """(vehicles charging, vehicles waiting for a charger) at a hub mode now."""
        slot = self._slots.get((hub, mode))
        if slot is None:
            return 0, 0
        on, waiting = self._on_charge(slot)
        return len(on), waiting

    def charge(self, seconds: float) -> None:
        """Recharge the vehicles charging (:meth:`_on_charge`) for ``seconds`` at their hub's
        power, up to full."""
        for (hub, mode), slot in self._slots.items():
            on, _ = self._on_charge(slot)
            if not on:
                continue
            gain = slot.power_w * seconds / 3600.0 / self.params[mode].battery_wh
            for v in on:
                self.soc[v] = min(1.0, self.soc[v] + gain)
            self._refresh(hub, mode)

    def swappable(self, hub: int, mode: Mode, below: float) -> list[str]:
        """The free docked vehicles charged below ``below`` (a van swaps their batteries)."""
        slot = self._slot(hub, mode)
        return [v for v in slot.docked if v not in slot.held and self.soc[v] < below]

    def swap(self, hub: int, mode: Mode, below: float) -> int:
        """Full batteries for :meth:`swappable` vehicles; how many were swapped."""
        low = self.swappable(hub, mode, below)
        for v in low:
            self.soc[v] = 1.0
        if low:
            self._refresh(hub, mode)
        return len(low)


class HubCounters:
    """What happened at each hub and mode during a run: pickups, drop-offs, stock-outs,
    replans for a charge too low (``low_soc``), riders turned away by a full hub and by a hub
    closed while SUMO cannot let its rentals out (``closed``), vehicles vans loaded and
    unloaded."""

    EVENTS = ("pickups", "dropoffs", "stockouts", "low_soc", "full_docks", "closed",
              "van_loads", "van_unloads")

    def __init__(self, slots):
        self._counts = {slot: dict.fromkeys(self.EVENTS, 0) for slot in slots}

    def add(self, hub: int, mode: Mode, event: str) -> None:
        self._counts[(hub, mode)][event] += 1

    def get(self, hub: int, mode: Mode, event: str) -> int:
        return self._counts[(hub, mode)][event]

    def total(self, event: str) -> int:
        return sum(c[event] for c in self._counts.values())

"""The closed loop's policies: every tuned behaviour of the loop as data, one frozen object.

A scenario's ``policies:`` sets any of these (each is also a closed-loop study factor); the
defaults are the values the loop was tuned to (the history of each is in its note):

    policies:
      reservation: {ebike: none, escooter: none, ecar: hold}   # hold | none, per mode
      charge_interval_s: 60        # docked vehicles recharge this often
      ...

:data:`FIELDS` lists every key with its unit, default and meaning; :func:`parse_policies` checks
a scenario's ``policies:`` against it (a :class:`~ehubsim.errors.ScenarioError` naming the
field and value).
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from .errors import ScenarioError
from .modes import VEHICLE_MODES, Mode
from .rebalancing import Rebalancing, parse_rebalancing

HOLD, NO_HOLD = "hold", "none"


@dataclass(frozen=True)
class Field:
    name: str
    unit: str
    doc: str
    minimum: float = 0.0
    positive: bool = True
    integer: bool = False

    @property
    def default(self):
        """Today's default: the :class:`Policies` field's own (one place for it)."""
        value = getattr(Policies(), self.name)
        return NO_HOLD if self.name == "reservation" else value


#: every policy: name, unit, default, what it does
FIELDS: tuple[Field, ...] = (
    Field("reservation", "hold or none, per mode",
          "hold the vehicle and the dock a plan uses from the moment it is made (per mode, or "
          "one word for all)"),
    Field("charge_interval_s", "s", "how often docked vehicles recharge"),
    Field("series_interval_s", "s", "how often the hub time series is written"),
    Field("gbfs_interval_s", "s",
          "write a GBFS 3.0 feed of the hubs under output/gbfs/ this often (none: no feed)"),
    Field("gbfs_start", "ISO 8601 time", "the feed's clock at 0 s"),
    Field("gbfs_base_url", "http(s) URL, or none",
          "where the feed will be served: gbfs.json lists its files under it (none: by file "
          "name, relative to gbfs.json, so the folder can be moved or served as it is)"),
    Field("speed_lag_s", "s",
          "speeds read at t reach the router at t + this (or at the next reading, if sooner): "
          "the ride tables grow meanwhile beside SUMO, and a fixed lag keeps runs "
          "deterministic"),
    Field("hub_departure_gap_s", "s",
          "rentals leave a hub at least this far apart, and a rider boards only once SUMO has "
          "inserted the rental that left before it from the same edge (SUMO inserted two "
          "vehicles triggered at one spot in one step on top of each other)"),
    Field("reroute_gain_s", "s",
          "a rider under way is re-routed to save at least this ..."),
    Field("reroute_share", "share of the rest of the ride",
          "... and this share of the rest of its ride", positive=False),
    Field("lane_end_check_s", "s",
          "how often rentals standing at lane ends, held at lane heads, or standing in a queue "
          "are looked for"),
    Field("lane_end_wait_s", "s",
          "a rental that has stood this long at the end of a lane that does not lead on along "
          "its route is given a route on from the lane"),
    Field("lane_held_s", "s",
          "a rental that has stood this long at the head of its lane before a link that stays "
          "closed leaves through another of the lane's links"),
    Field("cross_s", "s",
          "a rider crossing the street at a hub to a ride on its other edge walks it in this "
          "time (SUMO boards no vehicle on another edge)"),
    Field("exit_wait_s", "s",
          "a hub mode whose rental SUMO has not inserted this long after its unlocking takes no "
          "new rentals until SUMO has inserted it"),
    Field("dismount_s", "s",
          "a bike or scooter rider whose vehicle has stood this long gets off and walks it to "
          "the drop-off hub, as riders do in a queue that does not move"),
    Field("pace_rides", "rides",
          "each vehicle mode's rides are planned at its pace: the median realised over planned "
          "moving time of its last this many rides in the run (1 until 10 have ended; never "
          "below 1), learned from the loop's own vehicles; 0: rides at the speeds alone",
          positive=False, integer=True),
    Field("expected_flow_s", "s",
          "with router.availability expected, each hub mode's net flow of vehicles is learned "
          "from the run's own pickups and returns, decayed with this time constant, and "
          "extrapolated to a traveller's arrival; 0: planned pickups and returns alone",
          positive=False),
    Field("rebalancing", "mapping, or none",
          "vans that move e-bikes and e-scooters between hubs in SUMO's traffic "
          "(ehubsim.rebalancing.Rebalancing: vans, capacity, interval_s, strategy, depot, ...)"),
    Field("max_replans_per_step", "replans",
          "a traveller replanned more often than this in one step (the router and the hub "
          "disagree) fails instead", minimum=1, integer=True),
)
NAMES = tuple(f.name for f in FIELDS)
#: the policies a study may vary as factors of their own (numbers)
NUMERIC = tuple(f.name for f in FIELDS
                if f.name not in ("reservation", "gbfs_start", "gbfs_base_url", "rebalancing"))


@dataclass(frozen=True)
class Policies:
    """The closed loop's policies (see :data:`FIELDS`); frozen, the defaults as tuned."""

    reservation: Mapping[Mode, str] = field(
        default_factory=lambda: dict.fromkeys(VEHICLE_MODES, NO_HOLD))
    charge_interval_s: float = 60.0
    series_interval_s: float = 60.0
    gbfs_interval_s: float | None = None
    gbfs_start: str = "2026-01-01T00:00:00Z"
    gbfs_base_url: str | None = None
    speed_lag_s: float = 30.0
    hub_departure_gap_s: float = 3.0
    reroute_gain_s: float = 60.0
    reroute_share: float = 0.2
    lane_end_check_s: float = 10.0
    lane_end_wait_s: float = 30.0
    lane_held_s: float = 90.0
    cross_s: float = 1.0
    exit_wait_s: float = 120.0
    dismount_s: float = 120.0
    pace_rides: int = 50
    expected_flow_s: float = 900.0
    rebalancing: Rebalancing | None = None
    max_replans_per_step: int = 4

    def holds(self, mode: Mode) -> bool:
        return self.reservation[mode] == HOLD

    def replace(self, **changes) -> Policies:
        return dataclasses.replace(self, **changes)


assert tuple(f.name for f in dataclasses.fields(Policies)) == NAMES


def _err(msg, path, fld, value=None):
    return ScenarioError(msg, file=path, field=fld, value=value)


def check_value(name: str, value, path=None, where: str | None = None):
    """One policy's value, checked (a number for the numeric ones)."""
    spec = next(f for f in FIELDS if f.name == name)
    where = where or f"policies.{name}"
    if name == "reservation":
        return _reservation(value, path, where)
    if name == "gbfs_start":
        return _start(value, path, where)
    if name == "gbfs_base_url":
        if value is None:
            return None
        from urllib.parse import urlparse

        url = urlparse(str(value)) if isinstance(value, str) else None
        if url is None or url.scheme not in ("http", "https") or not url.netloc:
            raise _err("must be an http(s) URL, e.g. https://example.org/gbfs/", path, where,
                       value)
        return str(value)
    if name == "gbfs_interval_s" and value is None:
        return None
    if name == "rebalancing":
        return parse_rebalancing(value, path, where)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _err("must be a finite number" + (f" of {spec.unit}" if spec.unit else ""), path,
                   where, value)
    if spec.integer and value != int(value):
        raise _err("must be a whole number", path, where, value)
    if value < spec.minimum or (spec.positive and value <= 0):
        raise _err(f"must be {'>' if spec.positive else '>='} {spec.minimum:g}", path, where,
                   value)
    if name == "reroute_share" and value > 1:
        raise _err("must be a share in [0, 1]", path, where, value)
    return int(value) if spec.integer else float(value)


def _reservation(value, path, where) -> dict[Mode, str]:
    if isinstance(value, str):
        value = dict.fromkeys((m.value for m in VEHICLE_MODES), value)
    if not isinstance(value, Mapping):
        raise _err(f"must be '{HOLD}', '{NO_HOLD}' or a mapping per mode", path, where, value)
    unknown = set(value) - {m.value for m in VEHICLE_MODES}
    if unknown:
        key = sorted(map(str, unknown))[0]
        raise _err(f"unknown key; expected some of {sorted(m.value for m in VEHICLE_MODES)}",
                   path, f"{where}.{key}", key)
    out = {}
    for m in VEHICLE_MODES:
        v = value.get(m.value, NO_HOLD)
        if v not in (HOLD, NO_HOLD):
            raise _err(f"must be '{HOLD}' or '{NO_HOLD}'", path, f"{where}.{m}", v)
        out[m] = v
    return out


def _start(value, path, where) -> str:
    try:
        when = dt.datetime.fromisoformat(str(value).replace("Z", "+00:00"))
        if when.tzinfo is None:
            raise ValueError
    except ValueError:
        raise _err("must be an ISO 8601 date and time with a zone, e.g. 2026-01-01T08:00:00Z",
                   path, where, value) from None
    return str(value)


def parse_policies(doc, path=None, *, end_s: float = 0.0) -> Policies:
    """A scenario's ``policies:`` mapping as :class:`Policies` (every key checked)."""
    doc = {} if doc is None else doc
    if not isinstance(doc, Mapping):
        raise _err("must be a mapping", path, "policies", doc)
    unknown = set(doc) - set(NAMES)
    if unknown:
        key = sorted(map(str, unknown))[0]
        raise _err(f"unknown key; expected some of {sorted(NAMES)}", path, f"policies.{key}",
                   key)
    values = {name: check_value(name, doc[name], path) for name in NAMES if name in doc}
    policies = Policies(**values)
    try:  # every stamp of the run must be a date: 9999-12-31T23:59Z plus an hour is none
        start = dt.datetime.fromisoformat(policies.gbfs_start.replace("Z", "+00:00"))
        (start + dt.timedelta(seconds=end_s)).astimezone(dt.timezone.utc)
    except (OverflowError, ValueError):
        raise _err(f"the feed's clock would pass the year 9999 within the run's {end_s:g} s",
                   path, "policies.gbfs_start", policies.gbfs_start) from None
    return policies


def reference() -> str:
    """The table of every policy (name, unit, default, meaning), for the documentation."""
    rows = ["| policy | unit | default | what it does |", "|---|---|---|---|"]
    for f in FIELDS:
        default = "none" if f.default is None else f.default
        rows.append(f"| `{f.name}` | {f.unit} | {default} | {f.doc} |")
    return "\n".join(rows)

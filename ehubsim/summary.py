"""The run summary as a type: :class:`RunSummary`, computed from the final records
(:func:`summarise`), written as ``summary.json`` by :meth:`RunSummary.to_json`.

The JSON keeps the field order of the dataclass, so the file reads as it always has: the
outcome, the travellers, their times and modes, energy, the hub counters, the timings, then the
notes on what was left out. ``output_error`` is written only when a write failed.
"""

from __future__ import annotations

import dataclasses
import json
import statistics
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .journey import Leg
from .ledger import FinalRecord, TripStatus, mode_combination
from .modes import VEHICLE_MODES, Mode, ModeParams


@dataclass(frozen=True)
class TimeStats:
    """Median and mean of a list of seconds (``None`` with no values)."""

    median: float | None = None
    mean: float | None = None

    @classmethod
    def of(cls, xs: list[float]) -> TimeStats:
        if not xs:
            return cls()
        return cls(round(statistics.median(xs), 3), round(statistics.fmean(xs), 3))


@dataclass(frozen=True)
class Share:
    """A count of completed travellers and its share of them."""

    travellers: int
    share: float | None


@dataclass(frozen=True)
class RouterTiming:
    median: float | None = None  #: ms a routing
    total_s: float = 0.0
    routings: int = 0


@dataclass(frozen=True)
class LeftOut:
    """Travellers of the demand who never entered the simulation, by reason."""

    travellers: int = 0
    reasons: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class InvalidOD:
    """O-D rows with no walking path (their count and the first few)."""

    count: int = 0
    first: list = field(default_factory=list)


@dataclass(frozen=True)
class HubCounts:
    """What the hubs and the un-jamming policies counted over the run."""

    stockouts: int = 0
    stockouts_expected_by_plan: int = 0  #: of them: the plan expected fewer than 1 vehicle
    walked_after_stockouts: int = 0
    rerouted_on_the_way: int = 0
    rerouted_from_lane_ends: int = 0
    got_off_in_standing_queues: int = 0
    low_soc_replans: int = 0
    full_dock_events: int = 0
    hubs_closed_while_rentals_wait: int = 0
    turned_away_at_closed_hubs: int = 0
    pickups: int = 0
    dropoffs: int = 0
    vehicles_in_use_at_end: dict[str, int] = field(
        default_factory=lambda: {m.value: 0 for m in VEHICLE_MODES})
    vehicles_lost: dict[str, dict[str, int]] = field(default_factory=dict)
    router_ms: RouterTiming = RouterTiming()


@dataclass(frozen=True)
class Timing:
    steps: int = 0
    sumo_step_s: float = 0.0
    plugin_s: float = 0.0
    wall_s: float = 0.0


@dataclass(frozen=True)
class Ratio:
    """Realised over planned time of a set of legs or journeys: how many, median, 90th
    percentile (None with none)."""

    legs: int = 0
    median: float | None = None
    p90: float | None = None

    @classmethod
    def of(cls, ratios: list[float]) -> Ratio:
        if not ratios:
            return cls()
        return cls(len(ratios), round(float(np.median(ratios)), 4),
                   round(float(np.percentile(ratios, 90)), 4))


@dataclass(frozen=True)
class Fidelity:
    """How well the plan predicted the ride: realised over planned time, per mode and for
    whole journeys, of the completed travellers never replanned (whose legs are the planned
    ones). A ride's realised leg runs from arriving at its pickup hub to arriving at the drop-off
    hub, so it is set against its planned time plus unlocking; the leg after a ride carries the
    docking (see :func:`fidelity`)."""

    walk: Ratio = Ratio()
    ebike: Ratio = Ratio()
    escooter: Ratio = Ratio()
    ecar: Ratio = Ratio()
    journey: Ratio = Ratio()

    def by_mode(self) -> dict[str, Ratio]:
        return {m.value: getattr(self, m.value) for m in Mode}


@dataclass(frozen=True)
class TripTotals:
    """What the final records say (see :func:`summarise`)."""

    travellers: int = 0
    completed: int = 0
    failed: int = 0
    teleported: int = 0
    completion_rate: float | None = None
    failed_by_reason: dict[str, int] = field(default_factory=dict)
    planned_travel_time_s: TimeStats = TimeStats()
    realised_travel_time_s: TimeStats = TimeStats()
    fidelity: Fidelity = Fidelity()
    travellers_by_vehicle_mode: dict[str, Share] = field(default_factory=dict)
    mode_combinations: dict[str, Share] = field(default_factory=dict)
    replans: int = 0
    teleported_trips: int = 0
    energy_used_wh: dict[str, float] = field(
        default_factory=lambda: {m.value: 0 for m in VEHICLE_MODES})


@dataclass(frozen=True)
class VanTotals:
    """What the operator's vans did (``policies.rebalancing``)."""

    vans: int = 0
    strategy: str = ""
    van_km: float = 0.0
    drives: int = 0
    vehicles_moved: dict[str, int] = field(default_factory=dict)
    batteries_swapped: int = 0
    vehicles_in_vans_at_end: dict[str, int] = field(default_factory=dict)
    hubs_vans_cannot_reach: list[str] = field(default_factory=list)


#: the groups a summary is made of, in the order summary.json lists their fields
_GROUPS = {"trips": TripTotals, "hubs": HubCounts, "timing": Timing}


@dataclass(frozen=True)
class RunSummary:
    """A run's summary: its outcome, the trip totals, the hub counters, the timings and the
    notes on travellers left out. Fields of the groups read as attributes of the summary
    (``summary.completed``, ``summary.pickups``, ``summary.wall_s``)."""

    outcome: str
    reason: str = ""
    trips: TripTotals = TripTotals()
    hubs: HubCounts = HubCounts()
    timing: Timing = Timing()
    #: the parameters of every mode the run planned with (``modes:`` overrides form)
    mode_params: dict[str, dict] = field(default_factory=dict)
    net: str = ""  #: the SUMO net the run ran on (the report draws its streets)
    spawned: int = 0
    not_spawned: LeftOut = LeftOut()
    invalid_od: InvalidOD = InvalidOD()
    warnings: list[str] = field(default_factory=list)
    rebalancing: VanTotals | None = None  #: with vans only
    output_error: str | None = None

    def __getattr__(self, name: str):
        # only called for names that are not fields: those of the groups
        for group in _GROUPS:
            part = object.__getattribute__(self, group)
            if name in part.__dataclass_fields__:
                return getattr(part, name)
        raise AttributeError(name)

    def replace(self, **changes) -> RunSummary:
        return dataclasses.replace(self, **changes)

    def to_json(self) -> dict:
        """The summary as ``summary.json`` holds it (groups flattened, in field order)."""
        out: dict = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name in _GROUPS:
                out.update(dataclasses.asdict(value))
            elif f.name not in ("output_error", "rebalancing") or value is not None:
                out[f.name] = dataclasses.asdict(value) if isinstance(
                    value, (LeftOut, InvalidOD, VanTotals)) else value
        return out

    @classmethod
    def from_json(cls, data: dict) -> RunSummary:
        """The summary back from ``summary.json`` (keys it does not know are ignored)."""
        def part(kind, values):
            kw = {}
            for f in dataclasses.fields(kind):
                if f.name in values:
                    kw[f.name] = values[f.name]
            return kind(**kw)

        trips = part(TripTotals, data)
        trips = dataclasses.replace(
            trips,
            planned_travel_time_s=TimeStats(**data.get("planned_travel_time_s", {})),
            realised_travel_time_s=TimeStats(**data.get("realised_travel_time_s", {})),
            fidelity=Fidelity(**{k: Ratio(**v) for k, v in data.get("fidelity", {}).items()}),
            travellers_by_vehicle_mode={k: Share(**v) for k, v in
                                        data.get("travellers_by_vehicle_mode", {}).items()},
            mode_combinations={k: Share(**v) for k, v in
                               data.get("mode_combinations", {}).items()})
        hubs = dataclasses.replace(part(HubCounts, data),
                                   router_ms=RouterTiming(**data.get("router_ms", {})))
        return cls(outcome=data.get("outcome", "error"), reason=data.get("reason", ""),
                   trips=trips, hubs=hubs, timing=part(Timing, data),
                   mode_params=dict(data.get("mode_params", {})),
                   net=str(data.get("net", "")),
                   spawned=data.get("spawned", 0),
                   not_spawned=LeftOut(**data.get("not_spawned", {})),
                   invalid_od=InvalidOD(**data.get("invalid_od", {})),
                   warnings=list(data.get("warnings", [])),
                   rebalancing=VanTotals(**data["rebalancing"]) if data.get("rebalancing")
                   else None,
                   output_error=data.get("output_error"))


def planned_with(folder: Path) -> dict[Mode, ModeParams] | None:
    """The mode parameters a run planned with, from its ``summary.json`` (None where there is
    no readable summary or it names none: a run from before they were kept); a bad value is a
    typed error naming the file."""
    from .modes import mode_params

    path = Path(folder) / "summary.json"
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(doc, dict) or not isinstance(doc.get("mode_params"), dict):
        return None
    return mode_params(RunSummary.from_json(doc).mode_params, file=path)


def aligned_legs(records: Iterable[FinalRecord], params: Mapping[Mode, ModeParams]
                 ) -> Iterator[tuple[FinalRecord, Leg | None, float, float]]:
    """Per leg of the completed travellers never replanned: (record, planned leg, planned
    seconds, realised seconds); then per such journey (record, None, planned, realised).

    The planned legs are laid against the realised ones as the closed loop carries them out:
    a zero-length walk between two rentals at one hub is no leg in SUMO; a ride's planned time
    gains its unlocking (``pickup_s``) and start (``start_s``), and the leg after a ride its
    docking (``dropoff_s``), as their realised legs hold those waits. Legs planned under one
    second are left out (their ratio says nothing)."""
    for r in records:
        if not r.completed or r.replans or r.planned_travel_time_s is None \
                or r.realised_travel_time_s is None:
            continue
        last = len(r.planned_legs) - 1  # the loop's _next_leg skips these walks
        planned = [leg for n, leg in enumerate(r.planned_legs)
                   if leg.mode.is_vehicle or leg.distance_m > 1e-9 or n in (0, last)]
        if [leg.mode for leg in planned] != [leg.mode for leg in r.realised_legs]:
            continue
        before = None
        for plan, done in zip(planned, r.realised_legs, strict=True):
            p = params[plan.mode]
            want = plan.time_s + (p.pickup_s + (p.start_s or 0.0) if plan.mode.is_vehicle
                                  else 0.0) \
                + (params[before].dropoff_s if before is not None and before.is_vehicle else 0.0)
            before = plan.mode
            if want >= 1.0:
                yield r, plan, want, done.end_s - done.start_s
        if r.planned_travel_time_s > 0:
            yield r, None, r.planned_travel_time_s, r.realised_travel_time_s


def leg_times(records: Iterable[FinalRecord], params: Mapping[Mode, ModeParams]
              ) -> tuple[dict[Mode, list[tuple[float, float]]], list[tuple[float, float]]]:
    """(planned, realised) seconds per leg, by mode, and per journey (:func:`aligned_legs`)."""
    per: dict[Mode, list[tuple[float, float]]] = {m: [] for m in Mode}
    journeys = []
    for _, leg, want, took in aligned_legs(records, params):
        if leg is None:
            journeys.append((want, took))
        else:
            per[leg.mode].append((want, took))
    return per, journeys


def fidelity(records: Iterable[FinalRecord], params: Mapping[Mode, ModeParams]) -> Fidelity:
    """Realised over planned time per leg mode and per journey (:class:`Fidelity`; the legs
    as :func:`leg_times` pairs them)."""
    per, journeys = leg_times(records, params)
    return Fidelity(**{m.value: Ratio.of([b / a for a, b in v]) for m, v in per.items()},
                    journey=Ratio.of([b / a for a, b in journeys]))


def summarise(records: Iterable[FinalRecord],
              params: Mapping[Mode, ModeParams] | None = None) -> TripTotals:
    """The trip totals from the final records (with ``params``, the modes' parameters the run
    planned with, also their :func:`fidelity`).

    Travellers by vehicle mode and by mode combination count completed travellers by the modes
    they really used; energy counts every realised ride, completed or not (each leg's energy
    as the ledger writes it)."""
    rows = list(records)
    done = [r for r in rows if r.completed]
    planned = [r.planned_travel_time_s for r in done if r.planned_travel_time_s is not None]
    realised = [r.realised_travel_time_s for r in done if r.realised_travel_time_s is not None]
    by_mode: Counter = Counter()
    combos: Counter = Counter()
    energy: dict[str, float] = {}
    for r in rows:
        for leg in r.realised_legs:
            if leg.mode is not Mode.WALK:
                energy[leg.mode.value] = energy.get(leg.mode.value, 0) + round(leg.energy_wh, 4)
    for r in done:
        used = set(r.realised_modes)
        combos[mode_combination(used)] += 1
        for m in VEHICLE_MODES:
            by_mode[m.value] += m.value in used
    reasons = Counter(r.reason for r in rows if r.status is TripStatus.FAILED)

    def share(n: int) -> Share:
        return Share(n, round(n / len(done), 4) if done else None)

    return TripTotals(
        travellers=len(rows),
        completed=len(done),
        failed=sum(r.status is TripStatus.FAILED for r in rows),
        teleported=sum(r.status is TripStatus.TELEPORTED for r in rows),
        completion_rate=round(len(done) / len(rows), 4) if rows else None,
        failed_by_reason=dict(sorted(reasons.items())),
        planned_travel_time_s=TimeStats.of(planned),
        realised_travel_time_s=TimeStats.of(realised),
        fidelity=fidelity(rows, params) if params is not None else Fidelity(),
        travellers_by_vehicle_mode={m: share(n) for m, n in by_mode.items()},
        mode_combinations={c: share(n) for c, n in
                           sorted(combos.items(), key=lambda kv: -kv[1])},
        replans=sum(r.replans for r in rows),
        teleported_trips=sum(int(r.teleported) for r in rows),
        energy_used_wh={m.value: round(energy.get(m.value, 0), 2) for m in VEHICLE_MODES},
    )


__all__ = ["Fidelity", "HubCounts", "InvalidOD", "LeftOut", "Ratio", "RouterTiming",
           "RunSummary", "Share", "TimeStats", "Timing", "TripTotals", "aligned_legs", "fidelity",
           "leg_times", "planned_with", "summarise"]

"""The run's ledger: one final record per traveller, a hub time series, a run summary.

Records are appended and flushed as they happen (``trips.csv``, ``hub_series.csv``), so a crash
loses nothing already written; ``summary.json`` is written when the run closes, whatever ends it
(``outcome``: completed, interrupted or error, with its ``reason``).
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import enum
import functools
import itertools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, TypeVar

from .errors import OutputError
from .journey import Leg
from .modes import VEHICLE_MODES, Mode


class _Summary(Protocol):
    """What the ledger needs of a run summary (:class:`ehubsim.summary.RunSummary`)."""

    @property
    def outcome(self) -> str: ...

    def replace(self: S, **changes) -> S: ...

    def to_json(self) -> dict: ...


S = TypeVar("S", bound=_Summary)

TRIP_COLUMNS = [
    "traveller", "profile", "spawn_s", "origin_edge", "destination_edge", "status", "reason",
    "end_s", "planned_cost", "planned_travel_time_s", "planned_modes", "realised_travel_time_s",
    "realised_modes", "replans", "teleported", "planned_legs", "realised_legs",
]
SERIES_COLUMNS = ["time_s", "hub", "mode", "stock", "held", "dock_holds", "docks", "mean_soc",
                  "pickups", "dropoffs", "stockouts", "full_docks"]
#: the series' columns where a hub mode has chargers (vehicles charging, waiting for one)
CHARGER_COLUMNS = ["charging", "charge_waiting"]
#: the operator's logs, written as their rows come (header first)
LOGS = ("rebalancing.csv", "stockouts.csv")


@dataclass
class RealisedLeg:
    """A leg as SUMO carried it out."""

    mode: Mode
    start_s: float
    end_s: float = float("nan")
    from_hub: str | None = None
    to_hub: str | None = None
    distance_m: float = 0.0
    energy_wh: float = 0.0
    vehicle: str | None = None

    def as_dict(self) -> dict:
        return {"mode": self.mode.value, "start_s": self.start_s, "end_s": self.end_s,
                "from_hub": self.from_hub, "to_hub": self.to_hub,
                "distance_m": round(self.distance_m, 3), "energy_wh": round(self.energy_wh, 4),
                "vehicle": self.vehicle}


@dataclass
class TripRecord:
    traveller: str
    profile: str
    spawn_s: float
    origin_edge: str
    destination_edge: str
    planned: tuple[Leg, ...] = ()
    planned_cost: float = float("nan")
    planned_travel_time_s: float = float("nan")
    realised: list[RealisedLeg] = field(default_factory=list)
    replans: int = 0
    teleported: bool = False

    def final(self, status: TripStatus, reason: str, end_s: float) -> FinalRecord:
        """The traveller's one final record, as ``trips.csv`` has it."""
        status = TripStatus(status)
        done = status is TripStatus.COMPLETED
        return FinalRecord(
            self.traveller, self.profile, self.spawn_s, self.origin_edge, self.destination_edge,
            status, reason, end_s, _num(self.planned_cost), _num(self.planned_travel_time_s),
            tuple(self.planned), _num(end_s - self.spawn_s) if done else None,
            tuple(dataclasses.replace(leg) for leg in self.realised), self.replans,
            self.teleported)


class TripStatus(str, enum.Enum):
    """How a traveller's trip ended."""

    COMPLETED = "completed"
    FAILED = "failed"
    TELEPORTED = "teleported"  #: completed, but SUMO teleported the rider's vehicle

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class FinalRecord:
    """A traveller's one final record: a row of ``trips.csv`` (times in seconds, rounded to
    the millisecond as written; None where the file has an empty cell)."""

    traveller: str
    profile: str
    spawn_s: float
    origin_edge: str
    destination_edge: str
    status: TripStatus
    reason: str
    end_s: float
    planned_cost: float | None
    planned_travel_time_s: float | None
    planned_legs: tuple[Leg, ...]
    realised_travel_time_s: float | None
    realised_legs: tuple[RealisedLeg, ...]
    replans: int
    teleported: bool

    @property
    def completed(self) -> bool:
        return self.status is TripStatus.COMPLETED

    @property
    def planned_modes(self) -> tuple[str, ...]:
        return tuple(leg.mode.value for leg in self.planned_legs)

    @property
    def realised_modes(self) -> tuple[str, ...]:
        return tuple(leg.mode.value for leg in self.realised_legs)

    def row(self) -> dict:
        """The record as a row of ``trips.csv`` (:data:`TRIP_COLUMNS`)."""
        return {
            "traveller": self.traveller, "profile": self.profile, "spawn_s": self.spawn_s,
            "origin_edge": self.origin_edge, "destination_edge": self.destination_edge,
            "status": self.status.value, "reason": self.reason, "end_s": self.end_s,
            "planned_cost": _cell(self.planned_cost),
            "planned_travel_time_s": _cell(self.planned_travel_time_s),
            "planned_modes": " ".join(self.planned_modes),
            "realised_travel_time_s": _cell(self.realised_travel_time_s),
            "realised_modes": " ".join(self.realised_modes),
            "replans": self.replans, "teleported": int(self.teleported),
            "planned_legs": "[" + ", ".join(map(_leg_json, self.planned_legs)) + "]",
            "realised_legs": json.dumps([leg.as_dict() for leg in self.realised_legs]),
        }

    @classmethod
    def from_row(cls, row: dict) -> FinalRecord:
        """The record back from a row of ``trips.csv`` (as :meth:`row` wrote it; a column or
        leg field a reader does not need may be missing). A ValueError says what is wrong."""
        def num(key: str) -> float | None:
            value = row.get(key)
            return float(value) if value not in ("", None) else None

        def given(key: str, default: float) -> float:
            value = num(key)
            return default if value is None else value

        def legs(key: str, make) -> tuple:
            out = []
            for n, d in enumerate(json.loads(row.get(key) or "[]")):
                try:
                    out.append(make(d))
                except (KeyError, TypeError, ValueError) as exc:
                    raise ValueError(f"{key}[{n}] is not a leg ({type(exc).__name__}: "
                                     f"{exc})") from None
            return tuple(out)

        planned = legs("planned_legs", lambda d: Leg(
            Mode(d["mode"]), tuple(d.get("edges", ())), float(d.get("from_pos_m", 0.0)),
            float(d.get("to_pos_m", 0.0)), float(d.get("distance_m", 0.0)),
            float(d["time_s"]), float(d.get("energy_wh", 0.0)), d.get("from_hub"),
            d.get("to_hub")))
        realised = legs("realised_legs", lambda d: RealisedLeg(
            Mode(d["mode"]), float(d["start_s"]), float(d["end_s"]), d.get("from_hub"),
            d.get("to_hub"), float(d.get("distance_m", 0.0)), float(d.get("energy_wh", 0.0)),
            d.get("vehicle")))
        return cls(row.get("traveller", ""), row.get("profile", ""), given("spawn_s", 0.0),
                   row.get("origin_edge", ""), row.get("destination_edge", ""),
                   TripStatus(row["status"]), row.get("reason", ""),
                   given("end_s", float("nan")), num("planned_cost"),
                   num("planned_travel_time_s"), planned, num("realised_travel_time_s"),
                   realised, int(row.get("replans") or 0),
                   bool(int(row.get("teleported") or 0)))


@functools.lru_cache(maxsize=1 << 16)
def _leg_json(leg: Leg) -> str:
    """A planned leg as JSON (legs are immutable and the router hands out the same ones)."""
    return json.dumps(leg.as_dict())


def _num(x: float) -> float | None:
    """A time or cost as the ledger keeps it: rounded to the millisecond; None for NaN."""
    return None if x != x else round(float(x), 3)


def _cell(x: float | None):
    return "" if x is None else x


class Ledger:
    """Writes the ledger files of one run into ``folder``.

    Opening it replaces the previous run's three files at once: ``summary.json`` then says
    ``"outcome": "running"`` until :meth:`close` writes the real one, so a run killed by SIGKILL
    never leaves an old summary beside new trip rows. The summary's space is reserved on disk
    at the start, so it can still be written when the disk has filled up meanwhile. A failed
    write is kept as :attr:`failure` (an :class:`OutputError` naming the file and how many rows
    it got) and raised once; that file is written no more, the others go on, and the records
    stay in :attr:`final` either way."""

    FILES = ("trips.csv", "hub_series.csv", "summary.json", "hubs.csv", *LOGS)
    _SUMMARY_RESERVE = 1 << 16

    def __init__(self, folder: Path, *, chargers: bool = False):
        self.folder = Path(folder)
        self._logs: dict[str, tuple] = {}  # name -> (file, writer)
        self.folder.mkdir(parents=True, exist_ok=True)
        for name in self.FILES:
            (self.folder / name).unlink(missing_ok=True)
        self._summary_fh = (self.folder / "summary.json").open("w+")
        running = json.dumps({"outcome": "running"})  # padded: the blocks stay allocated
        self._summary_fh.write(running.ljust(self._SUMMARY_RESERVE - 1) + "\n")
        self._summary_fh.flush()
        os.fsync(self._summary_fh.fileno())
        self._trips_fh = (self.folder / "trips.csv").open("w", newline="")
        self._trips = csv.DictWriter(self._trips_fh, TRIP_COLUMNS)
        self._series_fh = (self.folder / "hub_series.csv").open("w", newline="")
        self._series = csv.writer(self._series_fh)
        self.rows_written = {"trips.csv": 0, "hub_series.csv": 0, **dict.fromkeys(LOGS, 0)}
        self.final: dict[str, FinalRecord] = {}
        self.failure: OutputError | None = None  # the first failed write
        self._failed: set[str] = set()
        self.closed = False
        self._write("trips.csv", self._trips_fh, self._trips.writeheader, 0)
        self._write("hub_series.csv", self._series_fh,
                    lambda: self._series.writerow(SERIES_COLUMNS
                                                  + (CHARGER_COLUMNS if chargers else [])), 0)

    def _write(self, name: str, fh, write, rows: int) -> None:
        if name in self._failed:
            return  # the run is ending: the records are kept in memory, other files go on
        try:
            write()
            fh.flush()
        except OSError as exc:
            err = OutputError(f"could not write {name} after {self.rows_written[name]} rows: "
                              f"{exc.strerror or exc}", file=self.folder / name)
            self._failed.add(name)
            if self.failure is None:
                self.failure = err
            raise err from exc
        self.rows_written[name] += rows

    def hubs(self, rows: list[dict]) -> None:
        """Where the hubs are (id, name, edge, pos, x, y, lon, lat), written once at the start
        for the report and the map."""
        path = self.folder / "hubs.csv"
        with path.open("w", newline="") as fh:
            w = csv.DictWriter(fh, ["hub", "name", "edge", "pos_m", "x", "y", "lon", "lat"])
            w.writeheader()
            w.writerows(rows)

    def finish(self, record: TripRecord, status: str, reason: str, end_s: float) -> None:
        """The one final record of a traveller (kept, and written unless a write failed)."""
        if record.traveller in self.final:
            raise RuntimeError(f"traveller {record.traveller} already has a final record")
        final = record.final(TripStatus(status), reason, end_s)
        self.final[record.traveller] = final
        row = final.row()
        self._write("trips.csv", self._trips_fh, lambda: self._trips.writerow(row), 1)

    def log(self, name: str, columns: list[str], row: dict) -> None:
        """One row of an operator's log (``LOGS``), its file opened with the first."""
        if name not in self._logs:
            fh = (self.folder / name).open("w", newline="")
            w = csv.DictWriter(fh, columns)
            self._logs[name] = (fh, w)
            self._write(name, fh, w.writeheader, 0)
        fh, w = self._logs[name]
        self._write(name, fh, lambda: w.writerow(row), 1)

    def hub_rows(self, rows) -> None:
        self._write("hub_series.csv", self._series_fh, lambda: self._series.writerows(rows),
                    len(rows))

    def close(self, summary: S) -> S:
        """Write the summary and close the files; never raises (see :attr:`failure`). Returns
        the summary as written (with the output error, if a write failed)."""
        if self.closed:
            return summary
        self.closed = True
        if self.failure is not None:
            summary = summary.replace(output_error=str(self.failure))
            if summary.outcome == "completed":  # the run ended, its ledger did not
                summary = summary.replace(outcome="error", reason=str(self.failure))
        for fh in (self._trips_fh, self._series_fh, *(f for f, _ in self._logs.values())):
            with contextlib.suppress(OSError):  # already reported as the failure
                fh.close()
        text = json.dumps(summary.to_json(), indent=2) + "\n"
        try:
            self._summary_fh.seek(0)
            self._summary_fh.write(text)
            self._summary_fh.truncate()
            self._summary_fh.close()
        except OSError as exc:
            if self.failure is None:
                self.failure = OutputError(f"could not write summary.json: "
                                           f"{exc.strerror or exc}",
                                           file=self.folder / "summary.json")
            with contextlib.suppress(OSError):
                self._summary_fh.close()
        return summary


def hub_stockouts(series: list[dict]) -> list[dict]:
    """Per hub and mode of a hub time series (rows of ``hub_series.csv``): pickups, the
    travellers who found no vehicle (``stockouts``), the minutes with no vehicle available
    (stock minus held; each row's state held until the next row) and the fewest available at
    any row (``min_available``: vehicles nobody needed)."""
    rows: dict[tuple[str, str], list] = {}
    for r in series:
        rows.setdefault((r["hub"], r["mode"]), []).append(r)
    out = []
    for (hub, mode), rs in rows.items():
        minutes = 0.0
        for a, b in itertools.pairwise(rs):
            if int(a["stock"]) - int(a["held"]) <= 0:
                minutes += (float(b["time_s"]) - float(a["time_s"])) / 60.0
        out.append({"hub": hub, "mode": mode, "pickups": int(rs[-1]["pickups"]),
                    "stockouts": int(rs[-1]["stockouts"]), "stockout_minutes": round(minutes, 2),
                    "min_available": min(int(r["stock"]) - int(r["held"]) for r in rs)})
    return out


def mode_combination(modes) -> str:
    """The journey's kind by the vehicle modes it uses: ``walk only``, ``walk + ebike``,
    ``walk + ebike + ecar`` (vehicle modes in their fixed order, each once)."""
    used = {str(m) for m in modes}
    vehicles = [m.value for m in VEHICLE_MODES if m.value in used]
    return "walk only" if not vehicles else " + ".join(["walk", *vehicles])

"""The run's ledger: one final record per traveller, a hub time series, a run summary.

Records are appended and flushed as they happen (``trips.csv``, ``hub_series.csv``), so a crash
loses nothing already written; ``summary.json`` is written when the run closes.
"""

from __future__ import annotations

import csv
import json
import statistics
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from .journey import Leg
from .modes import Mode

TRIP_COLUMNS = [
    "traveller", "profile", "spawn_s", "origin_edge", "destination_edge", "status", "reason",
    "end_s", "planned_cost", "planned_travel_time_s", "planned_modes", "realised_travel_time_s",
    "realised_modes", "replans", "teleported", "planned_legs", "realised_legs",
]
SERIES_COLUMNS = ["time_s", "hub", "mode", "stock", "held", "dock_holds", "docks", "mean_soc",
                  "pickups", "dropoffs", "stockouts", "full_docks"]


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

    def row(self, status: str, reason: str, end_s: float) -> dict:
        done = status == "completed"
        return {
            "traveller": self.traveller, "profile": self.profile, "spawn_s": self.spawn_s,
            "origin_edge": self.origin_edge, "destination_edge": self.destination_edge,
            "status": status, "reason": reason, "end_s": end_s,
            "planned_cost": _r(self.planned_cost),
            "planned_travel_time_s": _r(self.planned_travel_time_s),
            "planned_modes": " ".join(leg.mode.value for leg in self.planned),
            "realised_travel_time_s": _r(end_s - self.spawn_s) if done else "",
            "realised_modes": " ".join(leg.mode.value for leg in self.realised),
            "replans": self.replans, "teleported": int(self.teleported),
            "planned_legs": json.dumps([leg.as_dict() for leg in self.planned]),
            "realised_legs": json.dumps([leg.as_dict() for leg in self.realised]),
        }


def _r(x: float):
    return "" if x != x else round(float(x), 3)


class Ledger:
    """Writes the ledger files of one run into ``folder``."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._trips_fh = (self.folder / "trips.csv").open("w", newline="")
        self._trips = csv.DictWriter(self._trips_fh, TRIP_COLUMNS)
        self._trips.writeheader()
        self._series_fh = (self.folder / "hub_series.csv").open("w", newline="")
        self._series = csv.writer(self._series_fh)
        self._series.writerow(SERIES_COLUMNS)
        self.final: dict[str, dict] = {}
        self.closed = False

    def finish(self, record: TripRecord, status: str, reason: str, end_s: float) -> None:
        """The one final record of a traveller."""
        if record.traveller in self.final:
            raise RuntimeError(f"traveller {record.traveller} already has a final record")
        row = record.row(status, reason, end_s)
        self.final[record.traveller] = row
        self._trips.writerow(row)
        self._trips_fh.flush()

    def hub_rows(self, rows) -> None:
        self._series.writerows(rows)
        self._series_fh.flush()

    def close(self, summary: dict) -> None:
        self._trips_fh.close()
        self._series_fh.close()
        (self.folder / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        self.closed = True


def summarise(final: dict[str, dict], counters: dict, timing: dict) -> dict:
    """The run summary from the final trip records and the hub counters."""
    rows = list(final.values())
    done = [r for r in rows if r["status"] == "completed"]
    planned = [float(r["planned_travel_time_s"]) for r in done if r["planned_travel_time_s"] != ""]
    realised = [float(r["realised_travel_time_s"]) for r in done]
    modes = Counter()
    energy = Counter()
    for r in done:
        for leg in json.loads(r["realised_legs"]):
            energy[leg["mode"]] += leg["energy_wh"]
        for m in set(r["realised_modes"].split()):
            modes[m] += 1
    reasons = Counter(r["reason"] for r in rows if r["status"] == "failed")
    med = lambda xs: round(statistics.median(xs), 3) if xs else None  # noqa: E731
    return {
        "travellers": len(rows),
        "completed": len(done),
        "failed": sum(r["status"] == "failed" for r in rows),
        "teleported": sum(r["status"] == "teleported" for r in rows),
        "completion_rate": round(len(done) / len(rows), 4) if rows else None,
        "failed_by_reason": dict(sorted(reasons.items())),
        "planned_travel_time_s": {"median": med(planned),
                                  "mean": round(statistics.fmean(planned), 3) if planned else None},
        "realised_travel_time_s": {"median": med(realised),
                                   "mean": round(statistics.fmean(realised), 3) if realised
                                   else None},
        "mode_shares": {m: round(n / len(done), 4) for m, n in sorted(modes.items())} if done
        else {},
        "replans": sum(int(r["replans"]) for r in rows),
        "teleported_trips": sum(int(r["teleported"]) for r in rows),
        "energy_used_wh": {m: round(e, 2) for m, e in sorted(energy.items()) if m != "walk"},
        **counters,
        **timing,
    }

"""Results as types: each traveller's final record is a FinalRecord with a TripStatus, the one
written to trips.csv, and the summary is computed from the records, not re-read from the file."""

from __future__ import annotations

import csv
import json
import statistics

import pytest

from ehubsim.journey import Leg
from ehubsim.ledger import FinalRecord, TripStatus
from ehubsim.modes import Mode, mode_params
from ehubsim.runner import run
from ehubsim.summary import RunSummary

from .helpers import scenario


def test_records_are_typed_and_are_what_trips_csv_holds(tmp_path):
    res = run(scenario(tmp_path))
    with (res.output / "trips.csv").open(newline="") as fh:
        rows = {r["traveller"]: r for r in csv.DictReader(fh)}
    assert len(res.records) == len(rows) == res.summary.travellers > 0
    for rec in res.records:
        assert isinstance(rec, FinalRecord) and isinstance(rec.status, TripStatus)
        assert all(isinstance(leg, Leg) for leg in rec.planned_legs)
        written = rows[rec.traveller]
        assert {k: str(v) for k, v in rec.row().items()} == written
        again = FinalRecord.from_row(written)  # and read back, as the report and calibrate do
        assert {k: str(v) for k, v in again.row().items()} == written
        assert " ".join(rec.realised_modes) == written["realised_modes"]
    done = [r for r in rows.values() if r["status"] == "completed"]
    s = res.summary  # the same figures, by hand from the file
    assert s.completed == len(done) == sum(r.completed for r in res.records)
    assert s.realised_travel_time_s.median == round(statistics.median(
        float(r["realised_travel_time_s"]) for r in done), 3)
    energy = sum(leg["energy_wh"] for r in rows.values() for leg in json.loads(r["realised_legs"])
                 if leg["mode"] == "ebike")
    assert s.energy_used_wh["ebike"] == round(energy, 2)


def test_a_status_is_its_word():
    assert str(TripStatus.COMPLETED) == "completed" == TripStatus("completed")


def test_the_summary_is_a_type_that_writes_and_reads_summary_json(tmp_path):
    res = run(scenario(tmp_path))
    on_disk = json.loads((res.output / "summary.json").read_text())
    assert on_disk == res.summary.to_json()
    assert RunSummary.from_json(on_disk) == res.summary
    assert list(on_disk)[:4] == ["outcome", "reason", "travellers", "completed"]
    assert "output_error" not in on_disk  # written only when a write failed
    planned_with = mode_params(on_disk["mode_params"])  # what the run planned with, re-read
    assert planned_with[Mode.WALK].edge_s == 1.0 and planned_with[Mode.EBIKE].start_s > 0
    assert res.summary.pickups == res.summary.hubs.pickups > 0  # a group's field, read flat
    with pytest.raises(AttributeError):
        res.summary.no_such_field  # noqa: B018

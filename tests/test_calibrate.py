"""ehubsim calibrate: the fit recovers known delays; its file round-trips into a scenario."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml

from ehubsim import calibrate
from ehubsim.cli import main
from ehubsim.errors import InputError
from ehubsim.journey import Leg
from ehubsim.ledger import FinalRecord, RealisedLeg, TripStatus
from ehubsim.modes import Mode, mode_params, planning_params
from ehubsim.scenario import load_scenario
from ehubsim.summary import fidelity

from .helpers import scenario

PARAMS = planning_params(mode_params(), "nonInteracting", 1.0)


def journey(n: int, rng, *, junction_s: float, late_start_s: float, edge_s: float):
    """A walk - e-bike - walk record whose realised legs ran late by known amounts: the ride
    by late_start_s and junction_s a junction, the walks by edge_s an edge walked."""
    walk_edges = int(rng.integers(1, 6))
    ride_edges = int(rng.integers(2, 12))
    ride_s, walk_s = float(rng.uniform(60, 600)), float(rng.uniform(30, 300))
    p = PARAMS[Mode.EBIKE]
    legs = (Leg(Mode.WALK, ("a",) * walk_edges, 0, 1, walk_s * 1.39, walk_s),
            Leg(Mode.EBIKE, ("b",) * ride_edges, 0, 1, ride_s * 4, ride_s, 1.0, "h1", "h2"),
            Leg(Mode.WALK, ("c",) * walk_edges, 0, 1, walk_s * 1.39, walk_s))
    noise = rng.normal(0, 0.5, 3)
    took = [walk_s + edge_s * walk_edges + noise[0],
            ride_s + p.pickup_s + p.start_s + late_start_s + junction_s * (ride_edges - 1)
            + noise[1],
            walk_s + p.dropoff_s + edge_s * walk_edges + noise[2]]
    t, realised = 0.0, []
    for leg, d in zip(legs, took, strict=True):
        realised.append(RealisedLeg(leg.mode, t, t + d))
        t += d
    planned = sum(leg.time_s for leg in legs) + p.pickup_s + p.start_s + p.dropoff_s
    return FinalRecord(f"t{n}", "neutral", 0.0, "a", "c", TripStatus.COMPLETED, "", t, planned,
                       planned, legs, t, tuple(realised), 0, False)


def test_the_fit_recovers_the_delays_the_plan_left_out():
    rng = np.random.default_rng(3)
    records = [journey(n, rng, junction_s=3.0, late_start_s=4.0, edge_s=0.5)
               for n in range(300)]
    before = fidelity(records, PARAMS)
    fits = {f.mode: f for f in calibrate.fit([(records, PARAMS)])}
    bike, walk = fits[Mode.EBIKE], fits[Mode.WALK]
    assert bike.fields["junction_s"] == pytest.approx(3.0, abs=0.1)
    assert bike.fields["start_s"] == pytest.approx(PARAMS[Mode.EBIKE].start_s + 4.0, abs=0.5)
    assert bike.fields["speed_factor"] == pytest.approx(1.0, abs=0.01)
    assert walk.fields["edge_s"] == pytest.approx(1.0 + 0.5, abs=0.05)  # 1 s a step, and 0.5
    assert fits[Mode.ECAR].legs == 0 and fits[Mode.ECAR].fields["junction_s"] == 0.0
    # what the fitted plan would have promised: realised / planned back to 1
    assert before.ebike.median > 1.05 and bike.before == before.ebike
    assert abs(bike.after.median - 1.0) < 0.01 and bike.after.p90 < before.ebike.p90


def test_a_calibration_file_round_trips_into_a_scenario(tmp_path):
    """A run folder (its trips.csv and summary.json as the ledger writes them) -> ehubsim
    calibrate -> a file a scenario loads with router: {calibration: FILE}."""
    import csv
    import json

    from ehubsim.ledger import TRIP_COLUMNS

    rng = np.random.default_rng(5)
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    with (run_dir / "trips.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, TRIP_COLUMNS)
        w.writeheader()
        for n in range(100):
            w.writerow(journey(n, rng, junction_s=2.0, late_start_s=0.0, edge_s=0.0).row())
    (run_dir / "summary.json").write_text(json.dumps({"mode_params": {
        m.value: dataclasses.asdict(p) for m, p in PARAMS.items()}}))
    out = tmp_path / "cal.yaml"
    assert main(["calibrate", str(run_dir), "-o", str(out)]) == 0
    modes = yaml.safe_load(out.read_text())["modes"]
    assert set(modes) == {"walk", "ebike"}  # the modes with legs enough
    assert modes["ebike"]["junction_s"] == pytest.approx(2.0, abs=0.1)
    assert main(["calibrate", str(run_dir), "-o", str(run_dir / "trips.csv")]) == 2  # an input
    sc = scenario(tmp_path / "sc")
    doc = yaml.safe_load(sc.path.read_text())
    doc["router"] = {**doc.get("router", {}), "calibration": str(out)}
    sc.path.write_text(yaml.safe_dump(doc))
    tuned = load_scenario(sc.path)
    assert tuned.calibration == out.resolve() and out.resolve() in tuned.inputs()
    assert tuned.params[Mode.EBIKE].junction_s == modes["ebike"]["junction_s"]
    assert tuned.params[Mode.WALK].edge_s == modes["walk"]["edge_s"]
    assert tuned.params[Mode.ECAR] == mode_params()[Mode.ECAR]  # not fitted: untouched


@pytest.mark.parametrize(("text", "field"), [
    ("modes: {ebike: {wheels: 2}}\n", "modes.ebike.wheels"),
    ("modes: {ebike: {junction_s: -1}}\n", "modes.ebike.junction_s"),
    ("modes: {walk: {junction_s: 2}}\n", "modes.walk.junction_s"),
    ("speed: 3\n", "(top level)"),
])
def test_a_bad_calibration_file_is_a_typed_error_naming_the_field(tmp_path, text, field):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(InputError) as err:
        calibrate.load(bad)
    assert err.value.field == field and str(bad) in str(err.value)


def test_calibrate_refuses_a_folder_that_is_no_run(tmp_path, capsys):
    assert main(["calibrate", str(tmp_path), "-o", str(tmp_path / "c.yaml")]) == 2
    assert "is not a run's output folder" in capsys.readouterr().err


def test_a_closed_loop_study_varies_the_calibration(tmp_path):
    """Two calibrations as the factor of a closed-loop study: different plans, different
    ledgers; each cell planned with its file's parameters."""
    from ehubsim.study.execute import run_study
    from ehubsim.study.spec import load_study

    sc = scenario(tmp_path / "sc")
    slow, fast = tmp_path / "slow.yaml", tmp_path / "fast.yaml"
    slow.write_text("modes: {walk: {speed_factor: 0.5, edge_s: 3.0}}\n")
    fast.write_text("modes: {walk: {speed_factor: 1.0, edge_s: 0.0}}\n")
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({
        "kind": "closed-loop", "base": str(sc.path),
        "factors": {"calibration": [str(slow), str(fast)]}, "seeds": [7], "output": "out"}))
    done = run_study(load_study(study), serial=True)
    assert not done.failed
    by = {r["levels"]["calibration"]: r for r in done.records}
    planned = {k: r["metrics"]["planned_time_median_s"] for k, r in by.items()}
    assert planned["slow"] > planned["fast"]  # the slow walker's plans are longer

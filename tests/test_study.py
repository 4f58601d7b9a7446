"""Studies: the same results serially and on a Dask LocalCluster, resumable without running a
cell twice, failing cells recorded, paired confidence intervals, validated study files."""

from __future__ import annotations

import math
import os
from pathlib import Path

import pytest
import yaml

from ehubsim.cli import main
from ehubsim.errors import StudyError
from ehubsim.study import execute, load_study, run_study
from ehubsim.study.report import ci95, summary_rows

from .conftest import ROOT
from .helpers import DATA, closed_doc, static_doc, write_study


@pytest.mark.parametrize("kind", ["static", "closed-loop"])
def test_serial_and_a_two_worker_local_cluster_give_the_same_results(tmp_path, kind):
    doc = static_doc(tmp_path) if kind == "static" else closed_doc()
    serial = load_study(write_study(tmp_path, {**doc, "output": "serial"}))
    dask = load_study(write_study(tmp_path, {**doc, "output": "dask"}, "dask.yaml"))
    a = run_study(serial, serial=True)
    b = run_study(dask, workers=2)
    n = len(serial.cells) * len(serial.seeds)
    assert not a.failed and not b.failed and a.ran == b.ran == n == (8 if kind == "static" else 4)
    assert (serial.output / "results.csv").read_text() == (dask.output / "results.csv").read_text()
    assert os.getpid() not in {r["pid"] for r in b.records}  # in the cluster's processes
    rows = (serial.output / "results.csv").read_text().splitlines()
    assert len(rows) == n + 1 and all(",ok," in r for r in rows[1:])
    if kind == "static":  # the seed draws the sample: seeds differ, cells share them
        costs = {r["seed"]: r["metrics"]["cost_mean"] for r in a.records
                 if r["cell_index"] == 0}
        assert costs[0] != costs[1]
    else:
        assert all(r["metrics"]["travellers"] == 4 for r in a.records)
    for name in ("summary.csv", "timings.csv", "report.md", "results.parquet"):
        assert (serial.output / name).is_file(), name
    assert list(serial.output.glob("*.png"))
    if kind == "static":  # categorical factors drawn as bars with their CIs
        assert {"cost_mean_by_algorithm.png", "cost_mean_by_layout.png"} <= {
            p.name for p in serial.output.glob("*.png")}


def test_a_killed_study_resumes_without_running_a_cell_twice(tmp_path, monkeypatch):
    study = load_study(write_study(tmp_path, static_doc(tmp_path)))
    real = execute.run_cell
    ran: list[tuple] = []

    def counted(kind, base, levels, seed, run_dir):
        ran.append((Path(levels["layout"]).stem, levels.get("algorithm"), seed))
        if len(ran) == 4:
            raise KeyboardInterrupt  # killed while the fourth cell runs
        return real(kind, base, levels, seed, run_dir)

    monkeypatch.setattr(execute, "run_cell", counted)
    with pytest.raises(KeyboardInterrupt):
        run_study(study, serial=True)
    assert len(list((study.output / "cells").glob("*.json"))) == 3  # what finished is kept
    first = list(ran)
    ran.clear()
    monkeypatch.setattr(execute, "run_cell", lambda *a: (ran.append(
        (Path(a[2]["layout"]).stem, a[2].get("algorithm"), a[3])), real(*a))[1])
    done = run_study(study, serial=True)
    assert done.ran == 5 and done.skipped == 3 and not set(first[:3]) & set(ran)
    assert len(set(first[:3]) | set(ran)) == 8
    fresh = load_study(write_study(tmp_path, {**static_doc(tmp_path), "output": "fresh"},
                                   "fresh.yaml"))
    run_study(fresh, serial=True)
    assert (study.output / "results.csv").read_text() == \
        (fresh.output / "results.csv").read_text()


def test_a_failing_cell_is_recorded_and_the_others_go_on(tmp_path, capsys, monkeypatch):
    from ehubsim.errors import SolverError

    doc = static_doc(tmp_path)
    path = write_study(tmp_path, doc)
    (tmp_path / "broken.yaml").write_text("# broken\n" + (tmp_path / "small.yaml").read_text())
    doc["factors"]["layout"].append("broken.yaml")
    path.write_text(yaml.safe_dump(doc))
    real = execute.evaluate_static

    def failing(base, levels, seed):  # a failure no check before the run can see
        if Path(levels["layout"]).stem == "broken":
            raise SolverError("HiGHS: solver crashed on broken.yaml")
        return real(base, levels, seed)

    monkeypatch.setattr(execute, "evaluate_static", failing)
    assert main(["study", str(path), "--serial", "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert "failed 4" in out and "solver crashed" in out
    done = run_study(load_study(path), serial=True)
    assert done.ran == 0 and len(done.failed) == 4 and len(done.records) == 12
    assert all("solver crashed" in r["error"] and "broken.yaml" in r["error"]
               for r in done.failed)
    report = (tmp_path / "out" / "report.md").read_text()
    assert "Failed:" in report and "broken" in report


def test_paired_confidence_intervals_match_a_hand_computation(tmp_path):
    study = load_study(write_study(tmp_path, {**static_doc(tmp_path), "seeds": 3}))
    base, other = study.cells[0], study.cells[2]
    assert base is study.baseline
    values = {base.label: [10.0, 12.0, 14.0], other.label: [11.0, 15.0, 16.0]}
    records = [{"cell": c, "cell_index": i, "seed": s, "status": "ok", "error": "",
                "metrics": {"cost_mean": v[s]}} for i, (c, v) in enumerate(values.items())
               for s in range(3)]
    rows = {(r["cell"], r["metric"]): r for r in summary_rows(study, records)}
    r = rows[(other.label, "cost_mean")]
    t = 4.302652729911275  # Student t, 97.5 %, 2 degrees of freedom
    mean = 14.0
    sd = math.sqrt(((11 - 14) ** 2 + (15 - 14) ** 2 + (16 - 14) ** 2) / 2)
    assert r["mean"] == pytest.approx(mean)
    assert r["ci_low"] == pytest.approx(mean - t * sd / math.sqrt(3))
    d = [1.0, 3.0, 2.0]  # paired by seed
    dsd = math.sqrt(sum((x - 2.0) ** 2 for x in d) / 2)
    assert r["diff"] == pytest.approx(2.0) and r["paired_seeds"] == 3
    assert r["diff_ci_high"] == pytest.approx(2.0 + t * dsd / math.sqrt(3))
    assert math.isnan(ci95([5.0])[1]) and ci95([5.0])[0] == 5.0


def test_confidence_intervals_stay_within_what_the_metric_can_be(tmp_path):
    """A completion rate of 0.95, 1.0, 1.0 over three seeds has a t interval past 1 (here
    [0.88, 1.05]); the summary clips it to [0, 1], and a count's to >= 0."""
    study = load_study(write_study(tmp_path, {**static_doc(tmp_path), "seeds": 3}))
    cell = study.cells[0]
    vals = {"miss_rate": [0.95, 1.0, 1.0], "cost_mean": [1.0, 0.0, 0.0]}
    records = [{"cell": cell.label, "cell_index": 0, "seed": s, "status": "ok", "error": "",
                "metrics": {m: v[s] for m, v in vals.items()}} for s in range(3)]
    rows = {r["metric"]: r for r in summary_rows(study, records) if r["cell"] == cell.label}
    assert ci95(vals["miss_rate"])[2] > 1 and ci95(vals["cost_mean"])[1] < 0
    assert rows["miss_rate"]["ci_high"] == 1.0 and rows["miss_rate"]["ci_low"] < 1.0
    assert rows["cost_mean"]["ci_low"] == 0.0 and rows["cost_mean"]["ci_high"] > 0


BAD = [
    ("unknown factor", lambda d: d["factors"].update(colour=["red"]), "factors.colour",
     "colour"),
    ("empty levels", lambda d: d["factors"].update(algorithm=[]), "factors.algorithm", "[]"),
    ("unknown layout", lambda d: d["factors"].update(layout=["nope.yaml"]),
     "factors.layout[0]", "nope.yaml"),
    ("glob matching nothing", lambda d: d["factors"].update(layout=["zz_*.yaml"]),
     "factors.layout[0]", "zz_*.yaml"),
    ("seeds 0", lambda d: d.update(seeds=0), "seeds", "0"),
    ("seeds repeated", lambda d: d.update(seeds=[1, 1]), "seeds", "[1, 1]"),
    ("baseline not a cell", lambda d: d.update(baseline={"layout": "elsewhere"}), "baseline",
     "elsewhere"),
    ("baseline naming two cells", lambda d: d.update(baseline={"layout": "small"}),
     "baseline", "small"),
    ("unknown algorithm", lambda d: d["factors"].update(algorithm=["guess"]),
     "factors.algorithm[0]", "guess"),
    ("unknown solver", lambda d: d["factors"].update(solver=["gurobi"]),
     "factors.solver[0]", "gurobi"),
    ("a solver for the exact router", lambda d: d["factors"].update(solver=["cbc"]),
     "factors", "solver=cbc"),
    ("prune not a flag", lambda d: d["factors"].update(prune=["yes"]), "factors.prune[0]",
     "yes"),
    ("handling time negative", lambda d: d["factors"].update(handling_s=[{"ecar": -5}]),
     "factors.handling_s[0].ecar", "-5"),
    ("fleet scale negative", lambda d: d["factors"].update(fleet_scale=[-1]),
     "factors.fleet_scale[0]", "-1"),
    ("soc over 1", lambda d: d["factors"].update(soc=[1.5]), "factors.soc[0]", "1.5"),
    ("demand_scale in a static study", lambda d: d["factors"].update(demand_scale=[2]),
     "factors.demand_scale", "demand_scale"),
    ("unknown kind", lambda d: d.update(kind="dynamic"), "kind", "dynamic"),
    ("base without od", lambda d: d["base"].pop("od"), "base.od", None),
    ("unknown top key", lambda d: d.update(colour=1), "colour", "colour"),
    ("plot of an unknown factor", lambda d: d.update(plots=[{"x": "size", "y": "cost_mean"}]),
     "plots[0].x", "size"),
]


@pytest.mark.parametrize(("what", "spoil", "field", "value"), BAD, ids=[b[0] for b in BAD])
def test_bad_study_files_name_file_field_and_value(tmp_path, what, spoil, field, value):
    doc = static_doc(tmp_path)
    spoil(doc)
    path = write_study(tmp_path, doc)
    with pytest.raises(StudyError) as err:
        load_study(path)
    assert err.value.file == str(path) and err.value.field == field
    if value is not None:
        assert value in str(err.value.value)
    assert main(["study", str(path)]) == 2


def test_fleet_scale_soc_and_modes_change_the_layout(grid_net):
    from ehubsim.study.evaluate import layout_doc

    doc = layout_doc(DATA / "grid_hubs.yaml", {"fleet_scale": 2.0, "soc": {"ebike": 0.4},
                                               "modes": "all"}, grid_net)
    west = doc["hubs"][0]["modes"]
    assert west["ebike"] == {"vehicles": 5, "docks": 5, "soc": 0.4}  # 3 x 2, capped at docks
    assert set(west) == {"ebike", "escooter", "ecar"}  # every mode its street allows
    assert west["escooter"]["docks"] == 5  # from the hub's largest mode
    only = layout_doc(DATA / "grid_hubs.yaml", {"modes": ["escooter"]}, grid_net)
    assert all(set(h["modes"]) == {"escooter"} for h in only["hubs"])


def test_handling_times_price_every_mode_change_and_the_heuristics_report_their_fallbacks(
        tmp_path):
    """handling_s: 0 takes the unlocking and docking out of every journey that rides (the
    cheaper for it, the walks unchanged); the published Dijkstra's cells report the vehicles it
    leaves at destinations and the on-foot reading's the searches that found nothing."""
    doc = static_doc(tmp_path, factors={"layout": ["grid_hubs.yaml"], "handling_s": [0, 60],
                                        "algorithm": ["exact", "paper", "paper-on-foot"]},
                     baseline={"handling_s": 60, "algorithm": "exact"}, seeds=1)
    done = run_study(load_study(write_study(tmp_path, doc)), serial=True)
    assert not done.failed
    got = {(r["levels"]["handling_s"], r["levels"]["algorithm"]): r["metrics"]
           for r in done.records}
    assert got["0", "exact"]["cost_mean"] < got["60", "exact"]["cost_mean"]
    assert got["60", "exact"]["share_walk_only"] < 1  # some ride, so handling matters
    assert got["60", "paper"]["share_off_hub"] > 0 == got["60", "paper-on-foot"]["share_off_hub"]
    assert got["60", "exact"]["share_no_path"] == 0 == got["60", "exact"]["time_limit_hits"]


def test_a_closed_loop_study_refuses_the_published_dijkstra(tmp_path):
    path = write_study(tmp_path, closed_doc(factors={"algorithm": ["exact", "paper"]}))
    with pytest.raises(StudyError, match="paper-on-foot") as err:
        load_study(path)
    assert err.value.field == "factors.algorithm[1]"


def test_a_speed_snapshot_from_sumo_feeds_the_static_routing(tmp_path):
    """speeds: {sumocfg, at_s} runs that configuration's traffic in SUMO to at_s and routes on
    its edge speeds (the grid has no traffic: every edge at its limit, as free flow)."""
    cfg = ROOT / "tests" / "scenarios" / "grid.sumocfg"
    doc = static_doc(tmp_path, factors={"layout": ["grid_hubs.yaml"],
                                        "speeds": ["free", {"sumocfg": str(cfg), "at_s": 30}]},
                     baseline={"speeds": "free"}, seeds=1)
    done = run_study(load_study(write_study(tmp_path, doc)), serial=True)
    assert not done.failed and len(done.records) == 2
    free, snap = (r["metrics"] for r in done.records)
    assert free["cost_mean"] == pytest.approx(snap["cost_mean"])


def test_a_study_sent_to_an_existing_scheduler_gives_the_same_results(tmp_path):
    """--scheduler ADDRESS: the study goes to a scheduler it did not start (here one of this
    process's own, with two worker processes)."""
    from dask.distributed import LocalCluster

    doc = static_doc(tmp_path)
    serial = load_study(write_study(tmp_path, {**doc, "output": "serial"}))
    remote = load_study(write_study(tmp_path, {**doc, "output": "remote"}, "remote.yaml"))
    run_study(serial, serial=True)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:  # daemonic workers, as by default
        assert main(["study", str(remote.path), "--scheduler", cluster.scheduler_address,
                     "--no-progress"]) == 0
    assert (serial.output / "results.csv").read_text() == \
        (remote.output / "results.csv").read_text()


def test_cell_keys_follow_the_code_not_the_version_string(tmp_path, monkeypatch):
    from ehubsim.study import spec

    study = load_study(write_study(tmp_path, static_doc(tmp_path)))
    key = spec.cell_key(study, study.cells[0], 0)
    assert spec.code_digest() == spec.code_digest.__wrapped__()  # over every source file
    monkeypatch.setattr(spec, "code_digest", lambda: "0" * 64)  # a router changed
    assert spec.cell_key(study, study.cells[0], 0) != key


def test_a_levels_label_names_its_files_by_their_stem_the_same_on_every_machine():
    """Cells are compared across machines by label (run_all.py --check in CI): a speed
    snapshot's configuration is named by its stem, not by the folder it was run from."""
    from ehubsim.study.spec import level_text

    snap = {"sumocfg": "/home/someone/ehubsim/sumo_scenarios/dublin_cc/dcc.sumocfg",
            "at_s": 1800.0}
    assert level_text("speeds", snap) == "sumocfg=dcc,at_s=1800"
    assert level_text("handling_s", {"ecar": 180.0}) == "ecar=180"

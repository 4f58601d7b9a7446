"""The fault matrix: however a run ends, every traveller that entered has exactly one final
record, summary.json says how it ended, the table worker is gone, and the exit code says why."""

from __future__ import annotations

import csv
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import time

import pytest
import yaml

from ehubsim.errors import OutputError, RunInterrupted
from ehubsim.runner import run

from .conftest import ROOT
from .helpers import BIKES_ONLY, HUB_A, HUB_B, HUB_C, SCEN, scenario

GRID_OD = ROOT / "tests" / "data" / "grid_od.csv"


def busy(tmp_path, **over):
    """A grid scenario with 40 minutes of demand over the test O-D pairs (about 600 travellers),
    so that a fault at t = 300 s finds many under way."""
    return scenario(tmp_path, demand={"od": str(GRID_OD), "rates": [
        {"begin_s": 0, "end_s": 2400, "per_hour": 900}]}, **over)


def records(sc):
    with (sc.output / "trips.csv").open(newline="") as fh:
        return list(csv.DictReader(fh))


def closed_ledger(sc, outcome):
    """The ledger on disk is closed: one record per traveller that entered, and the summary."""
    summary = json.loads((sc.output / "summary.json").read_text())
    rows = records(sc)
    assert summary["outcome"] == outcome
    assert len(rows) == len({r["traveller"] for r in rows}) == summary["travellers"]
    assert summary["travellers"] == summary["spawned"] > 0
    assert not multiprocessing.active_children()  # the run started no process
    return summary, rows


def at(t, action):
    def hook(plugin, conn):
        if plugin.now == t:
            action(plugin)
    return hook


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_closes_the_ledger_with_every_open_traveller_failed(tmp_path, sig, code):
    sc = busy(tmp_path)
    with pytest.raises(RunInterrupted) as err:
        run(sc, on_step=at(300, lambda p: os.kill(os.getpid(), sig)))
    assert err.value.exit_code == code
    summary, rows = closed_ledger(sc, "interrupted")
    name = signal.Signals(sig).name
    open_rows = [r for r in rows if r["reason"] == f"run interrupted: {name}"]
    assert open_rows and summary["reason"] == f"run interrupted: {name}"
    assert all(float(r["end_s"]) == 300 for r in open_rows)  # stopped before the next step
    assert summary["not_spawned"]["reasons"]["the run ended before their departure"] > 0
    assert err.value.result.summary.to_json() == summary
    assert len(err.value.result.records) == len(rows)


def test_an_error_inside_the_loop_closes_the_ledger(tmp_path):
    sc = busy(tmp_path)

    def boom(plugin):
        raise ZeroDivisionError("boom")

    with pytest.raises(ZeroDivisionError):
        run(sc, on_step=at(300, boom))
    summary, rows = closed_ledger(sc, "error")
    assert summary["reason"] == "run interrupted: ZeroDivisionError: boom"
    assert any(r["reason"] == summary["reason"] for r in rows)


def test_a_full_disk_ends_the_run_saying_which_file_and_how_far(tmp_path):
    sc = busy(tmp_path)

    def fill_disk(plugin):  # from here on trips.csv writes to a device that is always full
        ledger = plugin.ledger
        ledger._trips_fh = open("/dev/full", "w", newline="")  # noqa: SIM115
        ledger._trips = csv.DictWriter(ledger._trips_fh, list(records(sc)[0]))

    with pytest.raises(OutputError) as err:
        run(sc, on_step=at(300, fill_disk))
    written = len(records(sc))
    assert f"could not write trips.csv after {written} rows" in str(err.value)
    assert "No space left on device" in str(err.value) and err.value.file.endswith("trips.csv")
    summary = json.loads((sc.output / "summary.json").read_text())
    assert summary["outcome"] == "error" and "trips.csv" in summary["output_error"]
    kept = err.value.result.records  # every traveller's record, in memory
    assert len(kept) == summary["travellers"] == summary["spawned"] > written
    assert not multiprocessing.active_children()


def test_a_file_made_unwritable_mid_run_ends_the_run_with_its_name(tmp_path):
    sc = busy(tmp_path)

    def read_only(plugin):  # root may write anywhere: a handle opened for reading may not
        plugin.ledger._series_fh = open(sc.output / "hub_series.csv")  # noqa: SIM115
        plugin.ledger._series = csv.writer(plugin.ledger._series_fh)

    with pytest.raises(OutputError, match=r"could not write hub_series\.csv after"):
        run(sc, on_step=at(299, read_only))
    summary, _ = closed_ledger(sc, "error")
    assert "hub_series.csv" in summary["output_error"]


def test_a_new_run_replaces_the_old_ledger_before_it_starts(tmp_path):
    sc = busy(tmp_path)
    run(scenario(tmp_path))  # an old, completed ledger in the same folder
    assert json.loads((sc.output / "summary.json").read_text())["outcome"] == "completed"
    seen = {}

    def look(plugin):  # what a SIGKILL at this moment would leave behind
        seen["summary"] = json.loads((sc.output / "summary.json").read_text())
        seen["rows"] = len(records(sc))

    run(sc, on_step=at(100, look))
    assert seen["summary"] == {"outcome": "running"}
    assert seen["rows"] < 10  # only this run's rows


def test_the_command_line_exits_143_on_sigterm_with_the_ledger_closed(tmp_path):
    sc = busy(tmp_path)
    # the command line as installed, each step slowed a little so the signal finds it running
    slow = tmp_path / "slow_cli.py"
    slow.write_text("import sys, time\n"
                    "from ehubsim.cli import main\n"
                    "from ehubsim.loop import EhubPlugin\n"
                    "step = EhubPlugin.step\n"
                    "EhubPlugin.step = lambda self, t=0: (time.sleep(0.01), step(self, t))[1]\n"
                    "raise SystemExit(main(sys.argv[1:]))\n")
    proc = subprocess.Popen([sys.executable, str(slow), "run", str(sc.path), "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if (sc.output / "trips.csv").is_file() and len(records(sc)) >= 20:
            break
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 143, err
    assert "Traceback" not in err and "run interrupted by SIGTERM" in err
    summary = json.loads((sc.output / "summary.json").read_text())
    assert summary["outcome"] == "interrupted"
    assert len(records(sc)) == summary["travellers"] == summary["spawned"]
    assert "interrupted" in out


FULL_AND_EMPTY = [("r1", 1, "x00", "x30", 55, 120), ("r2", 2, "x00", "x30", 56, 120),
                  ("r3", 3, "x00", "x30", 57, 120)]


@pytest.mark.parametrize("algorithm", ["exact", "milp", "milp-reduced", "paper-on-foot"])
def test_every_router_runs_the_closed_loop_through_a_full_dock_and_a_stock_out(tmp_path,
                                                                               algorithm):
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B, HUB_C], trips=FULL_AND_EMPTY,
                  profiles=[BIKES_ONLY], router={"algorithm": algorithm})

    def checked(plugin, conn):
        plugin.check_invariants()

    res = run(sc, on_step=checked)
    s = res.summary
    assert s.outcome == "completed" and s.completed == 3
    assert s.full_dock_events == 1 and s.stockouts == 1
    # r3 walks to A, finds it empty, and walks on from there
    assert {r.traveller: r.realised_modes for r in res.records}["r3"] == ("walk", "walk")


def test_a_default_scenario_run_is_a_subprocess_that_prints_its_outcome(tmp_path):
    doc = yaml.safe_load((SCEN / "grid.yaml").read_text())
    assert doc["sumo"]["config"]  # the shipped grid scenario itself runs from the CLI
    done = subprocess.run([sys.executable, "-m", "ehubsim.cli", "run",
                           str(scenario(tmp_path).path), "--no-progress"],
                          capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert "(run completed): 4 travellers, 4 completed" in done.stdout


def test_a_decision_point_the_plugin_misses_ends_in_one_failed_record(tmp_path, monkeypatch):
    """A wait at a hub lasts WAIT_S (SUMO scans every pending wait end on each removeStage, so
    waits are kept short): should the plugin never look (here its looks at r1 walking to its
    pickup are dropped), r1 leaves SUMO when the wait runs out and its one record says so."""
    from ehubsim.loop import EhubPlugin, Phase
    from ehubsim.sumo_bridge import WAIT_S

    from .helpers import TWO_RIDERS

    later = EhubPlugin._later

    def forgetful(self, tr, when):
        if not (tr.spec.id == "r1" and tr.phase is Phase.TO_PICKUP):
            later(self, tr, when)

    monkeypatch.setattr(EhubPlugin, "_later", forgetful)
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B], trips=TWO_RIDERS[:1], profiles=[BIKES_ONLY])
    summary = run(sc, on_step=lambda plugin, conn: plugin.check_invariants()).summary
    (row,) = records(sc)
    assert row["status"] == "failed" and row["reason"] == "left SUMO while walking to a pickup hub"
    assert WAIT_S <= float(row["end_s"]) <= WAIT_S + 30  # a 5 m walk, then the wait runs out
    assert summary.pickups == 0 and summary.outcome == "completed"


def test_a_table_prefetch_that_fails_changes_nothing_in_the_ledger(tmp_path, monkeypatch):
    """The prefetch thread only grows tables ahead: when a job fails, the tables grow in the
    loop, the same ones, so the ledger is the same byte for byte."""
    from ehubsim.routing import tables as prefetch  # the prefetch thread lives with them

    router = {"algorithm": "exact", "speed_interval_s": 20}
    calm = busy(tmp_path / "calm", router=router)
    run(calm)
    jobs, real = [], prefetch._Prefetcher._grow

    def failing(self, job):  # the exact router does not wait for it: how many run varies
        jobs.append(len(jobs))
        if len(jobs) in (1, 2):
            raise MemoryError("the prefetch ran out of memory")
        return real(self, job)

    monkeypatch.setattr(prefetch._Prefetcher, "_grow", failing)
    sc = busy(tmp_path / "failed", router=router)
    summary = run(sc).summary
    assert len(jobs) >= 2 and summary.outcome == "completed"
    for name in ("trips.csv", "hub_series.csv"):
        assert (sc.output / name).read_bytes() == (calm.output / name).read_bytes(), name
    assert not multiprocessing.active_children()

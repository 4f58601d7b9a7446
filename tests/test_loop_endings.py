"""How a run ends: early, SUMO dying, a fatal SUMO error, and the GUI run; every open traveller
still gets its one record."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import libsumo
import pytest
import traci

from ehubsim.errors import SimulationError
from ehubsim.runner import run

from .helpers import (
    SCEN,
    checked,
    expected_ids,
    ledger,
    scenario,
)


def test_the_run_ending_early_fails_every_open_traveller(tmp_path):
    sc = scenario(tmp_path, sumo={"config": str(SCEN / "grid.sumocfg"), "end_s": 60})
    summary = run(sc, on_step=checked).summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc)
    assert summary.failed == 4
    assert {r["reason"] for r in rows.values()} == {"simulation ended before arrival"}


def test_sumo_dying_mid_run_closes_the_ledger(tmp_path):
    sc = scenario(tmp_path)

    def kill_sumo(plugin, conn):
        if conn.simulation.getTime() == 100:  # the SUMO process dies under traci
            wrapper = conn.getConnection()._process  # eclipse-sumo's `sumo` wraps the binary
            subprocess.run(["pkill", "-9", "-P", str(wrapper.pid)], check=False)
            wrapper.kill()

    with pytest.raises(SimulationError) as err:
        run(sc, conn=traci, on_step=kill_sumo)
    summary = err.value.result.summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc)  # every traveller that entered has its record
    failed = [r for r in rows.values() if r["status"] == "failed"]
    assert len(failed) == summary.failed == 4
    assert all(r["reason"].startswith("run interrupted: SUMO stopped") for r in failed)
    on_disk = json.loads((sc.output / "summary.json").read_text())
    assert on_disk["outcome"] == "error" and on_disk["failed"] == 4


def test_a_fatal_sumo_error_in_libsumo_ends_the_run_and_closes_the_ledger(tmp_path):
    """libsumo reports a bad walk only at the next step, and would go on stepping after it."""
    class FailingLibsumo:
        __name__ = "libsumo"  # the bridge tells libsumo from traci by the module's name

        def __getattr__(self, name):
            return getattr(libsumo, name)

        def simulationStep(self, *args):
            if libsumo.simulation.getTime() >= 100:
                raise libsumo.TraCIException("Person 'x' has no sidewalk on edge 'e'")
            libsumo.simulationStep(*args)

    sc = scenario(tmp_path)
    with pytest.raises(SimulationError) as err:
        run(sc, conn=FailingLibsumo(), on_step=checked)
    summary = err.value.result.summary
    rows = ledger(sc)
    assert set(rows) == expected_ids(sc) and summary.failed == 4
    assert all(r["reason"] == "run interrupted: SUMO stopped: Person 'x' has no sidewalk on "
               "edge 'e'" for r in rows.values())
    assert summary.steps == 100 and (sc.output / "summary.json").is_file()


def test_gui_runs_start_sumo_gui_playing_with_hubs_labelled(tmp_path, monkeypatch):
    """sumo-gui answers TraCI only once playing; the view settings label the hub POIs."""
    from ehubsim.sumo_bridge import GUI_SETTINGS

    class Started(Exception):
        pass

    class Conn:
        def start(self, cmd):
            self.cmd = cmd
            raise Started

        def close(self):
            pass

    conn = Conn()
    monkeypatch.setenv("DISPLAY", ":99")  # the command is all this test looks at
    with pytest.raises(Started):
        run(scenario(tmp_path), gui=True, conn=conn)
    assert Path(conn.cmd[0]).name == "sumo-gui" and "--start" in conn.cmd
    settings = conn.cmd[conn.cmd.index("--gui-settings-file") + 1]
    assert settings == str(GUI_SETTINGS) and 'poiType_show="1"' in GUI_SETTINGS.read_text()

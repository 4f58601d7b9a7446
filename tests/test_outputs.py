"""Outputs never damage inputs: every command refuses an output that is (or would replace) one
of its inputs, writes atomically, locks the folders it runs in, escapes what its pages embed,
and leaves no process behind when it is killed."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from ehubsim.cli import main
from ehubsim.outputs import FolderLock, OutputBusy, atomic, write_together

from .conftest import ROOT
from .helpers import DATA, NET, grid_scenario

FEED = DATA / "gbfs" / "v3.0"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def grid_inputs(tmp: Path) -> dict[str, Path]:
    """The grid's inputs copied into ``tmp``: net, layout, O-D."""
    return {"net": Path(shutil.copy(NET, tmp / "grid.net.xml")),
            "hubs": Path(shutil.copy(DATA / "grid_hubs.yaml", tmp / "hubs.yaml")),
            "od": Path(shutil.copy(DATA / "grid_od.csv", tmp / "od.csv"))}




# ------------------------------------------------------------------ outputs onto inputs
def _cases(tmp: Path):
    """(command line, the input it would have damaged) for every command."""
    g = grid_inputs(tmp)
    feed = Path(shutil.copytree(FEED, tmp / "feed"))
    values = tmp / "values.csv"
    values.write_text("hub,value\n")
    edges = tmp / "edges.csv"
    edges.write_text("u,v\n")
    return {
        "sites -o the net": (["sites", str(g["net"]), "-o", str(g["net"])], g["net"]),
        "sites --geojson the net": (["sites", str(g["net"]), "--geojson", str(g["net"])],
                                    g["net"]),
        "place -o od.yaml writes od.csv": (
            ["place", str(g["net"]), "--candidates", str(g["hubs"]), "--od", str(g["od"]),
             "--k", "1", "-o", str(tmp / "od.yaml")], g["od"]),
        "place --value --map onto the values": (
            ["place", str(g["net"]), "--value", str(g["hubs"]), "--od", str(g["od"]),
             "-o", str(values), "--map", str(values)], values),
        "gbfs-import into the feed": (
            ["gbfs-import", str(feed / "gbfs.json"), "--net", str(g["net"]), "-o",
             str(feed / "station_information.json")], feed / "station_information.json"),
        "gbfs-import onto the net": (
            ["gbfs-import", str(feed), "--net", str(g["net"]), "-o", str(g["net"])], g["net"]),
        "route --out the layout": (
            ["route", str(g["net"]), "--hubs", str(g["hubs"]), "--od", str(g["od"]), "--out",
             str(g["hubs"])], g["hubs"]),
        "od sample -o the net": (["od", "sample", str(g["net"]), "-n", "4", "-o",
                                  str(g["net"])], g["net"]),
        "build-net onto its edge list": (["build-net", str(edges), str(edges)], edges),
        "a link to an input": (["place", str(g["net"]), "--value", str(g["hubs"]), "--od",
                                str(g["od"]), "-o", str(tmp / "link.csv")], g["od"]),
    }


@pytest.mark.parametrize("case", ["sites -o the net", "sites --geojson the net",
                                  "place -o od.yaml writes od.csv",
                                  "place --value --map onto the values",
                                  "gbfs-import into the feed", "gbfs-import onto the net",
                                  "route --out the layout", "od sample -o the net",
                                  "build-net onto its edge list", "a link to an input"])
def test_an_output_onto_an_input_is_refused_and_the_input_kept(tmp_path, capsys, case):
    (tmp_path / "link.csv").symlink_to(tmp_path / "od.csv")
    argv, victim = _cases(tmp_path)[case]
    before = snapshot(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert str(victim.resolve()) in err or str(victim) in err, err
    assert snapshot(tmp_path) == before  # nothing written, nothing removed


def test_a_run_refuses_an_output_folder_that_holds_an_input_among_its_files(tmp_path, capsys):
    sc = grid_scenario(tmp_path, output=".")
    shutil.move(tmp_path / "grid_trips.csv", tmp_path / "trips.csv")  # a ledger's name
    doc = yaml.safe_load(sc.read_text())
    doc["demand"]["trips"] = "trips.csv"
    sc.write_text(yaml.safe_dump(doc))
    before = snapshot(tmp_path)
    assert main(["run", str(sc), "--no-progress"]) == 2
    assert "trips.csv" in capsys.readouterr().err
    assert snapshot(tmp_path) == before


def test_fleet_refuses_an_output_folder_that_holds_its_layout(tmp_path, capsys):
    sc = grid_scenario(tmp_path)
    (tmp_path / "fl").mkdir()
    shutil.move(tmp_path / "grid_hubs.yaml", tmp_path / "fl" / "sized.yaml")
    doc = yaml.safe_load(sc.read_text())
    doc["hubs"] = "fl/sized.yaml"
    sc.write_text(yaml.safe_dump(doc))
    before = snapshot(tmp_path)
    assert main(["fleet", str(sc), "-o", str(tmp_path / "fl")]) == 2
    assert "sized.yaml" in capsys.readouterr().err
    assert snapshot(tmp_path) == before


def test_a_run_writes_its_feed_beside_a_layout_kept_in_the_feed_folder(tmp_path):
    """The feed's folder is not deleted: a file the run did not write stays."""
    keep = tmp_path / "out" / "gbfs" / "mine.yaml"
    keep.parent.mkdir(parents=True)
    keep.write_text("kept: true\n")
    sc = grid_scenario(tmp_path, policies={"gbfs_interval_s": 300})
    assert main(["run", str(sc), "--no-progress"]) == 0
    assert keep.read_text() == "kept: true\n"
    assert json.loads((keep.parent / "station_status.json").read_text())["version"] == "3.0"
    lines = (keep.parent / "history" / "station_status.jsonl").read_text().splitlines()
    assert main(["run", str(sc), "--no-progress"]) == 0  # the history is this run's alone
    again = (keep.parent / "history" / "station_status.jsonl").read_text().splitlines()
    assert len(again) == len(lines)


# ------------------------------------------------------------------------- atomic writes
def test_a_failed_write_leaves_the_old_file_whole_and_no_temporary(tmp_path):
    path = tmp_path / "chosen.yaml"
    path.write_text("old\n")
    with pytest.raises(RuntimeError), atomic(path) as fh:
        fh.write("half of the new")
        raise RuntimeError("killed")
    assert path.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["chosen.yaml"]


def test_files_that_belong_together_are_replaced_together_or_not_at_all(tmp_path):
    a, b = tmp_path / "chosen.yaml", tmp_path / "chosen.csv"
    a.write_text("old a\n")
    b.write_text("old b\n")

    def fail(tmp):
        tmp.write_text("new b, half")
        raise OSError(28, "No space left on device")

    with pytest.raises(OSError):
        write_together({a: lambda tmp: tmp.write_text("new a\n"), b: fail})
    assert (a.read_text(), b.read_text()) == ("old a\n", "old b\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chosen.csv", "chosen.yaml"]
    write_together({a: lambda tmp: tmp.write_text("new a\n"),
                    b: lambda tmp: tmp.write_text("new b\n")})
    assert (a.read_text(), b.read_text()) == ("new a\n", "new b\n")


def test_a_gbfs_import_that_fails_leaves_the_previous_layout(tmp_path, capsys):
    feed = Path(shutil.copytree(FEED, tmp_path / "feed"))
    (feed / "station_status.json").write_text("{ not json")
    out = tmp_path / "layout.yaml"
    out.write_text("hubs: []  # the previous import\n")
    assert main(["gbfs-import", str(feed), "--net", str(NET), "-o", str(out)]) == 2
    assert out.read_text() == "hubs: []  # the previous import\n"


def test_sigterm_during_place_leaves_the_previous_pair_whole(tmp_path):
    g = grid_inputs(tmp_path)
    out = tmp_path / "chosen.yaml"
    argv = [sys.executable, "-m", "ehubsim.cli", "place", str(g["net"]), "--candidates",
            str(g["hubs"]), "--od", str(g["od"]), "--k", "1", "-o", str(out)]
    assert subprocess.run(argv, capture_output=True, check=False).returncode == 0
    before = (out.read_bytes(), out.with_suffix(".csv").read_bytes())
    proc = subprocess.Popen([*argv[:-1], str(out)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    time.sleep(1.5)  # mid-way: the net and tables are loading
    proc.send_signal(signal.SIGTERM)
    proc.wait(30)
    assert (out.read_bytes(), out.with_suffix(".csv").read_bytes()) == before
    assert not list(tmp_path.glob(".chosen*"))


# ------------------------------------------------------------------------------- locks
def test_a_second_holder_of_a_folder_is_told_who_holds_it(tmp_path):
    with FolderLock(tmp_path / "out", "ehubsim run"), \
            pytest.raises(OutputBusy, match=rf"ehubsim run \(pid {os.getpid()}"):
        FolderLock(tmp_path / "out", "ehubsim study").acquire()
    FolderLock(tmp_path / "out", "ehubsim study").acquire().release()  # free again


def test_the_kernel_frees_the_lock_of_a_killed_command(tmp_path):
    code = ("import sys, time; from ehubsim.outputs import FolderLock; "
            f"FolderLock({str(tmp_path / 'out')!r}, 'ehubsim run').acquire(); "
            "print('held', flush=True); time.sleep(60)")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "held"
    with pytest.raises(OutputBusy, match=f"pid {proc.pid}"):
        FolderLock(tmp_path / "out", "ehubsim run").acquire()
    proc.kill()
    proc.wait()
    FolderLock(tmp_path / "out", "ehubsim run").acquire().release()


def test_two_runs_into_one_folder_the_second_refused_and_the_first_ledger_kept(tmp_path,
                                                                               capsys):
    sc = grid_scenario(tmp_path)
    argv = [sys.executable, "-m", "ehubsim.cli", "run", str(sc), "--no-progress"]
    first = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lock = tmp_path / "out" / ".ehubsim.lock"
    for _ in range(600):  # until the first run holds the folder
        if lock.exists() and lock.read_text().strip():
            break
        time.sleep(0.05)
    assert main(["run", str(sc), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert f"in use by ehubsim run (pid {first.pid}" in err
    first.communicate(timeout=300)
    assert first.returncode == 0
    rows = (tmp_path / "out" / "trips.csv").read_text().splitlines()
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert len(rows) - 1 == summary["travellers"] > 0  # the first run's ledger, whole


# ------------------------------------------------------------------------ page escaping
EVIL_ID = "</script><script>document.title='pwned'</script>"
EVIL_NAME = "<img src=x onerror=\"document.title='pwned'\">"


def _evil_run(folder: Path) -> None:
    """A run's tables with hub ids and names an attacker chose (as a GBFS feed may)."""
    folder.mkdir(parents=True)
    hubs = [(EVIL_ID, EVIL_NAME, -6.26, 53.35), ("h2\u2028x", "<b>bold</b>", -6.25, 53.34)]
    with (folder / "hubs.csv").open("w", newline="") as fh:
        import csv

        w = csv.writer(fh)
        w.writerow(["hub", "name", "edge", "pos_m", "x", "y", "lon", "lat"])
        for hid, name, lon, lat in hubs:
            w.writerow([hid, name, "e", 1, 0, 0, lon, lat])
        fh.flush()
    with (folder / "hub_series.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["time_s", "hub", "mode", "stock", "held", "dock_holds", "docks",
                    "mean_soc", "pickups", "dropoffs", "stockouts", "full_docks"])
        for t in (0, 60):
            for hid, *_ in hubs:
                w.writerow([t, hid, "<i>ebike</i>", 2, 0, 0, 4, 0.9, 1, 0, 0, 0])
    legs = json.dumps([{"mode": "ebike", "start_s": 0.0, "end_s": 60.0, "from_hub": EVIL_ID,
                        "to_hub": "h2\u2028x"}])
    plan = json.dumps([{"mode": "ebike", "time_s": 55.0}])
    with (folder / "trips.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["traveller", "status", "planned_travel_time_s", "realised_travel_time_s",
                    "realised_modes", "replans", "planned_legs", "realised_legs"])
        w.writerow(["t0", "completed", 55, 60, "ebike", 0, plan, legs])


def test_embedded_json_cannot_end_the_script_block():
    from ehubsim.report import script_json

    text = script_json({"id": EVIL_ID, "u": "\u2028\u2029", "amp": "&"})
    assert "<" not in text and ">" not in text and "&" not in text
    assert "\u2028" not in text and "\u2029" not in text
    assert json.loads(text) == {"id": EVIL_ID, "u": "\u2028\u2029", "amp": "&"}


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (apt-get "
                    "install chromium; .ci/run installs it)")
def test_hostile_ids_and_names_show_as_text_in_headless_chromium(tmp_path):
    from .helpers import render

    _evil_run(tmp_path / "run")
    assert main(["report", str(tmp_path / "run")]) == 0
    page = tmp_path / "run" / "report" / "map.html"
    done = render(page, tmp_path / "profile")
    dom = done.stdout
    assert "<title>ehubsim: 2 hubs</title>" in dom  # the page's script ran to its end
    assert "pwned" not in re.sub(r"<script>.*?</script>", "", dom, flags=re.S)
    assert 'src="x"' not in dom and "onerror=" not in re.sub(r"<script>.*?</script>", "",
                                                              dom, flags=re.S)
    errors = [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln]
    assert not errors, errors[:3]
    data = json.loads(re.search(r"const DATA = (.*);\n", page.read_text()).group(1))
    popups = " ".join(h["popup"] for h in data["hubs"])
    assert "&lt;img src=x" in popups and "&lt;i&gt;ebike&lt;/i&gt;" in popups


def test_place_value_map_escapes_hub_names_and_ids(tmp_path):
    """Ids and names from a third-party feed go into the popups as text."""
    layout = yaml.safe_load((ROOT / "hub_layouts" / "dublin_bikes_010.yaml").read_text())
    layout["hubs"] = layout["hubs"][:3]
    layout["hubs"][0]["name"] = EVIL_NAME
    layout["hubs"][1]["id"] = "<svg onload=alert(1)>"
    (tmp_path / "hubs.yaml").write_text(yaml.safe_dump(layout))
    od = (ROOT / "sumo_scenarios" / "dublin_cc" / "od_pairs.csv").read_text().splitlines()
    (tmp_path / "od.csv").write_text("\n".join(od[:6]) + "\n")
    assert main(["place", str(ROOT / "sumo_scenarios" / "dublin_cc" / "dcc.net.xml.gz"),
                 "--value", str(tmp_path / "hubs.yaml"), "--od", str(tmp_path / "od.csv"),
                 "-o", str(tmp_path / "values.csv"), "--map", str(tmp_path / "v.html")]) == 0
    page = (tmp_path / "v.html").read_text()
    data = json.loads(re.search(r"const DATA = (.*);\n", page).group(1))
    popups = " ".join(h["popup"] for h in data["hubs"])
    assert "&lt;img src=x" in popups and "&lt;svg onload" in popups
    assert "<img" not in popups and "<svg" not in popups
    ours = page.split("const DATA")[1]  # after the inlined Leaflet
    assert "<svg" not in ours and "<img" not in ours


# --------------------------------------------------------------------- no orphan process
def _forks(pid: int) -> list[int]:
    """The children of ``pid`` that are forks of it (same command line: the table worker),
    not the programs it runs (sumo)."""
    import psutil

    try:
        parent = psutil.Process(pid)
        return [c.pid for c in parent.children(recursive=True)
                if c.cmdline() == parent.cmdline()]
    except psutil.Error:
        return []


def _gone(pids, seconds=5.0) -> bool:
    import psutil

    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if not any(psutil.pid_exists(p) and psutil.Process(p).status() != "zombie"
                   for p in pids):
            return True
        time.sleep(0.1)
    return False


def test_a_run_forks_nothing_and_a_killed_run_leaves_no_process(tmp_path):
    """The tables grow ahead in a thread: a run has no child process of its own to leave
    behind, however it dies (a forked worker used to stay, blocked reading its pipe)."""
    import psutil

    sc = grid_scenario(tmp_path, router={"speed_interval_s": 30})
    proc = subprocess.Popen([sys.executable, "-m", "ehubsim.cli", "run", str(sc),
                             "--no-progress"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    seen: set[int] = set()
    for _ in range(150):  # three seconds of the run: its speed readings grow tables ahead
        if proc.poll() is not None:
            break
        seen.update(_forks(proc.pid))
        time.sleep(0.02)
    assert not seen, f"the run forked {seen}"
    kids = [c.pid for c in psutil.Process(proc.pid).children(recursive=True)] \
        if proc.poll() is None else []
    proc.kill()
    proc.wait()
    assert _gone(kids), f"left behind: {kids}"

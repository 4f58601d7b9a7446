"""Running a study: every cell x seed once, on Dask distributed (a LocalCluster of one worker
process per core with one thread each by default, or any scheduler by address), or serially
in this process. Each result is written under ``<output>/cells/<key>.json`` as it arrives, keyed
by a hash of its resolved inputs, so a re-run skips what is done and a killed study loses
nothing finished; a cell that fails is recorded with its error and the others go on."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import EhubsimError, StudyError
from .evaluate import evaluate_closed, evaluate_static
from .spec import Study, cell_key, check_scheduler

if TYPE_CHECKING:
    from ..scenario import Scenario

MARKER = "study.json"  #: in a study's output folder: which study it belongs to
#: what a study writes in its output folder (besides its plots, *.png)
TABLES = ("results.csv", "results.parquet", "timings.csv", "hubs.csv", "summary.csv",
          "report.md")

log = logging.getLogger(__name__)


@dataclass
class StudyRun:
    """What a study run left: every record of the study (done now or before), how many ran
    now, and the report's files."""

    study: Study
    records: list[dict]
    ran: int
    skipped: int
    files: list[Path]

    @property
    def failed(self) -> list[dict]:
        return [r for r in self.records if r["status"] != "ok"]


def run_cell(kind: str, base: dict, levels: dict, seed: int, run_dir: str) -> dict:
    """Evaluate one cell for one seed (in a Dask worker, or here); never raises."""
    t0 = time.perf_counter()
    try:
        if kind == "static":
            metrics, timings, hubs = evaluate_static(base, levels, seed)
        else:
            metrics, timings, hubs = evaluate_closed(base, levels, seed, Path(run_dir))
        status, error = "ok", ""
    except Exception as exc:  # recorded with the cell; the study goes on
        metrics, timings, hubs = {}, {}, []
        status = "failed"
        error = str(exc) if isinstance(exc, EhubsimError) else \
            f"{type(exc).__name__}: {exc} | {traceback.format_exc(limit=3).splitlines()[-3]}"
    timings["cell_s"] = round(time.perf_counter() - t0, 3)
    return {"status": status, "error": error, "metrics": metrics, "timings": timings,
            "hubs": hubs, "pid": os.getpid()}


def _tasks(study: Study):
    for ci, cell in enumerate(study.cells):
        for seed in study.seeds:
            yield ci, cell, seed, cell_key(study, cell, seed)


def validate(study: Study) -> None:
    """Every input's contents, checked before any worker starts (each error names its file,
    field and value): the base (net, O-D, profile; or the scenario with all it names), every
    layout against the net, every profile, every speed snapshot's SUMO configuration."""
    from ..hubs import load_layout
    from ..preferences import load_profile
    from ..scenario import load_scenario
    from .evaluate import network

    scenario: Scenario | None = None
    if study.kind == "static":
        from ..demand import read_od

        net = network(study.base["net"])
        read_od(study.base["od"], net)
        if study.base.get("profile"):
            load_profile(study.base["profile"])
    else:
        from ..runner import prepare

        scenario = load_scenario(study.base["scenario"])
        net = prepare(scenario).network
    layouts = sorted({str(c.levels["layout"]) for c in study.cells if "layout" in c.levels})
    for layout in layouts:
        load_layout(layout, net)
    for n, cell in enumerate(study.cells):
        if cell.levels.get("profile"):
            load_profile(cell.levels["profile"])
        speeds = cell.levels.get("speeds")
        if isinstance(speeds, dict):
            from ..scenario import _read_sumocfg

            _read_sumocfg(Path(speeds["sumocfg"]), study.path)
        if "demand_scale" in cell.levels and scenario is not None \
                and scenario.trips is not None:
            raise StudyError("demand_scale needs a scenario with rates, not a trips file",
                             file=study.path, field=f"cells[{n}].demand_scale"
                             if cell.label else "factors.demand_scale",
                             value=str(scenario.trips))


def _claim(study: Study, fresh: bool) -> None:
    """Make the output folder this study's: refuse one that holds another study's results
    (unless ``fresh``: then the other study's cells, runs and tables are removed, nothing
    else), or an input of this study among the files it writes."""
    import shutil

    from ..outputs import Outputs, write_text

    out = study.output
    marker = out / MARKER
    mine = {"study": str(study.path), "name": study.name, "kind": study.kind}
    owner = None
    if marker.is_file():
        try:
            owner = json.loads(marker.read_text())
        except (OSError, ValueError):
            owner = {"study": "(unreadable study.json)"}
    elif (out / "cells").is_dir():
        owner = {"study": "(a study of an earlier ehubsim, without study.json)"}
    plan = Outputs()
    plan.input(study.path, "study file")
    plan.inputs_from((v for v in study.base.values() if isinstance(v, Path)), "study input")
    for cell in study.cells:
        for k in ("layout", "profile"):
            if cell.levels.get(k):
                plan.input(cell.levels[k], "study input")
        if isinstance(cell.levels.get("speeds"), dict):
            plan.input(cell.levels["speeds"]["sumocfg"], "study input")
    if study.kind == "closed-loop":
        from ..scenario import load_scenario

        plan.inputs_from(load_scenario(study.base["scenario"]).inputs(), "scenario's input")
    for name in (*TABLES, MARKER):
        plan.file(out / name, "output")
    for name in ("cells", "runs"):
        plan.tree(out / name, "output")
    for inp, _ in plan.inputs:
        if inp.parent == out and inp.suffix == ".png":
            plan.file(inp, "output (a plot)")
    try:
        plan.check()
    except EhubsimError as exc:
        raise StudyError(str(exc).split(" (field")[0], file=study.path, field="output",
                         value=str(out)) from None
    if owner is not None and owner.get("study") != mine["study"]:
        if not fresh:
            raise StudyError(f"the output folder holds the results of another study, "
                             f"{owner.get('study')}; give another output, or --fresh to "
                             "start afresh", file=study.path, field="output", value=str(out))
        for name in ("cells", "runs"):
            if (out / name).is_dir():
                shutil.rmtree(out / name)
        for name in (*TABLES, MARKER):
            (out / name).unlink(missing_ok=True)
        for png in [*out.glob("*_vs_*.png"), out / "mode_combinations.png"]:
            png.unlink(missing_ok=True)  # the plots a study writes, no other picture
    if owner is None or fresh or not marker.is_file():
        write_text(marker, json.dumps(mine, indent=1) + "\n")


def _done(cells_dir: Path, key: str) -> dict | None:
    """The cell result saved under ``key``, or None if missing or damaged."""
    f = cells_dir / f"{key}.json"
    if not f.is_file():
        return None
    try:
        record = json.loads(f.read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) and record.get("key") == key else None


def run_study(study: Study, *, scheduler: str | None = None, workers: int | None = None,
              serial: bool = False, progress: bool = False, fresh: bool = False) -> StudyRun:
    """Check every input, then run what is not done yet (under an exclusive lock on the
    output folder), then write the report (see :mod:`.report`)."""
    from .._extras import need
    from ..outputs import FolderLock

    need("studies", "a study")  # its results as parquet, its cells on Dask
    need("plots", "a study's report")
    scheduler = check_scheduler(scheduler)
    validate(study)
    with FolderLock(study.output, "ehubsim study", field="output", file=study.path,
                    error=StudyError):
        _claim(study, fresh)
        return _run_study(study, scheduler, workers, serial, progress)


def _run_study(study, scheduler, workers, serial, progress) -> StudyRun:
    from .report import write_report

    cells_dir = study.output / "cells"
    cells_dir.mkdir(parents=True, exist_ok=True)
    tasks = list(_tasks(study))
    done = {t[3]: _done(cells_dir, t[3]) for t in tasks}
    damaged = [key for key, r in done.items() if r is None and (cells_dir / f"{key}.json")
               .exists()]
    if damaged:
        log.warning("%d damaged cell results are computed again (%s)", len(damaged),
                    ", ".join(f"cells/{k}.json" for k in damaged[:3])
                    + (" ..." if len(damaged) > 3 else ""))
    todo = [t for t in tasks if done[t[3]] is None]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(tasks), initial=len(tasks) - len(todo), unit="cell",
                   desc=study.name, leave=False)

    def save(task, result):
        from ..outputs import write_text

        ci, cell, seed, key = task
        record = {"key": key, "cell": cell.label, "cell_index": ci, "seed": seed,
                  "levels": {f: cell.level_text(f) for f in study.factors}, **result}
        write_text(cells_dir / f"{key}.json", json.dumps(record, indent=1, default=str))
        done[key] = record
        if bar is not None:
            bar.update(1)

    base = {k: (str(v) if isinstance(v, Path) else v) for k, v in study.base.items()}
    base = {k: (Path(v) if k in ("net", "od", "profile", "scenario") and v else v)
            for k, v in base.items()}
    try:
        if serial or not todo:
            for task in todo:
                _, cell, seed, key = task
                save(task, run_cell(study.kind, base, dict(cell.levels), seed,
                                    str(study.output / "runs" / key)))
        else:
            _run_dask(study, base, todo, save, scheduler, workers)
    finally:
        if bar is not None:
            bar.close()
    records = [r for _, _, _, key in tasks if (r := done[key]) is not None]
    files = write_report(study, records)
    return StudyRun(study, records, len(todo), len(tasks) - len(todo), files)


def _run_dask(study, base, todo, save, scheduler, workers) -> None:
    # Dask's messages only with -v, in the workers too: a worker whose heartbeat meets the
    # scheduler already gone after a Ctrl-C logs an ERROR with its traceback (a cell that fails
    # comes back as a failed cell with its error, not as a log line)
    quiet = logging.CRITICAL if not logging.getLogger("ehubsim").isEnabledFor(logging.INFO) \
        else False
    import distributed  # noqa: F401  (its loggers exist from here on)

    dask_log = logging.getLogger("distributed")
    level = dask_log.level
    if quiet:  # for the study's time only: the level is given back at the end
        dask_log.setLevel(quiet)
    try:
        _on_cluster(study, base, todo, save, scheduler, workers, quiet)
    finally:
        dask_log.setLevel(level)


def _on_cluster(study, base, todo, save, scheduler, workers, quiet) -> None:
    from dask.distributed import Client, LocalCluster, as_completed


    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        n = workers or os.cpu_count() or 1
        # no dashboard; the scheduler's own HTTP routes (health, metrics) on a free port,
        # not 8787, so that a second study does not warn that the port is taken
        with _workers_ignore_sigint():
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=quiet,
                                   scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
        client = Client(cluster)
    interrupted = False
    try:
        futures = {}
        for task in todo:
            _, cell, seed, key = task
            fut = client.submit(run_cell, study.kind, base, dict(cell.levels), seed,
                                str(study.output / "runs" / key), key=f"ehubsim-{key}",
                                pure=False)
            futures[fut] = task
        for fut in as_completed(futures):
            task = futures[fut]
            try:
                result = fut.result()
            except Exception as exc:  # the worker died running it
                result = {"status": "failed", "error": f"worker failed: {exc}",
                          "metrics": {}, "timings": {}, "hubs": []}
            save(task, result)
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        if interrupted:  # Ctrl-C: the command says so in one line; the shutdown says nothing
            logging.getLogger("distributed").setLevel(logging.CRITICAL)
        client.close()
        if cluster is not None:
            cluster.close()


@contextlib.contextmanager
def _workers_ignore_sigint():
    """Worker processes started in this block inherit SIGINT ignored (Python keeps a
    disposition it inherits as ignored), so a Ctrl-C reaches only this process, which stops
    the cluster: no worker dies mid-cell printing its traceback."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)

"""Running a study: every cell x seed once, on Dask distributed (a LocalCluster of one worker
process per core with one thread each by default, or any scheduler by address), or serially
in this process. Each result is written under ``<output>/cells/<key>.json`` as it arrives, keyed
by a hash of its resolved inputs, so a re-run skips what is done and a killed study loses
nothing finished; a cell that fails is recorded with its error and the others go on."""

from __future__ import annotations

import json
import logging
import os
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from ..errors import EhubsimError
from .evaluate import evaluate_closed, evaluate_static
from .spec import Study, cell_key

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


def run_study(study: Study, *, scheduler: str | None = None, workers: int | None = None,
              serial: bool = False, progress: bool = False) -> StudyRun:
    """Run what is not done yet, then write the report (see :mod:`.report`)."""
    from .report import write_report

    cells_dir = study.output / "cells"
    cells_dir.mkdir(parents=True, exist_ok=True)
    tasks = list(_tasks(study))
    todo = [t for t in tasks if not (cells_dir / f"{t[3]}.json").is_file()]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(tasks), initial=len(tasks) - len(todo), unit="cell",
                   desc=study.name, leave=False)

    def save(task, result):
        ci, cell, seed, key = task
        record = {"key": key, "cell": cell.label, "cell_index": ci, "seed": seed,
                  "levels": {f: cell.level_text(f) for f in study.factors}, **result}
        tmp = cells_dir / f".{key}.json.tmp"
        tmp.write_text(json.dumps(record, indent=1, default=str))
        tmp.replace(cells_dir / f"{key}.json")  # whole or not at all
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
    records = []
    for _, _, _, key in tasks:
        f = cells_dir / f"{key}.json"
        if f.is_file():
            records.append(json.loads(f.read_text()))
    files = write_report(study, records)
    return StudyRun(study, records, len(todo), len(tasks) - len(todo), files)


def _run_dask(study, base, todo, save, scheduler, workers) -> None:
    if not logging.getLogger("ehubsim").isEnabledFor(logging.INFO):  # quiet unless -v
        os.environ.setdefault("DASK_LOGGING__DISTRIBUTED", "warning")
    import dask
    from dask.distributed import Client, LocalCluster, as_completed

    # the closed loop forks its table worker; Dask's worker processes are daemonic by
    # default, and a daemonic process may not have children
    dask.config.set({"distributed.worker.daemon": False})
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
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
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

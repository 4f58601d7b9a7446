"""Regenerate every experiment of the Dublin study: each study file here, in turn, on a Dask
LocalCluster (one worker per core unless ``--workers N``); finished cells are kept, keyed on the
package's code, so a re-run only fills gaps and a changed router never returns stale cells.

    python studies/dublin_paper/run_all.py [--workers N]
    python studies/dublin_paper/run_all.py --check NAME   # NAME afresh against the committed

Each study writes out/studies/<name>/ (report.md, results.csv, summary.csv, timings.csv,
plots); its plots and tables are then copied to docs/reproduction/<name>/, the paper's timing
figures (its Fig. 4, 5 and 8) are drawn from the timings into docs/reproduction/figures/, and
docs/reproduction/run_all.md records how long each study took, on how many workers, at which
commit. docs/REPRODUCTION.md sets them beside the paper's numbers.

``--check NAME`` runs that study afresh in a temporary folder (serially: one process, no
cluster) and compares its results.csv with the committed docs/reproduction/NAME/results.csv,
cell by cell and metric by metric; it exits 1, naming the first differences, if they differ.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ehubsim.study import load_study, run_study
from ehubsim.study.spec import code_digest

HERE = Path(__file__).resolve().parent
DOCS = HERE.parent.parent / "docs" / "reproduction"
STUDIES = ["soc.yaml", "sensitivity.yaml", "dijkstra.yaml", "cost_and_modes.yaml",
           "milp_time.yaml"]
#: results.csv columns that are not results: the cell's identity and how it ended
_ID = ("cell", "status", "error")


def publish(study_file: Path) -> None:
    study = load_study(study_file)
    target = DOCS / study.name
    target.mkdir(parents=True, exist_ok=True)
    for f in [*study.output.glob("*.png"), *(study.output / n for n in (
            "results.csv", "summary.csv", "timings.csv", "report.md"))]:
        if f.is_file():
            shutil.copy(f, target / f.name)


def _rows(path: Path) -> dict[str, dict[str, str]]:
    with path.open(newline="") as fh:
        return {f"{r['cell']} seed {r['seed']}": r for r in csv.DictReader(fh)}


def _same(a: str, b: str) -> bool:
    if a == b:
        return True
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-6, abs_tol=1e-9)
    except ValueError:
        return False


def differences(fresh: Path, committed: Path) -> list[str]:
    """Where two results.csv differ: missing cells, and each metric that differs."""
    got, want = _rows(fresh), _rows(committed)
    out = [f"{k}: not in the fresh run" for k in want if k not in got]
    out += [f"{k}: not committed" for k in got if k not in want]
    for k in want.keys() & got.keys():
        for col in want[k].keys() | got[k].keys():
            a, b = got[k].get(col, ""), want[k].get(col, "")
            if col not in _ID and not _same(a, b):
                out.append(f"{k}: {col} = {a} fresh, {b} committed")
    return sorted(out)


def check(name: str) -> int:
    study = load_study(HERE / f"{name}.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        fresh = dataclasses.replace(study, output=Path(tmp) / study.name)
        t0 = time.perf_counter()
        run_study(fresh, serial=True, progress=sys.stderr.isatty())
        diff = differences(fresh.output / "results.csv", DOCS / study.name / "results.csv")
    took = time.perf_counter() - t0
    if diff:
        print(f"{name}: the committed docs/reproduction/{name}/results.csv differs from a fresh "
              f"run at this code ({len(diff)} differences; {took:.0f} s):")
        for line in diff[:20]:
            print(f"  {line}")
        return 1
    print(f"{name}: {len(study.cells)} cells, the committed results equal a fresh run "
          f"({took:.0f} s)")
    return 0


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE,
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def record_times(rows: list[dict], workers: str) -> None:
    lines = ["# How the committed reproduction was made", "",
             f"`python studies/dublin_paper/run_all.py` at commit {_commit()} (code digest "
             f"{code_digest()[:12]}), {time.strftime('%Y-%m-%d')}, on Dask ({workers}), "
             f"{os.cpu_count()} cores "
             f"({platform.processor() or platform.machine()}), Python "
             f"{platform.python_version()}. Cells run one per worker; a cell's own time is in its "
             "study's timings.csv (`cell_s`).", "",
             "| study | cells | computed | reused | wall time |", "|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['study']} | {r['cells']} | {r['ran']} | {r['reused']} | "
                     f"{r['wall_s'] / 60:.1f} min |")
    total = sum(r["wall_s"] for r in rows)
    lines += [f"| all | {sum(r['cells'] for r in rows)} | | | {total / 60:.1f} min |", ""]
    (DOCS / "run_all.md").write_text("\n".join(lines))


def run_all(workers: int | None, scheduler: str | None) -> int:
    rows, failed = [], 0
    t_all = time.perf_counter()
    for n, name in enumerate(STUDIES, 1):
        study = load_study(HERE / name)
        print(f"[{n}/{len(STUDIES)}] {study.name}: {len(study.cells)} cells "
              f"({(time.perf_counter() - t_all) / 60:.1f} min so far)", flush=True)
        t0 = time.perf_counter()
        done = run_study(study, scheduler=scheduler, workers=workers,
                         progress=sys.stderr.isatty())
        wall = time.perf_counter() - t0
        publish(HERE / name)
        failed += len(done.failed)
        for r in done.failed[:5]:
            print(f"  failed: {r['cell']} seed {r['seed']}: {r['error']}")
        rows.append({"study": study.name, "cells": len(study.cells), "ran": done.ran,
                     "reused": done.skipped, "wall_s": wall})
        print(f"      {wall / 60:.1f} min: ran {done.ran}, reused {done.skipped}, failed "
              f"{len(done.failed)}", flush=True)
    from figures import draw

    for path in draw(DOCS):
        print(f"  figure: {path.relative_to(DOCS.parent.parent)}")
    record_times(rows, "an existing scheduler" if scheduler else
                 f"{workers or os.cpu_count() or 1} worker processes")
    print(f"all studies: {(time.perf_counter() - t_all) / 60:.1f} min; "
          f"times in {DOCS / 'run_all.md'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", metavar="NAME", help="run one study afresh and compare")
    parser.add_argument("--workers", type=int, help="LocalCluster workers (default: cores)")
    parser.add_argument("--scheduler", help="a Dask scheduler's address instead")
    args = parser.parse_args()
    raise SystemExit(check(args.check) if args.check else run_all(args.workers, args.scheduler))

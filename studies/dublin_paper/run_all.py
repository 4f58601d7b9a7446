"""Regenerate every experiment of the Dublin study: each study file here, in turn, on a Dask
LocalCluster (one worker per core); finished cells are kept, so a re-run only fills gaps.

    python studies/dublin_paper/run_all.py [--workers N]

Each study writes out/studies/<name>/ (report.md, results.csv, summary.csv, timings.csv,
plots); its plots and tables are then copied to docs/reproduction/<name>/, which
docs/REPRODUCTION.md sets beside the paper's numbers.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from ehubsim.cli import main
from ehubsim.study import load_study

HERE = Path(__file__).resolve().parent
DOCS = HERE.parent.parent / "docs" / "reproduction"
STUDIES = ["cost_and_modes.yaml", "dijkstra.yaml", "soc.yaml", "milp_time.yaml"]


def publish(study_file: Path) -> None:
    study = load_study(study_file)
    target = DOCS / study.name
    target.mkdir(parents=True, exist_ok=True)
    for f in [*study.output.glob("*.png"), *(study.output / n for n in (
            "results.csv", "summary.csv", "timings.csv", "report.md"))]:
        if f.is_file():
            shutil.copy(f, target / f.name)


if __name__ == "__main__":
    codes = []
    for name in STUDIES:
        codes.append(main(["study", str(HERE / name), *sys.argv[1:]]))
        publish(HERE / name)
    raise SystemExit(max(codes))

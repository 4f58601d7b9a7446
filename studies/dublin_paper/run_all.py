"""Regenerate every experiment of the Dublin study: each study file here, in turn, on a Dask
LocalCluster (one worker per core); finished cells are kept, so a re-run only fills gaps.

    python studies/dublin_paper/run_all.py [--workers N]

Outputs go to out/studies/<name>/ (report.md, results.csv, summary.csv, plots);
docs/REPRODUCTION.md sets them beside the paper's numbers.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ehubsim.cli import main

HERE = Path(__file__).resolve().parent
STUDIES = ["cost_and_modes.yaml", "dijkstra.yaml", "soc.yaml", "milp_time.yaml"]

if __name__ == "__main__":
    codes = [main(["study", str(HERE / name), *sys.argv[1:]]) for name in STUDIES]
    raise SystemExit(max(codes))

"""The reproduction's own check (studies/dublin_paper/run_all.py --check, run in CI): the
committed results of a study must equal a fresh run, cell by cell and metric by metric."""

from __future__ import annotations

import importlib.util
import sys

from .conftest import ROOT

HEAD = "cell,layout,algorithm,seed,status,error,cost_mean,share_walk_only\n"


def _run_all():
    path = ROOT / "studies" / "dublin_paper" / "run_all.py"
    spec = importlib.util.spec_from_file_location("run_all", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("run_all", module)
    spec.loader.exec_module(module)
    return module


def test_the_check_names_every_result_that_differs_and_tolerates_rounding(tmp_path):
    diff = _run_all().differences
    committed = tmp_path / "committed.csv"
    committed.write_text(HEAD + "a,l10,paper,0,ok,,1389.146058,1.0\n"
                         "b,l20,paper,0,ok,,1276.112652,0.69\n")
    same = tmp_path / "same.csv"
    same.write_text(HEAD + "b,l20,paper,0,ok,,1276.1126520000001,0.69\n"
                    "a,l10,paper,0,ok,,1389.146058,1.0\n")
    assert diff(same, committed) == []
    moved = tmp_path / "moved.csv"
    moved.write_text(HEAD + "a,l10,paper,0,ok,,1389.146058,0.98\n")
    assert diff(moved, committed) == ["a seed 0: share_walk_only = 0.98 fresh, 1.0 committed",
                                      "b seed 0: not in the fresh run"]


def test_every_study_of_the_reproduction_is_committed_with_its_tables():
    run_all = _run_all()
    for name in run_all.STUDIES:
        folder = run_all.DOCS / name.removesuffix(".yaml")
        for table in ("results.csv", "summary.csv", "timings.csv", "report.md"):
            assert (folder / table).is_file(), folder / table

"""Study benchmark: the study's full static sweep, and closed-loop throughput on Dask.

    python benchmarks/bench_study.py [--skip-closed]

1. The paper's static sweep: 6 hub counts x 2 preference sets (default, no e-car) x the 500
   O-D pairs of Dublin City Centre with `exact`, every mode at every hub, on the default
   LocalCluster (one worker per core). Target: <= 60 s wall on this 2-core machine.
2. Four runs of the default Dublin closed-loop scenario (seeds 0-3), first serially in this
   process, then on a 2-worker LocalCluster, in the same process: throughput ratio (target
   >= 1.6x). Results must be identical.
Each part runs in a fresh temporary output folder, so nothing is skipped.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import yaml

from ehubsim.study import load_study, run_study

ROOT = Path(__file__).resolve().parent.parent


def study(tmp: Path, name: str, doc: dict):
    path = tmp / f"{name}.yaml"
    path.write_text(yaml.safe_dump({**doc, "name": name, "output": str(tmp / name)}))
    return load_study(path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-closed", action="store_true", help="only the static sweep")
    args = ap.parse_args(argv)
    dublin = ROOT / "sumo_scenarios" / "dublin_cc"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        sweep = study(tmp, "sweep", {
            "kind": "static",
            "base": {"net": str(dublin / "dcc.net.xml.gz"), "od": str(dublin / "od_pairs.csv")},
            "factors": {"layout": [str(ROOT / "hub_layouts" / "dublin_bikes_*.yaml")],
                        "modes": ["all"], "ban": [[], ["ecar"]], "algorithm": ["exact"]}})
        t = time.perf_counter()
        done = run_study(sweep)
        wall = time.perf_counter() - t
        queries = sum(r["metrics"].get("pairs", 0) for r in done.records)
        print(f"static sweep: {len(sweep.cells)} cells, {queries} routings, {len(done.failed)} "
              f"failed, {wall:.1f} s wall on the default LocalCluster (target <= 60 s)")
        if args.skip_closed:
            return 0
        doc = {"kind": "closed-loop", "base": str(dublin / "scenario.yaml"), "seeds": 4}
        serial = study(tmp, "serial", doc)
        t = time.perf_counter()
        a = run_study(serial, serial=True)
        t_serial = time.perf_counter() - t
        parallel = study(tmp, "parallel", doc)
        t = time.perf_counter()
        b = run_study(parallel, workers=2)
        t_dask = time.perf_counter() - t
        same = (serial.output / "results.csv").read_text() == \
            (parallel.output / "results.csv").read_text()
        trav = sum(r["metrics"].get("travellers", 0) for r in a.records)
        print(f"closed loop: 4 runs of the default Dublin scenario ({trav} travellers): "
              f"serial {t_serial:.1f} s, 2-worker LocalCluster {t_dask:.1f} s -> throughput "
              f"{t_serial / t_dask:.2f}x (target >= 1.6x); same results: {same}; failed "
              f"{len(a.failed) + len(b.failed)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

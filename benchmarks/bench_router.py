"""Router benchmark on the Dublin City Centre net.

    python benchmarks/bench_router.py [--net NET] [--od OD.csv] [--hubs 10 20 50 100 200 300]

For each layout size: precompute time (median of ``--repeat``), peak memory of the precompute
(tracemalloc), and the median / p90 / p99 time of the 500 O-D queries after it (on fresh
tables: first queries, nothing cached). In the same run, SUMO's own
``simulation.findIntermodalRoute(from, to, modes="bicycle car")`` is timed through libsumo on
the same pairs, and the ratio printed. Figures are medians of per-query wall times.

Then, per hub count, the other algorithms on every ``--every``-th pair (100 of the 500 by
default: the MILP and the heuristics take milliseconds to seconds): median and p90 time, and
for the heuristics the share of pairs where they miss the MILP optimum and their mean gap. The
exact router's cost is checked against the MILP on every one of those pairs.
"""

from __future__ import annotations

import argparse
import csv
import resource
import time
import tracemalloc
from pathlib import Path

import libsumo
import numpy as np

from ehubsim.hubs import HubState, load_layout
from ehubsim.journey import Place
from ehubsim.network import Network
from ehubsim.preferences import Preferences
from ehubsim.routing import (
    MilpRouter,
    PaperRouter,
    ReducedMilpRouter,
    ReducedPaperRouter,
    make_router,
)

ROOT = Path(__file__).resolve().parent.parent
DUBLIN = ROOT / "sumo_scenarios" / "dublin_cc"


def pairs(path):
    with open(path, newline="") as fh:
        return [(Place(r["from_edge"], float(r["from_pos"])),
                 Place(r["to_edge"], float(r["to_pos"]))) for r in csv.DictReader(fh)]


def sumo_intermodal(net_file, od):
    libsumo.start(["sumo", "-n", str(net_file), "--no-step-log", "true", "--no-warnings", "true"])
    try:
        libsumo.simulationStep()
        times = []
        for o, d in od:
            t = time.perf_counter()
            libsumo.simulation.findIntermodalRoute(o.edge, d.edge, modes="bicycle car",
                                                   departPos=o.pos_m, arrivalPos=d.pos_m)
            times.append((time.perf_counter() - t) * 1e3)
        return np.array(times)
    finally:
        libsumo.close()


def compare(net, od, sizes, prefs) -> None:
    """Every algorithm on the same pairs; heuristics' misses and gaps against the MILP."""
    print(f"\nall algorithms on {len(od)} pairs (median / p90 ms; heuristics: share of pairs "
          "above the MILP optimum, mean gap of those)")
    print(f"{'hubs':>5} {'exact':>15} {'milp':>17} {'milp-reduced':>30} {'paper-reduced':>30} "
          f"{'paper-on-foot':>30} {'paper-on-foot/exact':>11}")
    for k in sizes:
        state = HubState(load_layout(ROOT / "hub_layouts" / f"dublin_bikes_{k:03d}.yaml", net),
                         net.params)
        exact = make_router(net, state)
        routers = {"exact": exact, "milp": MilpRouter(net, state),
                   "milp-reduced": ReducedMilpRouter(net, state, tables=exact.tables),
                   "paper-reduced": ReducedPaperRouter(net, state, tables=exact.tables),
                   # the reading that docks every vehicle, so its misses are against the model's
                   # optimum (the published one may leave a vehicle at D)
                   "paper-on-foot": PaperRouter(net, state, tables=exact.tables, on_foot=True)}
        ms = {n: [] for n in routers}
        cost = {n: [] for n in routers}
        for o, d in od:
            for name, router in routers.items():
                t = time.perf_counter()
                j = router.route(o, d, prefs)
                ms[name].append((time.perf_counter() - t) * 1e3)
                cost[name].append(j.cost)
        opt = np.array(cost["milp"])
        if not np.allclose(cost["exact"], opt, rtol=1e-6):
            raise SystemExit(f"exact router differs from the MILP at {k} hubs")
        cells = []
        for name in routers:
            t = np.array(ms[name])
            cell = f"{np.median(t):.2f} / {np.percentile(t, 90):.2f}"
            if name in ("milp-reduced", "paper-reduced", "paper-on-foot"):
                c = np.array(cost[name])
                miss = c > opt * (1 + 1e-6)
                gap = float(np.mean(c[miss] / opt[miss] - 1)) if miss.any() else 0.0
                cell += f" miss {miss.mean():.0%} gap {gap:.1%}"
            cells.append(cell)
        ratio = np.median(ms["paper-on-foot"]) / np.median(ms["exact"])
        print(f"{k:>5} {cells[0]:>15} {cells[1]:>17} {cells[2]:>30} {cells[3]:>30} "
              f"{cells[4]:>30} {ratio:>10.0f}x")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--net", default=str(DUBLIN / "dcc.net.xml.gz"))
    ap.add_argument("--od", default=str(DUBLIN / "od_pairs.csv"))
    ap.add_argument("--hubs", type=int, nargs="+", default=[10, 20, 50, 100, 200, 300])
    ap.add_argument("--every", type=int, default=5, help="pairs for the slower algorithms")
    ap.add_argument("--no-algorithms", action="store_true", help="time the exact router only")
    ap.add_argument("--repeat", type=int, default=3, help="precomputes per layout (median)")
    args = ap.parse_args(argv)
    t = time.perf_counter()
    net = Network(args.net)
    print(f"network {net}: loaded in {time.perf_counter() - t:.1f} s")
    od = pairs(args.od)
    prefs = Preferences()
    t = time.perf_counter()  # numba loads its compiled kernels once per process
    warm = load_layout(ROOT / "hub_layouts" / "dublin_bikes_010.yaml", net)
    make_router(net, HubState(warm, net.params)).route(*od[0], prefs)
    print(f"compiled kernels loaded in {time.perf_counter() - t:.2f} s (once per process)")
    sumo_ms = sumo_intermodal(args.net, od)
    sumo_med = float(np.median(sumo_ms))
    print(f"SUMO findIntermodalRoute(modes='bicycle car'), {len(od)} pairs: "
          f"median {sumo_med:.3f} ms, p90 {np.percentile(sumo_ms, 90):.3f} ms")
    print(f"{'hubs':>5} {'precompute s':>12} {'peak MB':>8} {'median ms':>10} {'p90 ms':>7} "
          f"{'p99 ms':>7} {'vs SUMO':>8}  journeys using a hub")
    for k in args.hubs:
        hubs = load_layout(ROOT / "hub_layouts" / f"dublin_bikes_{k:03d}.yaml", net)
        pres = []
        for _ in range(args.repeat):  # the queries run on the last one's fresh tables
            state = HubState(hubs, net.params)
            tracemalloc.start()
            t = time.perf_counter()
            router = make_router(net, state, algorithm="exact")
            pres.append(time.perf_counter() - t)
            peak = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
        pre = float(np.median(pres))
        ms, rides = [], 0
        for o, d in od:
            t = time.perf_counter()
            j = router.route(o, d, prefs)
            ms.append((time.perf_counter() - t) * 1e3)
            rides += j.transitions > 0
        ms = np.array(ms)
        med = float(np.median(ms))
        print(f"{k:>5} {pre:>12.3f} {peak:>8.1f} {med:>10.3f} {np.percentile(ms, 90):>7.3f} "
              f"{np.percentile(ms, 99):>7.3f} {sumo_med / med:>7.1f}x  {rides}/{len(od)}")
    if not args.no_algorithms:
        compare(net, od[::args.every], args.hubs, prefs)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory of the whole run (network, SUMO, all layouts): {rss:.0f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

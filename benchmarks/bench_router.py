"""Router benchmark on the Dublin City Centre net.

    python benchmarks/bench_router.py [--net NET] [--od OD.csv] [--hubs 10 20 50 100 200 300]

For each layout size: precompute time, peak memory of the precompute (tracemalloc), and the
median / p90 / p99 time of the 500 O-D queries after it. In the same run, SUMO's own
``simulation.findIntermodalRoute(from, to, modes="bicycle car")`` is timed through libsumo on
the same pairs, and the ratio printed. Figures are medians of per-query wall times.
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
from ehubsim.routing import make_router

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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--net", default=str(DUBLIN / "dcc.net.xml.gz"))
    ap.add_argument("--od", default=str(DUBLIN / "od_pairs.csv"))
    ap.add_argument("--hubs", type=int, nargs="+", default=[10, 20, 50, 100, 200, 300])
    args = ap.parse_args(argv)
    t = time.perf_counter()
    net = Network(args.net)
    print(f"network {net}: loaded in {time.perf_counter() - t:.1f} s")
    od = pairs(args.od)
    prefs = Preferences()
    sumo_ms = sumo_intermodal(args.net, od)
    sumo_med = float(np.median(sumo_ms))
    print(f"SUMO findIntermodalRoute(modes='bicycle car'), {len(od)} pairs: "
          f"median {sumo_med:.3f} ms, p90 {np.percentile(sumo_ms, 90):.3f} ms")
    print(f"{'hubs':>5} {'precompute s':>12} {'peak MB':>8} {'median ms':>10} {'p90 ms':>7} "
          f"{'p99 ms':>7} {'vs SUMO':>8}  journeys using a hub")
    for k in args.hubs:
        hubs = load_layout(ROOT / "hub_layouts" / f"dublin_bikes_{k:03d}.yaml", net)
        state = HubState(hubs, net.params)
        tracemalloc.start()
        t = time.perf_counter()
        router = make_router(net, state, algorithm="exact")
        pre = time.perf_counter() - t
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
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
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory of the whole run (network, SUMO, all layouts): {rss:.0f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

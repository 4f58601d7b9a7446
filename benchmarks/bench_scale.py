"""City-scale benchmark: how the exact router's costs grow with the net and the hubs.

    python benchmarks/bench_scale.py [--hubs 100 300 1000] [--pairs 500] [--repeat 3]

The synthetic city is SUMO's own ``netgenerate`` grid: 120 x 120 junctions, 90 m blocks,
sidewalks and bike lanes guessed (57,120 edges, 4.2x Dublin City Centre's 13,643), built by this
script into ``benchmarks/cache/`` (not committed) the first time. On it, 1,000 hubs (seeded:
every hub e-bikes, 60 % also e-scooters, 25 % also e-cars) on edges where all their modes may
stand, and 500 O-D pairs drawn as ``ehubsim od sample`` draws them; the first 100 / 300 / 1,000
of the hubs are the layouts. For each: net load (the first, parsed with sumolib, is reported
apart; later loads come from the topology cache beside the net), precompute (median of
``--repeat``), the router's peak memory during it (tracemalloc: numpy's arrays) and query times
over the pairs (median, p90, p99), with Dublin's 100 and 300 hub layouts beside them.
Targets on the city with 1,000 hubs: net load + precompute <= 15 s, memory <= 2 GB, median
<= 3 ms, p99 <= 15 ms.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import time
import tracemalloc
from pathlib import Path

import numpy as np
from sumolib import checkBinary

from ehubsim.hubs import HubState, load_layout, parse_hubs
from ehubsim.journey import Place
from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.preferences import Preferences
from ehubsim.routing import make_router
from ehubsim.tools import sample_od, sites

ROOT = Path(__file__).resolve().parent.parent
CACHE = ROOT / "benchmarks" / "cache"
NETGENERATE = ["--grid", "--grid.number", "120", "--grid.length", "90",
               "--sidewalks.guess", "true", "--bikelanes.guess", "true"]


def city_net() -> Path:
    net = CACHE / "city_120x120.net.xml.gz"
    if not net.is_file():
        CACHE.mkdir(parents=True, exist_ok=True)
        t = time.perf_counter()
        subprocess.run([checkBinary("netgenerate"), *NETGENERATE, "-o", str(net)], check=True,
                       capture_output=True)
        print(f"built {net.name} with netgenerate {' '.join(NETGENERATE)} in "
              f"{time.perf_counter() - t:.1f} s")
    return net


def city_hubs(net: Network, n: int, seed: int = 7):
    rng = np.random.default_rng(seed)
    car_ok = set(sites(net, [Mode.EBIKE, Mode.ESCOOTER, Mode.ECAR]))
    edges = [e for e in sites(net, [Mode.EBIKE, Mode.ESCOOTER]) if e in car_ok]
    picked = rng.choice(len(edges), size=n, replace=False)
    entries = []
    for i, j in enumerate(picked):
        e = edges[int(j)]
        modes = {"ebike": {"vehicles": int(rng.integers(4, 12)), "docks": 15, "soc": 0.9}}
        if rng.random() < 0.6:
            modes["escooter"] = {"vehicles": int(rng.integers(3, 9)), "docks": 10, "soc": 0.8}
        if rng.random() < 0.25:
            modes["ecar"] = {"vehicles": int(rng.integers(1, 3)), "docks": 3, "soc": 0.9}
        entries.append({"id": f"c{i:04d}", "edge": net.edge_ids[e],
                        "pos": round(float(net.length_m[e]) / 2, 2), "modes": modes})
    return parse_hubs(entries, net)


def measure(label: str, net: Network, hubs, od, repeat: int) -> dict:
    prefs = Preferences()
    times = []
    for _ in range(repeat):
        tracemalloc.start()
        t = time.perf_counter()
        router = make_router(net, HubState(hubs, net.params))
        times.append(time.perf_counter() - t)
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
    q = []
    via_hub = 0
    for o, d in od:
        t = time.perf_counter()
        j = router.route(o, d, prefs)
        q.append((time.perf_counter() - t) * 1e3)
        via_hub += any(leg.mode is not Mode.WALK for leg in j.legs)
    router.close()
    q = np.array(q)
    return {"net": label, "hubs": len(hubs), "precompute_s": statistics.median(times),
            "peak_mb": peak, "median_ms": float(np.median(q)),
            "p90_ms": float(np.percentile(q, 90)), "p99_ms": float(np.percentile(q, 99)),
            "via_hub": via_hub, "pairs": len(od)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hubs", type=int, nargs="+", default=[100, 300, 1000])
    ap.add_argument("--pairs", type=int, default=500)
    ap.add_argument("--repeat", type=int, default=3, help="precomputes per layout (median)")
    args = ap.parse_args(argv)
    path = city_net()
    cached = path.with_name(path.name + ".ehubsim.npz").is_file()
    t = time.perf_counter()
    net = Network(path)
    first = time.perf_counter() - t
    if not cached:
        print(f"city net parsed with sumolib and cached in {first:.1f} s (once per net)")
    t = time.perf_counter()
    net = Network(path)
    load = time.perf_counter() - t
    print(f"{net}: loaded from its topology cache in {load:.2f} s")
    rows = []
    dublin = Network(ROOT / "sumo_scenarios" / "dublin_cc" / "dcc.net.xml.gz")
    rng = np.random.default_rng(11)
    od_d = [(Place(r[1], r[3]), Place(r[2], r[4])) for r in sample_od(dublin, args.pairs, rng)]
    # warm the compiled kernels (loaded from numba's cache once per process)
    make_router(dublin, HubState(load_layout(ROOT / "hub_layouts" / "dublin_bikes_010.yaml",
                                             dublin), dublin.params)).route(*od_d[0],
                                                                            Preferences())
    for n in (100, 300):
        hubs = load_layout(ROOT / "hub_layouts" / f"dublin_bikes_{n:03d}.yaml", dublin)
        rows.append(measure("Dublin (13,643 edges)", dublin, hubs, od_d, args.repeat))
    all_hubs = city_hubs(net, max(args.hubs))
    od_c = [(Place(r[1], r[3]), Place(r[2], r[4]))
            for r in sample_od(net, args.pairs, np.random.default_rng(11))]
    for n in args.hubs:
        rows.append(measure(f"city 120x120 ({net.n_edges:,} edges)", net, all_hubs[:n], od_c,
                            args.repeat))
    print("\n| net | hubs | precompute s | router peak MB | median ms | p90 ms | p99 ms | "
          "journeys via a hub |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['net']} | {r['hubs']} | {r['precompute_s']:.2f} | {r['peak_mb']:.0f} | "
              f"{r['median_ms']:.2f} | {r['p90_ms']:.2f} | {r['p99_ms']:.2f} | "
              f"{r['via_hub']}/{r['pairs']} |")
    big = [r for r in rows if r["net"].startswith("city") and r["hubs"] == 1000]
    if big:
        r = big[0]
        total = load + r["precompute_s"]
        print(f"\ncity, 1,000 hubs: net load (cached) + precompute {total:.1f} s "
              f"(target <= 15 s), router peak {r['peak_mb']:.0f} MB (<= 2048), median "
              f"{r['median_ms']:.2f} ms (<= 3), p99 {r['p99_ms']:.2f} ms (<= 15)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

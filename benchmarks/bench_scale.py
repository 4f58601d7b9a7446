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

    python benchmarks/bench_scale.py --closed-loop [--travellers 20000] [--background 6000]
        [--pairs 2000] [--end-s S]

The closed loop on the city, in SUMO's mesoscopic model: the 1,000 hubs, ``--travellers`` in
the hour over ``--pairs`` O-D pairs in the net's fitted distance bands, background cars from
SUMO's randomTrips (``ehubsim init``'s), run to an hour and a half so late trips end. It checks
the stock and charge ledger every minute and one record per traveller at the end, and prints
SUMO's stepping, the plugin's work, routings per second, the process's peak memory and the
completion. Targets: loop wall time <= 15 min, plugin <= 1.5x SUMO's stepping, <= 6 GB. The
scenario is written into ``benchmarks/cache/city_loop/`` (kept for a rerun).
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
    return parse_hubs(city_hub_entries(net, n, seed), net)


def city_hub_entries(net: Network, n: int, seed: int = 7) -> list[dict]:
    """``n`` seeded hubs as a layout's entries: every one e-bikes, 60 % also e-scooters, 25 %
    also e-cars, mid-street on edges where all their modes may stand."""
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
    return entries


def closed_loop(args) -> int:
    """The city's closed loop in SUMO's mesoscopic model (see the module's text)."""
    import dataclasses
    import resource

    import libsumo
    import yaml
    from bench_cosim import one

    from ehubsim import scaffold, tools
    from ehubsim.scenario import load_scenario

    path = city_net()
    net = Network(path)
    folder = CACHE / "city_loop"
    folder.mkdir(parents=True, exist_ok=True)
    hour = 3600.0
    t = time.perf_counter()
    if not (folder / "hubs.yaml").is_file():
        (folder / "hubs.yaml").write_text(yaml.safe_dump(
            {"hubs": city_hub_entries(net, 1000)}, sort_keys=False))
    bands = tools.fitted_bands(net)
    if not (folder / "od_pairs.csv").is_file():
        tools.write_od(folder / "od_pairs.csv",
                       tools.sample_od(net, args.pairs, np.random.default_rng(11), bands))
    if not (folder / "background.rou.xml").is_file() and args.background > 0:
        cars = scaffold._background(path, folder / "background.rou.xml", args.background, hour,
                                    seed=11)
        print(f"background: {cars} cars from randomTrips")
    end_s = args.end_s or hour + 1800
    (folder / "scenario.sumocfg").write_text(scaffold._sumocfg(  # the net where its cache is
        str(path), "background.rou.xml" if args.background > 0 else None, "nonInteracting",
        "the mesoscopic model moves walkers as nonInteracting", False, end_s, 11))
    text = scaffold._scenario(path.name, 1000, args.travellers, hour, end_s, 11, args.pairs,
                              bands).replace("hubs: hubs_1000.yaml", "hubs: hubs.yaml")
    (folder / "scenario.yaml").write_text(text)
    print(f"scenario written in {time.perf_counter() - t:.1f} s: {folder}")
    scenario = load_scenario(folder / "scenario.yaml")
    scenario = dataclasses.replace(
        scenario, end_s=end_s, output=folder / "out",
        # SUMO's meso builds no queue for lanes that allow only pedestrians and bicycles
        # (--meso-ignore-lanes-by-vclass, default pedestrian,bicycle), so on the city's streets,
        # whose road lanes disallow bicycles, it refuses every e-bike ("not allowed to depart")
        sumo_args=(*scenario.sumo_args, "--mesosim", "true", "--lateral-resolution", "-1",
                   "--meso-ignore-lanes-by-vclass", "pedestrian"))
    s = one(scenario, libsumo, "city, 1,000 hubs, mesoscopic")
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e9  # kB -> GB (10^9)
    per_s = s.router_ms.routings / s.router_ms.total_s if s.router_ms.total_s else 0.0
    print("\n| travellers | completed | SUMO stepping | plugin | plugin / SUMO | loop wall | "
          "routings | routings/s (total) | router ms, median / mean | peak memory |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    print(f"| {s.travellers:,} | {s.completion_rate or 0:.1%} | {s.sumo_step_s:.0f} s | "
          f"{s.plugin_s:.0f} s | {s.plugin_s / s.sumo_step_s:.2f}x | {s.wall_s / 60:.1f} min | "
          f"{s.router_ms.routings:,} | {per_s:.0f} | {s.router_ms.median:.2f} / "
          f"{1e3 * s.router_ms.total_s / max(s.router_ms.routings, 1):.2f} | {peak_gb:.2f} GB |")
    print(f"targets: loop wall {s.wall_s / 60:.1f} min (<= 15), plugin "
          f"{s.plugin_s / s.sumo_step_s:.2f}x SUMO's stepping (<= 1.5), peak memory "
          f"{peak_gb:.2f} GB (<= 6)")
    return 0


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
    ap.add_argument("--closed-loop", action="store_true",
                    help="the closed loop on the city with 1,000 hubs (mesoscopic)")
    ap.add_argument("--travellers", type=float, default=20000, help="closed loop: per hour")
    ap.add_argument("--background", type=float, default=6000,
                    help="closed loop: background cars per hour")
    ap.add_argument("--end-s", type=float, help="closed loop: stop at this simulated time")
    args = ap.parse_args(argv)
    if args.closed_loop:
        if args.pairs == 500:
            args.pairs = 2000
        return closed_loop(args)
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

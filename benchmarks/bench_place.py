"""Placement benchmark on Dublin City Centre (``ehubsim place``).

    python benchmarks/bench_place.py [--repeat 3] [--closed-loop]

1. Choose 50 of the 300 sites of ``hub_layouts/dublin_bikes_300.yaml`` for the scenario's 500
   O-D pairs (neutral profile, objective ``cost``), greedy + swaps: set-up and search seconds
   (median of ``--repeat`` searches; target: <= 120 s in all), and the objective of the chosen 50
   against the 50-hub layout shipped today (``dublin_bikes_050.yaml``, a subset of the 300).
2. The bound: 60 of the 300 sites (seeded), k = 20, the first 200 pairs, one-rental journeys
   (T_max = 2): greedy + swaps against the HiGHS MILP optimum (target: within 2 %).
3. ``--closed-loop``: the default Dublin scenario (same demand, same seed) run in SUMO with the
   shipped 50 and with the chosen 50, side by side.

    python benchmarks/bench_place.py --city [--sites 1000] [--k 100] [--pairs 2000]
                                            [--time-limit 180] [--swap-time 120]

``--city`` instead: bench_scale.py's netgenerate city (57,120 edges) with its 1,000 seeded
mixed-mode hubs as candidate sites and 2,000 O-D pairs in bands fitted to the net; choose 100
by greedy, then swaps under a time budget (exact objective values, as on Dublin), then the
bound under the time limit and the gap to it: the one-rental MILP's LP relaxation (its 25
million journey columns are too many for the MILP: out of memory at 24 GB), by column
generation. Prints each step's seconds and the peak memory (the
process's maximum resident set). Targets: <= 10 min, <= 6 GB, the gap printed.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from ehubsim.demand import read_od
from ehubsim.hubs import load_layout
from ehubsim.network import Network
from ehubsim.placement import PlacementProblem, greedy
from ehubsim.placement.bound import solve_bound
from ehubsim.placement.files import write_layout
from ehubsim.preferences import Preferences

ROOT = Path(__file__).resolve().parent.parent
DUBLIN = ROOT / "sumo_scenarios" / "dublin_cc"


def closed_loop(layouts: dict[str, Path]) -> None:
    from ehubsim.runner import run
    from ehubsim.scenario import load_scenario

    base = load_scenario(DUBLIN / "scenario.yaml")
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, layout in layouts.items():
            s = run(dataclasses.replace(base, hubs=layout, output=Path(tmp) / name)).summary
            rows[name] = s
    keys = [("travellers", lambda s: s.travellers),
            ("completed", lambda s: f"{s.completion_rate:.1%}"),
            ("journeys with a vehicle", lambda s: f"{1 - _walk_share(s):.1%}"),
            ("median realised travel time (min)",
             lambda s: f"{s.realised_travel_time_s.median / 60:.1f}"),
            ("stock-outs", lambda s: s.stockouts), ("replans", lambda s: s.replans),
            ("full docks", lambda s: s.full_dock_events)]
    print("\n| closed loop, default scenario | " + " | ".join(rows) + " |")
    print("|---|" + "---|" * len(rows))
    for label, get in keys:
        print(f"| {label} | " + " | ".join(str(get(s)) for s in rows.values()) + " |")


def _walk_share(s) -> float:
    walk = s.mode_combinations.get("walk only")
    return walk.share if walk else 0.0


def _rss_gb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 ** 2  # Linux: KiB


def city(n_sites: int, k: int, n_pairs: int, time_limit_s: float, swap_s: float) -> None:
    import bench_scale

    from ehubsim.placement.bound import lp_bound, one_rental_options, one_rental_score
    from ehubsim.tools import fitted_bands, sample_od, write_od

    t0 = time.perf_counter()
    net = Network(bench_scale.city_net())
    candidates = bench_scale.city_hubs(net, n_sites)
    with tempfile.TemporaryDirectory() as tmp:
        bands = fitted_bands(net)
        od = write_od(Path(tmp) / "od.csv",
                      sample_od(net, n_pairs, np.random.default_rng(0), bands))
        pairs = read_od(od, net)
    t_in = time.perf_counter() - t0
    print(f"city: {net.n_edges:,} edges, {len(candidates)} candidate sites, {len(pairs)} O-D "
          f"pairs (bands {', '.join(f'{a:g}-{b:g}' for a, b in bands)} m): net, sites and "
          f"pairs in {t_in:.1f} s")
    t = time.perf_counter()
    problem = PlacementProblem(net, candidates, pairs, Preferences())
    t_setup = time.perf_counter() - t
    print(f"  set-up (tables, labels' legs) {t_setup:.1f} s, peak memory {_rss_gb():.2f} GB")
    from ehubsim.placement.search import improve

    t = time.perf_counter()
    found = greedy(problem, k, swap=False)
    t_greedy = time.perf_counter() - t
    s = problem.summary(problem.labels(found.open))
    print(f"  greedy: {k} of {len(candidates)} in {t_greedy:.1f} s: cost saved "
          f"{s['objective']:.3f} s per traveller (exact), vehicle share "
          f"{s['vehicle_share']:.1%}; peak memory {_rss_gb():.2f} GB", flush=True)
    t = time.perf_counter()
    if swap_s > 0:
        found = improve(found, deadline_s=swap_s)
    t_swap = time.perf_counter() - t
    s = problem.summary(problem.labels(found.open))
    swaps = sum(st.action == "swap" for st in found.steps)
    print(f"  swaps: {swaps} in {t_swap:.1f} s (at most {swap_s:g} s): cost saved "
          f"{s['objective']:.3f} s per traveller (exact), vehicle share "
          f"{s['vehicle_share']:.1%}", flush=True)
    t = time.perf_counter()
    one = problem.restricted(2)
    options = one_rental_options(one)
    t_opt = time.perf_counter() - t
    score = one_rental_score(one, found.open, options)
    print(f"  one-rental journeys: {options[0].size:,} columns in {t_opt:.1f} s; the chosen "
          f"sites' one-rental objective {score:.3f}")
    t = time.perf_counter()
    # the MILP over 25 million journey columns ran out of memory at 24 GB: its LP relaxation
    b = lp_bound(one, k, options=options, time_limit_s=time_limit_s)
    t_bound = time.perf_counter() - t
    gap = (b.bound - score) / b.bound if b.bound > 0 else 0.0
    print(f"  bound: the one-rental MILP's LP relaxation by column generation, "
          f"{'solved' if b.optimal else 'time limit'} after {t_bound:.1f} s (limit "
          f"{time_limit_s:g} s, {b.options:,} columns entered): bound {b.bound:.3f}, its "
          f"rounded sites {b.objective:.3f}; gap of greedy + swaps to the bound {gap:.2%}")
    total = time.perf_counter() - t0
    print(f"  total {total / 60:.1f} min (target <= 10), peak memory {_rss_gb():.2f} GB "
          "(target <= 6)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="searches for the median (3)")
    ap.add_argument("--closed-loop", action="store_true", help="also run both layouts in SUMO")
    ap.add_argument("--city", action="store_true", help="placement on the netgenerate city")
    ap.add_argument("--sites", type=int, default=1000, help="--city: candidate sites (1000)")
    ap.add_argument("--k", type=int, default=100, help="--city: sites to choose (100)")
    ap.add_argument("--pairs", type=int, default=2000, help="--city: O-D pairs (2000)")
    ap.add_argument("--time-limit", type=float, default=180.0,
                    help="--city: the bound's time limit, s (180)")
    ap.add_argument("--swap-time", type=float, default=120.0,
                    help="--city: the swaps' time budget, s (120; 0: none)")
    args = ap.parse_args(argv)
    if args.city:
        city(args.sites, args.k, args.pairs, args.time_limit, args.swap_time)
        return 0
    t = time.perf_counter()
    net = Network(DUBLIN / "dcc.net.xml.gz")
    t_net = time.perf_counter() - t
    sites = load_layout(ROOT / "hub_layouts" / "dublin_bikes_300.yaml", net)
    shipped = [h.id for h in load_layout(ROOT / "hub_layouts" / "dublin_bikes_050.yaml", net)]
    pairs = read_od(DUBLIN / "od_pairs.csv", net)

    t = time.perf_counter()
    problem = PlacementProblem(net, sites, pairs, Preferences())
    t_setup = time.perf_counter() - t
    searches, found = [], None
    for _ in range(args.repeat):
        t = time.perf_counter()
        found = greedy(problem, 50)
        searches.append(time.perf_counter() - t)
    swaps = sum(s.action == "swap" for s in found.steps)
    mine = problem.summary(problem.labels(found.open))
    theirs = problem.summary(problem.labels(problem.mask(shipped)))
    print(f"1. 50 of 300 sites, 500 pairs: net load {t_net:.1f} s, set-up {t_setup:.1f} s, "
          f"search median {statistics.median(searches):.1f} s of {args.repeat} "
          f"({', '.join(f'{s:.1f}' for s in searches)}; {swaps} swaps); set-up + search "
          f"{t_setup + statistics.median(searches):.1f} s (target <= 120 s)")
    for label, s in (("chosen 50", mine), ("shipped 50", theirs)):
        print(f"   {label}: cost saved {s.objective:.1f} s per traveller, vehicle share "
              f"{s.vehicle_share:.1%}, mean generalised cost {s.mean_cost_s / 60:.2f} min")
    print(f"   chosen / shipped objective: {mine['objective'] / theirs['objective']:.2f}x")
    vehicles = {name: sum(m.vehicles for h in sites if h.id in ids for m in h.modes.values())
                for name, ids in (("chosen", set(found.ids)), ("shipped", set(shipped)))}
    print(f"   vehicles at the sites: chosen {vehicles['chosen']}, shipped "
          f"{vehicles['shipped']}")

    rng = np.random.default_rng(0)
    subset = [sites[i] for i in sorted(rng.choice(len(sites), 60, replace=False))]
    one = PlacementProblem(net, subset, pairs[:200], Preferences(max_transitions=2))
    t = time.perf_counter()
    g = greedy(one, 20)
    t_g = time.perf_counter() - t
    b = solve_bound(one, 20)
    gap = (b.bound - g.objective) / b.bound
    print(f"2. one rental, 60 sites, k = 20, 200 pairs: greedy + swaps {g.objective:.3f} in "
          f"{t_g:.1f} s; MILP {b.objective:.3f} ({'optimal' if b.optimal else 'time limit'}, "
          f"bound {b.bound:.3f}, {b.options} journey columns) in {b.seconds:.1f} s; gap "
          f"{gap:.2%} (target <= 2 %)")

    if args.closed_loop:
        with tempfile.TemporaryDirectory() as tmp:
            chosen = write_layout(Path(tmp) / "chosen.yaml",
                                  [h for h in sites if h.id in set(found.ids)], net, "chosen")
            closed_loop({"shipped 50": ROOT / "hub_layouts" / "dublin_bikes_050.yaml",
                         "chosen 50": chosen})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

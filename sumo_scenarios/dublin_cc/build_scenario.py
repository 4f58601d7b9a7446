"""Rebuild the Dublin City Centre scenario from ../shared/data (see README.md here).

    python sumo_scenarios/dublin_cc/build_scenario.py [--data DIR] [--seed 2024]

Writes, in this folder: dcc.net.xml.gz, background.rou.xml and od_pairs.csv; and
hub_layouts/dublin_bikes_{10,20,50,100,200,300}.yaml at the project root.
Everything random draws from one numpy Generator seeded with --seed (SUMO's randomTrips from
the same seed), so the same seed rebuilds the same files.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import sumo
import yaml

from ehubsim.modes import Mode
from ehubsim.network import Network
from ehubsim.osm_edges import build_net, strip_header
from ehubsim.tools import DEFAULT_BANDS, sample_od

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
NET = HERE / "dcc.net.xml.gz"
ECAR_EVERY = 5      # stations whose number is a multiple of 5 also offer e-cars
SWEEP = (10, 20, 50)
EXTRA = (200, 300)
MIN_SPACING_M = 150.0


def station_hubs(net: Network, stations: list[dict], rng) -> list[dict]:
    hubs = []
    for st in sorted(stations, key=lambda s: s["number"]):
        car = st["number"] % ECAR_EVERY == 0
        modes = [Mode.WALK, Mode.EBIKE, Mode.ESCOOTER] + ([Mode.ECAR] if car else [])
        x, y = net.lonlat_to_xy(st["longitude"], st["latitude"])
        snap = net.snap(x, y, modes)
        hubs.append(hub_entry(f"db{st['number']:03d}", snap.edge, snap.pos_m, car, rng,
                              name=st["name"].title(), xy=(x, y)))
    return hubs


def hub_entry(hid, edge, pos, car, rng, name="", xy=None) -> dict:
    modes = {}
    for mode, lo, hi in (("ebike", 15, 31), ("escooter", 8, 16)):
        docks = int(rng.integers(lo, hi))
        vehicles = round(0.6 * docks)
        modes[mode] = {"vehicles": vehicles, "docks": docks,
                       "soc": [round(float(s), 2) for s in rng.uniform(0.4, 1.0, vehicles)]}
    if car:
        modes["ecar"] = {"vehicles": 2, "docks": 4,
                         "soc": [round(float(s), 2) for s in rng.uniform(0.5, 1.0, 2)]}
    entry = {"id": hid, "name": name, "edge": edge, "pos": round(float(pos), 2), "modes": modes}
    if xy is not None:
        entry["_xy"] = xy
    return entry


def farthest_subset(hubs: list[dict], n: int) -> list[dict]:
    """n hubs spread over the city: start nearest the centroid, then repeatedly add the hub
    farthest from those chosen (farthest-point sampling, deterministic)."""
    xy = np.array([h["_xy"] for h in hubs])
    chosen = [int(np.argmin(np.hypot(*(xy - xy.mean(0)).T)))]
    dist = np.hypot(*(xy - xy[chosen[0]]).T)
    while len(chosen) < n:
        nxt = int(np.argmax(dist))
        chosen.append(nxt)
        dist = np.minimum(dist, np.hypot(*(xy - xy[nxt]).T))
    return [hubs[i] for i in sorted(chosen)]


def extra_sites(net: Network, hubs: list[dict], n: int, rng) -> list[dict]:
    """n more hubs on edges that allow walking, e-bikes and e-scooters, drawn with probability
    proportional to edge length, each at least MIN_SPACING_M from every hub so far."""
    ok = net.main_component[Mode.WALK] & net.main_component[Mode.EBIKE] \
        & net.main_component[Mode.ESCOOTER]
    idx = np.flatnonzero(ok)
    p = net.length_m[idx] / net.length_m[idx].sum()
    a, b = net.edge_endpoints_xy()
    xy = [h["_xy"] for h in hubs]
    out = []
    while len(out) < n:
        e = int(rng.choice(idx, p=p))
        t = float(rng.uniform(0.1, 0.9))
        pt = a[e] + t * (b[e] - a[e])
        if min(math.dist(pt, q) for q in xy) < MIN_SPACING_M:
            continue
        car = bool(rng.random() < 1 / ECAR_EVERY) and net.main_component[Mode.ECAR][e]
        out.append(hub_entry(f"x{len(out) + 1:03d}", net.edge_ids[e],
                             t * net.length_m[e], car, rng, xy=tuple(pt)))
        xy.append(tuple(pt))
    return out


def write_layout(path: Path, hubs: list[dict], header: str) -> None:
    clean = [{k: v for k, v in h.items() if not k.startswith("_")} for h in hubs]
    body = yaml.safe_dump({"hubs": clean}, sort_keys=False, default_flow_style=None, width=100)
    path.write_text(header + body)


def od_pairs(net: Network, rng, n=500) -> list[tuple]:
    """n O-D pairs on walkable edges, 100 in each straight-line band 0.3-1, 1-1.5, 1.5-2.5,
    2.5-3.5 and over 3.5 km, so that trip lengths vary as in the study."""
    return sample_od(net, n, rng, DEFAULT_BANDS)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--data", default=str(HERE / "source"),
                    help="folder with dcc_osm_edges.csv and dublinbikes_stations.json")
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)
    data = Path(args.data)
    rng = np.random.default_rng(args.seed)

    build_net(data / "dcc_osm_edges.csv", NET)
    net = Network(NET)
    for mode, share in net.component_shares().items():
        print(f"{mode}: {share:.2%} of edges in the largest strongly connected component")

    stations = json.loads((data / "dublinbikes_stations.json").read_text())
    real = station_hubs(net, stations, rng)
    layouts = ROOT / "hub_layouts"
    layouts.mkdir(exist_ok=True)
    src = ("# Generated by sumo_scenarios/dublin_cc/build_scenario.py (seed {seed}).\n"
           "# Sites: {what}. Docks, stock and charge are synthetic (seeded).\n")
    write_layout(layouts / "dublin_bikes_100.yaml", real, src.format(
        seed=args.seed, what="the 100 Dublin Bikes stations (open data), snapped to the net"))
    for n in SWEEP:
        write_layout(layouts / f"dublin_bikes_{n:03d}.yaml", farthest_subset(real, n),
                     src.format(seed=args.seed, what=f"{n} of the 100 Dublin Bikes stations, "
                                "chosen by farthest-point sampling from the centroid"))
    extra = extra_sites(net, real, max(EXTRA) - len(real), rng)
    for n in EXTRA:
        write_layout(layouts / f"dublin_bikes_{n:03d}.yaml", real + extra[:n - len(real)],
                     src.format(seed=args.seed, what=f"the 100 Dublin Bikes stations plus "
                                f"{n - len(real)} sites drawn on the network (length-weighted, "
                                f">= {MIN_SPACING_M:.0f} m from other hubs)"))

    with (HERE / "od_pairs.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "from_edge", "to_edge", "from_pos", "to_pos"])
        w.writerows(od_pairs(net, rng))

    random_trips = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
    subprocess.run([sys.executable, str(random_trips), "-n", str(NET), "-r",
                    str(HERE / "background.rou.xml"), "-o", str(HERE / "background.trips.xml"),
                    "-e", "3600", "-p", "2.0", "--seed", str(args.seed), "--fringe-factor", "5",
                    "--min-distance", "800", "--vehicle-class", "passenger",
                    "--prefix", "bg", "--validate"], check=True, capture_output=True)
    routes = HERE / "background.rou.xml"
    routes.write_text(strip_header(routes.read_text()))
    (HERE / "background.trips.xml").unlink()
    for f in HERE.glob("background.rou.alt.xml"):
        f.unlink()
    print("wrote", ", ".join(p.name for p in sorted(HERE.iterdir()) if p.is_file()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

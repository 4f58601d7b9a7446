"""The run report: plots of a closed-loop run's ledger and a map of its hubs.

    ehubsim report OUTPUT_FOLDER          (or  ehubsim run SCENARIO --report)

Reads ``trips.csv``, ``hub_series.csv``, ``hubs.csv`` and ``summary.json`` and writes PNGs
(matplotlib, headless): stock per mode over time at the busiest hubs, stock as a hub x time heat
map, stock-outs and full docks by hub, journeys by mode combination, planned against realised
travel time (CDFs), realised against planned time per leg and mode (the legs that kept their
plan, waits at hubs included as :func:`ehubsim.summary.leg_times` pairs them) with its table
``fidelity.csv`` (per mode and per journey: legs, median and p90 realised / planned), the
vans' deliveries where the run had them (``rebalancing.csv``); and ``map.html``: a Leaflet
map (Leaflet 1.9.4, BSD-2, inlined; OpenStreetMap tiles laid under it when online) of the
run's net (summary.json's ``net``), every edge drawn from the SUMO net so the page needs no
tiles, the rides along the streets of their routes (width: rides per edge), the hubs sized by
pickups and coloured by stock-out minutes, with a popup per hub with its stock per mode. A net
without a projection gets the same map in its own x/y metres.
"""

from __future__ import annotations

import csv
import html
import json
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

from ._files import read_csv
from .errors import EhubsimError, InputError
from .ledger import FinalRecord, hub_stockouts, mode_combination
from .modes import Mode, mode_params
from .summary import Ratio, leg_times, planned_with

LEAFLET = Path(__file__).parent / "data" / "leaflet"
INPUTS = ("trips.csv", "hub_series.csv", "hubs.csv")
_NUM, _OPT, _INT, _LEGS = "number", "number or empty", "whole number", "JSON list of legs"
#: the columns the report reads, and what each must hold
SCHEMA = {
    "trips.csv": {"status": str, "realised_modes": str, "planned_travel_time_s": _OPT,
                  "realised_travel_time_s": _OPT, "replans": _INT, "planned_legs": _LEGS,
                  "realised_legs": _LEGS},
    "hub_series.csv": {"time_s": _NUM, "hub": str, "mode": str, "stock": _INT, "held": _INT,
                       "docks": _INT, "pickups": _INT, "stockouts": _INT, "full_docks": _INT},
    "hubs.csv": {"hub": str, "name": str, "lon": _OPT, "lat": _OPT},
    "rebalancing.csv": {"time_s": _NUM, "from": str, "to": str, "mode": str, "count": _INT,
                        "distance_m": _NUM},
}


def _rows(path: Path) -> list[dict]:
    """The rows of one of the run's tables, every column the report reads checked (an
    :class:`InputError` naming the file, line, column and value)."""
    cols, rows = read_csv(path, InputError, "run output (trips, hub series, hubs)")
    schema = SCHEMA[path.name]
    missing = [c for c in schema if c not in cols]
    if missing:
        raise InputError(f"is not a run's {path.name}: no column {missing[0]!r}", file=path,
                         field="header", value=cols)
    if not rows and path.name != "trips.csv":
        raise InputError("has a header and no rows (did the run stop before its first "
                         "reading?)", file=path, field="rows", value=0)
    for n, row in enumerate(rows, start=2):
        for col, kind in schema.items():
            _check_value(row.get(col), kind, path, f"line {n}: {col}")
    return rows


def _check_value(text, kind, path, where) -> None:
    text = "" if text is None else text
    ok = True
    if kind in (_NUM, _OPT):
        if text == "" and kind == _OPT:
            return
        try:
            ok = np.isfinite(float(text))
        except ValueError:
            ok = False
    elif kind == _INT:
        ok = text.strip().lstrip("-").isdigit()
    elif kind == _LEGS:
        try:
            legs = json.loads(text)
        except ValueError:
            legs = None
        ok = isinstance(legs, list) and all(
            isinstance(g, dict) and isinstance(g.get("mode"), str) for g in legs)
        if ok and "planned" in where:
            ok = all(isinstance(g.get("time_s"), (int, float)) for g in legs)
        if ok and "realised" in where:
            ok = all(isinstance(g.get("start_s"), (int, float)) and
                     isinstance(g.get("end_s"), (int, float)) for g in legs)
    if not ok:
        raise InputError(f"must be a {kind}", file=path, field=where,
                         value=text if len(text) <= 80 else text[:77] + "...")


def write_report(folder: str | Path) -> tuple[list[Path], str]:
    """(files written, a note) for the run whose ledger is in ``folder``."""
    from ._extras import need

    need("plots", "the run report")
    from matplotlib.figure import Figure  # no pyplot: no backend or global state is set

    from .outputs import atomic

    folder = Path(folder)
    trips = _rows(folder / "trips.csv")
    series = _rows(folder / "hub_series.csv")
    hubs = _rows(folder / "hubs.csv")
    out = folder / "report"
    out.mkdir(exist_ok=True)
    files = []

    def save(fig, name):
        fig.tight_layout()
        path = out / name
        with atomic(path, "wb") as fh:
            fig.savefig(fh, format="png")
        files.append(path)

    by_slot: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in series:
        by_slot[(r["hub"], r["mode"])].append(r)
    pickups: Counter = Counter()
    stockout_min: Counter = Counter()
    for r in hub_stockouts(series):
        pickups[r["hub"]] += r["pickups"]
        stockout_min[r["hub"]] += r["stockout_minutes"]
    modes = sorted({m for _, m in by_slot})

    fig, axes = subplots(Figure, len(modes), 1, figsize=(7.5, 2.4 * len(modes) + 0.6), dpi=100,
                             squeeze=False)
    for ax, mode in zip(axes[:, 0], modes, strict=True):
        ranked = sorted((int(rs[-1]["pickups"]), hub) for (hub, m), rs in by_slot.items()
                        if m == mode)
        for _, hub in ranked[::-1][:6]:  # the mode's busiest hubs
            rs = by_slot[(hub, mode)]
            ax.step([float(r["time_s"]) / 60 for r in rs], [int(r["stock"]) for r in rs],
                    where="post", label=hub)
        ax.set_ylabel(f"{mode} stock")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=3)
    axes[-1, 0].set_xlabel("simulated time (min)")
    axes[0, 0].set_title("stock at the busiest hubs", fontsize=9)
    save(fig, "stock_busiest_hubs.png")

    hub_order = [h["hub"] for h in hubs]
    times = sorted({float(r["time_s"]) for r in series})
    fig, axes = subplots(Figure, 1, len(modes), figsize=(4 * len(modes), 5.5), dpi=100,
                             squeeze=False)
    for ax, mode in zip(axes[0], modes, strict=True):
        grid = np.full((len(hub_order), len(times)), np.nan)
        col = {t: j for j, t in enumerate(times)}
        row = {h: i for i, h in enumerate(hub_order)}
        for r in series:
            if r["mode"] == mode and r["hub"] in row:
                docks = max(int(r["docks"]), 1)
                grid[row[r["hub"]], col[float(r["time_s"])]] = int(r["stock"]) / docks
        im = ax.imshow(grid, aspect="auto", cmap="viridis", vmin=0, vmax=1,
                       extent=(times[0] / 60, times[-1] / 60, len(hub_order), 0))
        ax.set_title(f"{mode}: stock / docks", fontsize=9)
        ax.set_xlabel("simulated time (min)")
        ax.set_ylabel("hub")
        ticks, names = hub_ticks(hub_order)
        ax.set_yticks(ticks, names, fontsize=6 if len(hub_order) > 20 else 8)
    fig.colorbar(im, ax=axes[0, -1], fraction=0.05)
    save(fig, "stock_heatmap.png")

    so: Counter = Counter()
    fd: Counter = Counter()
    for (hub, _), rs in by_slot.items():
        so[hub] += int(rs[-1]["stockouts"])
        fd[hub] += int(rs[-1]["full_docks"])
    worst = sorted(set(so) | set(fd), key=lambda h: -(so[h] + fd[h]))[:25]
    fig, ax = subplots(Figure, figsize=(8, 3.6), dpi=100)
    x = np.arange(len(worst))
    ax.bar(x - 0.2, [so[h] for h in worst], 0.4, label="stock-outs")
    ax.bar(x + 0.2, [fd[h] for h in worst], 0.4, label="full docks")
    ax.set_xticks(x, worst, rotation=90, fontsize=7)
    ax.legend(fontsize=8)
    ax.set_title("stock-outs and full docks by hub (the 25 with most)", fontsize=9)
    save(fig, "stockouts_full_docks.png")

    done = [t for t in trips if t["status"] == "completed"]
    combos = Counter(mode_combination(t["realised_modes"].split()) for t in done)
    fig, ax = subplots(Figure, figsize=(7, 3.4), dpi=100)
    names = [c for c, _ in combos.most_common()]
    ax.barh(names[::-1], [combos[c] / max(len(done), 1) for c in names[::-1]])
    ax.set_xlabel("share of completed journeys")
    ax.set_title("journeys by mode combination", fontsize=9)
    save(fig, "mode_combinations.png")

    planned = np.sort([float(t["planned_travel_time_s"]) / 60 for t in done
                       if t["planned_travel_time_s"]])
    realised = np.sort([float(t["realised_travel_time_s"]) / 60 for t in done])
    fig, ax = subplots(Figure, figsize=(6, 3.6), dpi=100)
    for vals, label in ((planned, "planned"), (realised, "realised")):
        if len(vals):
            ax.plot(vals, np.arange(1, len(vals) + 1) / len(vals), label=label)
    ax.set_xlabel("travel time (min)")
    ax.set_ylabel("share of completed journeys")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("planned and realised travel time", fontsize=9)
    save(fig, "travel_time_cdf.png")

    records = []
    for n, t in enumerate(trips, start=2):
        try:
            records.append(FinalRecord.from_row(t))
        except ValueError as exc:
            raise InputError(f"is not a run's trips.csv: {exc}", file=folder / "trips.csv",
                             field=f"line {n}") from None
    per, journeys = leg_times(records, planned_with(folder) or mode_params())
    labels = [m for m in Mode if per[m]]
    fig, axes = subplots(Figure, 1, max(len(labels), 1), figsize=(3.2 * max(len(labels), 1), 3.4),
                         dpi=100, squeeze=False)
    for ax, m in zip(axes[0], labels, strict=False):
        pl, re_ = (np.array([p[k] for p in per[m]]) / 60 for k in (0, 1))
        ax.scatter(pl, re_, s=4, alpha=0.4)
        top = float(max(pl.max(), re_.max()))
        ax.plot([0, top], [0, top], color="grey", lw=0.8)
        ax.set_title(f"{m.value}: {len(pl)} legs", fontsize=9)
        ax.set_xlabel("planned (min)")
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("realised (min)")
    save(fig, "realised_against_planned.png")
    rows = [{"what": m.value, "legs": len(per[m]), **_ratio(per[m])} for m in Mode] + \
        [{"what": "journey", "legs": len(journeys), **_ratio(journeys)}]
    path = out / "fidelity.csv"
    with atomic(path, newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    files.append(path)

    if (folder / "rebalancing.csv").is_file():
        save(_van_plot(_rows(folder / "rebalancing.csv"), Figure), "rebalancing.png")

    note = ""
    net = _run_net(folder)
    if net is not None:
        files.append(write_map(out / "map.html", hubs, series, pickups, stockout_min, net,
                               edge_rides(trips, net)))
    elif hubs and all(h["lon"] not in ("", None) for h in hubs):
        files.append(write_map(out / "map.html", hubs, series, pickups, stockout_min))
        note = "the run's net was not found: the map has hubs and no streets"
    else:
        note = "the run's net was not found and the hubs have no lon/lat: plots only, no map"
    return files, note


def _run_net(folder: Path):
    """The net the run ran on (summary.json's ``net``), or None where it is gone."""
    try:
        path = json.loads((folder / "summary.json").read_text()).get("net") or ""
    except (OSError, ValueError, AttributeError):
        return None
    if not path or not Path(path).is_file():
        return None
    from .network import Network

    try:
        return Network(path)
    except EhubsimError:
        return None


def hub_ticks(hubs: list[str], most: int = 40) -> tuple[list[float], list[str]]:
    """Row centres and labels of a hub x time heat map: the hubs' ids, every one up to
    ``most`` hubs, else evenly spaced ones."""
    step = max(1, -(-len(hubs) // most))
    rows = list(range(0, len(hubs), step))
    return [r + 0.5 for r in rows], [hubs[r] for r in rows]


def _van_plot(moves: list[dict], figure):
    """The vans' drives: vehicles delivered over time per mode, and what each hub gave and
    received (the 25 hubs with most moved)."""
    fig, (ax1, ax2) = subplots(figure, 1, 2, figsize=(11, 3.6), dpi=100)
    loaded = [m for m in moves if int(m["count"]) > 0]
    for mode in sorted({m["mode"] for m in loaded}):
        pts = sorted((float(m["time_s"]) / 60, int(m["count"])) for m in loaded
                     if m["mode"] == mode)
        ax1.step([0.0] + [t for t, _ in pts], np.cumsum([0] + [n for _, n in pts]),
                 where="post", label=mode)
    km = sum(float(m["distance_m"]) for m in moves) / 1e3
    ax1.set_title(f"vehicles delivered by vans ({len(moves)} drives, {km:.1f} van-km)",
                  fontsize=9)
    ax1.set_xlabel("simulated time (min)")
    ax1.grid(alpha=0.3)
    if loaded:
        ax1.legend(fontsize=8)
    gave: Counter = Counter()
    got: Counter = Counter()
    for m in loaded:
        gave[m["from"]] += int(m["count"])
        got[m["to"]] += int(m["count"])
    busiest = sorted(set(gave) | set(got), key=lambda h: (-(gave[h] + got[h]), h))[:25]
    x = np.arange(len(busiest))
    ax2.bar(x - 0.2, [gave[h] for h in busiest], 0.4, label="taken away")
    ax2.bar(x + 0.2, [got[h] for h in busiest], 0.4, label="brought")
    ax2.set_xticks(x, busiest, rotation=90, fontsize=7)
    ax2.set_title("vehicles vans took from and brought to each hub", fontsize=9)
    ax2.legend(fontsize=8)
    return fig


def _ratio(pairs: list[tuple[float, float]]) -> dict:
    r = Ratio.of([b / a for a, b in pairs])
    return {"median_realised_over_planned": r.median, "p90_realised_over_planned": r.p90}


def write_map(path: Path, hubs, series, pickups, stockout_min, net=None,
              street_rides=None) -> Path:
    """A self-contained Leaflet page of a run: the net's streets (one line per edge, from the
    SUMO net: no tiles needed), the rides along the streets of their routes (width: rides on
    that edge), one circle marker per hub (size: pickups, colour: stock-out minutes). A net
    without a projection is drawn in its own x/y metres."""
    geo = net.has_geo if net is not None else all(h["lon"] not in ("", None) for h in hubs)
    place = map_point(net) if net is not None else None

    last = {}
    for r in series:
        last[(r["hub"], r["mode"])] = r
    worst = max(stockout_min.values(), default=0) or 1.0
    top = max(pickups.values(), default=0) or 1
    points = []
    for h in hubs:
        stock = [html.escape(f"{m}: {r['stock']}/{r['docks']}")
                 for (hid, m), r in sorted(last.items()) if hid == h["hub"]]
        out_min = round(stockout_min.get(h["hub"], 0.0), 1)
        if place is not None:
            lat, lon = place(float(h["x"]), float(h["y"]))
        else:
            lat, lon = float(h["lat"]), float(h["lon"])
        points.append({"id": h["hub"], "lat": lat, "lon": lon,
                       "r": 4 + 14 * (pickups.get(h["hub"], 0) / top) ** 0.5,
                       "color": _ramp(stockout_min.get(h["hub"], 0.0) / worst),
                       "popup": "<br>".join([f"<b>{html.escape(h['name'] or h['hub'])}</b> "
                                             f"({html.escape(h['hub'])})",
                                             f"pickups: {pickups.get(h['hub'], 0)}",
                                             f"stock-out minutes: {out_min}", *stock])})
    streets, rides = [], []
    if net is not None:
        streets = street_lines(net)
        counts = street_rides or Counter()
        most = max(counts.values(), default=1)
        rides = [{"e": e, "n": n, "w": 1.5 + 7 * (n / most) ** 0.5, "id": net.edge_ids[e]}
                 for e, n in sorted(counts.items())]
    legend = ("circle size: pickups<br>colour: blue none &rarr; red most stock-out minutes"
              + ("<br>orange: rides on each street (width: how many)" if net is not None
                 else ""))
    return leaflet_page(path, "hubs and rides", points, legend, streets=streets, rides=rides,
                        geo=geo)


def map_point(net):
    """Net x/y -> Leaflet's [lat, lng]: lon/lat on a net with a projection, else the net's own
    metres (a map in ``L.CRS.Simple``)."""
    if net.has_geo:
        def geo(x: float, y: float) -> list[float]:
            lon, lat = net.xy_to_lonlat(x, y)
            return [round(lat, 6), round(lon, 6)]
        return geo
    return lambda x, y: [round(float(y), 1), round(float(x), 1)]


def street_lines(net) -> list[list[list[float]]]:
    """Every edge's shape as a map line (see :func:`map_point`)."""
    place = map_point(net)
    return [[place(float(x), float(y)) for x, y in net.edge_shape(e)]
            for e in range(net.n_edges)]


def edge_rides(trips: list[dict], net) -> Counter:
    """Rides per edge of ``net``: the streets of the vehicle legs that completed journeys
    rode (each planned ride leg that the realised journey rode, same mode and hubs)."""
    counts: Counter = Counter()
    for t in trips:
        if t["status"] != "completed":
            continue
        ridden = {(r["mode"], r.get("from_hub"), r.get("to_hub"))
                  for r in json.loads(t["realised_legs"]) if r["mode"] != "walk"}
        for leg in json.loads(t["planned_legs"]):
            if leg["mode"] == "walk" or (leg["mode"], leg.get("from_hub"),
                                         leg.get("to_hub")) not in ridden:
                continue
            for eid in leg.get("edges") or ():
                e = net.edge_index.get(eid)
                if e is not None:
                    counts[e] += 1
    return counts


def _ramp(share: float) -> str:
    """Blue (0) to red (1)."""
    share = min(max(share, 0.0), 1.0)
    return f"rgb({int(40 + 215 * share)},{int(160 - 120 * share)},{int(220 - 200 * share)})"


def leaflet_page(path: Path, title: str, points, legend: str, *, streets=(), rides=(),
                 geo: bool = True) -> Path:
    """A self-contained Leaflet page (the library inlined, works offline): circle markers
    ``points`` (lat, lon, r, color, popup HTML) over the net's ``streets`` (one polyline each,
    [lat, lon] points) and ``rides`` (e: its street's index, n: rides, w: width, id: edge,
    drawn on that street's points). With ``geo``
    the OSM tiles are laid under it when online; without, the map is in x/y metres
    (lat = y, lng = x). The page sets its title to the number of markers drawn, and its
    body's data-streets / data-rides to the street and ride lines drawn."""
    data = script_json({"hubs": points, "streets": list(streets), "rides": list(rides)})
    css = (LEAFLET / "leaflet.css").read_text()
    js = (LEAFLET / "leaflet.js").read_text()
    crs = "" if geo else "crs: L.CRS.Simple, minZoom: -8"
    tiles = """L.tileLayer("https://tile.openstreetmap.org/{z}/{x}/{y}.png", {maxZoom: 19,
  attribution: "&copy; OpenStreetMap contributors"}).addTo(map);""" if geo else ""
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>ehubsim: {html.escape(title)}</title>
<style>{css}</style>
<style>html, body, #map {{ height: 100%; margin: 0; }}
#map {{ background: #f4f4f1; }}
.legend {{ background: white; padding: 6px 8px; font: 12px sans-serif; }}</style>
</head><body><div id="map"></div>
<script>{js}</script>
<script>
const DATA = {data};
const map = L.map("map", {{{crs}}});
{tiles}
// the view first: a polyline added to a map without one cannot be clipped (Leaflet 1.9)
const bounds = L.latLngBounds(DATA.hubs.map((h) => [h.lat, h.lon]).concat(...DATA.streets));
map.fitBounds(bounds.pad(0.05));
const streets = L.featureGroup();
for (const c of DATA.streets) {{
  L.polyline(c, {{color: "#8a8a8a", weight: 1, opacity: 0.8, className: "ehub-street",
    interactive: false}}).addTo(streets);
}}
streets.addTo(map);
const rides = L.featureGroup();
for (const f of DATA.rides) {{
  L.polyline(DATA.streets[f.e], {{color: "#e8730c", weight: f.w, opacity: 0.75,
    className: "ehub-ride"}})
    .bindTooltip(f.n + " rides on " + f.id).addTo(rides);
}}
rides.addTo(map);
const markers = [];
for (const h of DATA.hubs) {{
  const m = L.circleMarker([h.lat, h.lon], {{radius: h.r, color: "#222", weight: 1,
    fillColor: h.color, fillOpacity: 0.85, className: "ehub-hub"}});
  m.bindPopup(h.popup);
  m.addTo(map);
  markers.push(m);
}}
const legend = L.control({{position: "bottomright"}});
legend.onAdd = () => {{
  const d = L.DomUtil.create("div", "legend");
  d.innerHTML = {script_json(legend)};
  return d;
}};
legend.addTo(map);
document.body.dataset.streets = streets.getLayers().length;
document.body.dataset.rides = rides.getLayers().length;
document.title = "ehubsim: " + markers.length + " hubs";
</script></body></html>
"""
    from .outputs import write_text

    return write_text(path, page)


def script_json(value) -> str:
    """JSON that is safe inside an HTML ``<script>`` block: ``<``, ``>`` and ``&`` escaped
    (no ``</script>`` or ``<!--`` can end or change the block), and U+2028 / U+2029 too."""
    return (json.dumps(value).replace("<", "\\u003c").replace(">", "\\u003e")
            .replace("&", "\\u0026").replace("\u2028", "\\u2028")
            .replace("\u2029", "\\u2029"))


def subplots(figure, nrows=1, ncols=1, *, figsize, dpi=100, squeeze=True):
    """``pyplot.subplots`` on a bare :class:`~matplotlib.figure.Figure` (rendered by Agg when
    saved), so that a report changes no matplotlib setting of the program calling it."""
    fig = figure(figsize=figsize, dpi=dpi)
    return fig, fig.subplots(nrows, ncols, squeeze=squeeze)

"""Evaluating one cell of a study for one seed: a static routing of every O-D pair against a
snapshot of the layout, or a closed-loop run. Plain functions of plain data, so that a Dask
worker (or this process) can run them; networks and O-D files are read once per process."""

from __future__ import annotations

import copy
import csv
import dataclasses
import logging
import math
import time
from collections import Counter
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import yaml

from .._files import read_yaml
from ..demand import read_od
from ..errors import LayoutError
from ..hubs import HubState, parse_hubs
from ..journey import Status
from ..ledger import hub_stockouts, mode_combination
from ..modes import VEHICLE_MODES, Mode, mode_params
from ..network import Network
from ..policies import NUMERIC as POLICY_FACTORS
from ..preferences import Preferences, load_profile
from ..routing import make_router
from ..scenario import Profile, Rate, load_scenario
from .spec import COMBOS

_NETS: dict[tuple[str, str], Network] = {}
_ODS: dict[tuple[str, str], list] = {}
_SPEEDS: dict[tuple[str, float], dict[str, float]] = {}


def network(path: Path, handling_s: float | str | Mapping | None = None) -> Network:
    """The network of ``path``, read once per process and handling level (live speeds reset to
    free flow); ``handling_s``: seconds to unlock and to dock a vehicle (every vehicle mode, or
    ``{mode: s}``), else the modes' defaults."""
    key = (str(path), repr(handling_s))
    if key not in _NETS:
        params = mode_params()
        if handling_s not in (None, "default"):
            given = handling_s if isinstance(handling_s, Mapping) else \
                {m.value: handling_s for m in VEHICLE_MODES}
            for m in VEHICLE_MODES:
                if m.value in given:
                    t = float(given[m.value])
                    params[m] = dataclasses.replace(params[m], pickup_s=t, dropoff_s=t)
        _NETS[key] = Network(path, params)
    net = _NETS[key]
    net.reset_speeds()  # free flow
    return net


# --------------------------------------------------------------------- layouts
def layout_doc(path: Path, levels: Mapping, net: Network) -> dict:
    """The layout of ``path`` with the cell's ``modes``, ``fleet_scale`` and ``soc`` applied."""
    doc = read_yaml(path, LayoutError, "hub layout")
    doc = copy.deepcopy(dict(doc))
    entries = doc.get("hubs") or []
    modes = levels.get("modes")
    if modes is not None:
        want = [m.value for m in VEHICLE_MODES] if modes == "all" else list(modes)
        kept = []
        for entry in entries:
            have = dict(entry.get("modes") or {})
            template = max(have.values(), key=lambda s: s.get("docks", 0)) if have else None
            new = {}
            for m in want:
                if m in have:
                    new[m] = have[m]
                elif template is not None and _edge_allows(net, entry, Mode(m)):
                    soc = template.get("soc", 1.0)
                    new[m] = {"vehicles": template["vehicles"], "docks": template["docks"],
                              "soc": soc if not isinstance(soc, list) else max(soc, default=1)}
            if new:
                kept.append(_keep_shared({**entry, "modes": new}))
        doc["hubs"] = entries = kept
    scale = levels.get("fleet_scale")
    soc = levels.get("soc")
    chargers = levels.get("chargers")
    for entry in entries:
        caps = _fair_caps(entry)
        for m, spec in entry["modes"].items():
            if scale is not None:
                n = min(caps.get(str(m), int(spec["docks"])), round(spec["vehicles"] * scale))
                given = spec.get("soc", 1.0)
                if isinstance(given, list):
                    given = [given[i % len(given)] for i in range(n)] if given else 1.0
                spec["vehicles"], spec["soc"] = n, given
            if soc is not None:
                value = soc.get(m) if isinstance(soc, Mapping) else soc
                if value is not None:
                    spec["soc"] = float(value)
            if chargers is not None:
                spec["chargers"] = int(chargers)
    return doc


def _keep_shared(entry: dict) -> dict:
    """Shared docks of the modes a cell keeps; a group left with one mode gives it its docks."""
    groups = entry.get("shared_docks")
    if not groups:
        return entry
    out = []
    for g in groups if isinstance(groups, list) else [groups]:
        names = [m for m in g["modes"] if m in entry["modes"]]
        if len(names) >= 2:
            out.append({"modes": names, "docks": g["docks"]})
        elif names:
            spec = entry["modes"][names[0]] = dict(entry["modes"][names[0]])
            spec["docks"] = int(spec["docks"]) + int(g["docks"])
    entry = {k: v for k, v in entry.items() if k != "shared_docks"}
    return {**entry, "shared_docks": out} if out else entry


def _fair_caps(entry) -> dict[str, int]:
    """Per mode of a layout entry: its own docks and its even part of the shared ones, the most
    a scaled fleet may put there (so that a group's shared docks are never overfilled)."""
    from ..hubs import split_shared

    caps = {str(m): int(spec.get("docks", 0)) for m, spec in (entry.get("modes") or {}).items()
            if isinstance(spec, Mapping)}
    groups = entry.get("shared_docks") or []
    for g in groups if isinstance(groups, list) else [groups]:
        if not isinstance(g, Mapping):
            continue
        names = sorted(str(m) for m in g.get("modes") or [])
        for name, extra in zip(names, split_shared(int(g.get("docks", 0)), len(names) or 1),
                               strict=False):
            if name in caps:
                caps[name] += extra
    return caps


def _edge_allows(net: Network, entry, mode: Mode) -> bool:
    """Whether a hub's street takes ``mode`` (a hub given by coordinates snaps to one that
    does)."""
    if "edge" not in entry:
        return True
    idx = net.index_of(str(entry["edge"]))
    return idx is not None and bool(net.allows[mode][idx] and net.main_component[mode][idx])


# ---------------------------------------------------------------------- static
def preferences(base_profile: Path | None, levels: Mapping) -> Preferences:
    prefs = load_profile(levels["profile"]) if levels.get("profile") else (
        load_profile(base_profile) if base_profile else Preferences())
    alpha = {m.value: v for m, v in prefs.alpha.items()}
    alpha.update(levels.get("alpha") or {})
    ban = levels["ban"] if levels.get("ban") is not None else [m.value for m in prefs.banned]
    tmax = levels.get("max_transitions", prefs.max_transitions)
    return Preferences.build(alpha=alpha, ban=ban, max_transitions=tmax)


def snapshot_speeds(sumocfg: str, at_s: float, seed: int = 0) -> dict[str, float]:
    """SUMO's last-step mean speed of every edge at ``at_s`` of a configuration's traffic
    (run headless in this process with libsumo; kept for the process)."""
    key = (sumocfg, at_s)
    if key not in _SPEEDS:
        import libsumo

        from .. import sumo_bridge as bridge

        libsumo.start([bridge.sumo_binary(), "-c", sumocfg, "--end", str(at_s), "--seed",
                       str(seed), "--no-step-log", "true", "--no-warnings", "true"])
        try:
            while libsumo.simulation.getTime() < at_s:
                libsumo.simulationStep()
            get = libsumo.edge.getLastStepMeanSpeed
            _SPEEDS[key] = {e: get(e) for e in libsumo.edge.getIDList() if not e.startswith(":")}
        finally:
            libsumo.close()
    return _SPEEDS[key]


def evaluate_static(base: Mapping, levels: Mapping, seed: int) -> tuple[dict, dict, list]:
    """Route every O-D pair (or ``base.sample`` of them, drawn by the seed) against the cell's
    layout; returns (metrics, timings, per-hub rows)."""
    net = network(base["net"], levels.get("handling_s"))
    speeds = levels.get("speeds")
    if isinstance(speeds, Mapping):
        net.update_speeds(snapshot_speeds(speeds["sumocfg"], speeds["at_s"]))
    key = (str(base["net"]), str(base["od"]))
    if key not in _ODS:
        _ODS[key] = [p for p in read_od(base["od"], net) if p.valid]
    pairs = _ODS[key]
    if base.get("sample") and base["sample"] < len(pairs):
        rng = np.random.default_rng(seed)
        pairs = [pairs[i] for i in sorted(rng.choice(len(pairs), base["sample"],
                                                     replace=False))]
    doc = layout_doc(Path(levels["layout"]), levels, net)
    hubs = parse_hubs(doc["hubs"], net, file=levels["layout"],
                      snap_limit_m=doc.get("snap_limit_m"))
    prefs = preferences(base.get("profile"), levels)
    algorithm = levels.get("algorithm", "exact")
    t0 = time.perf_counter()
    router = make_router(net, HubState(hubs, net.params), algorithm=algorithm,
                         solver=levels.get("solver", "highs"), prune=levels.get("prune", True))
    precompute_s = time.perf_counter() - t0
    try:
        journeys = [router.route(p.origin, p.destination, prefs) for p in pairs]
        exact = journeys
        if not router.exact:
            ref = make_router(net, HubState(hubs, net.params), algorithm="exact")
            exact = [ref.route(p.origin, p.destination, prefs) for p in pairs]
            ref.close()
    finally:
        router.close()
    metrics = journey_metrics(journeys, exact, hubs)
    metrics["hubs"] = len(hubs)
    solve = np.array([j.solve_ms for j in journeys])
    # the quantiles draw a box plot; "with precompute": each query also paying the router's
    # per-layout set-up (the hub tables), as a method that builds it per query would
    timings = {"precompute_s": round(precompute_s, 4),
               **{f"solve_ms_{name}": round(float(np.percentile(solve, q)), 4)
                  for name, q in (("p5", 5), ("q1", 25), ("median", 50), ("q3", 75),
                                  ("p90", 90), ("p95", 95), ("p99", 99))},
               "solve_ms_mean": round(float(solve.mean()), 4),
               "with_precompute_ms_median": round(float(np.median(solve))
                                                  + precompute_s * 1e3, 4)}
    if not router.exact:
        timings["exact_solve_ms_median"] = round(float(np.median([j.solve_ms
                                                                  for j in exact])), 4)
    pickups = Counter(leg.from_hub for j in journeys if j.ok for leg in j.legs
                      if leg.mode.is_vehicle)
    hub_rows = [{"hub": h.id, "pickups": pickups.get(h.id, 0)} for h in hubs]
    return metrics, timings, hub_rows


def journey_metrics(journeys, exact, hubs) -> dict:
    n = len(journeys)
    ok = [j for j in journeys if j.ok]
    out = {"pairs": n, "journeys": len(ok),
           "no_journey_share": _r(sum(j.status is Status.NO_JOURNEY for j in journeys) / n)
           if n else None,
           # pairs where the solver stopped at its time limit: no journey, not in the means
           "time_limit_hits": sum(j.status is Status.TIME_LIMIT for j in journeys),
           # a heuristic's search found nothing and walking only was returned
           "share_no_path": _r(sum(j.fallback for j in journeys) / n) if n else None,
           # journeys that leave a vehicle at the destination (``paper`` as published)
           "share_off_hub": _r(sum(j.legs[-1].mode.is_vehicle for j in ok) / len(ok))
           if ok else None}
    costs = np.array([j.cost for j in ok])
    times = np.array([j.travel_time_s for j in ok])
    out["cost_mean"] = _r(costs.mean()) if ok else None
    out["cost_median"] = _r(np.median(costs)) if ok else None
    out["travel_time_mean_s"] = _r(times.mean()) if ok else None
    out["travel_time_median_s"] = _r(np.median(times)) if ok else None
    out["transitions_mean"] = _r(np.mean([j.transitions for j in ok])) if ok else None
    combos = Counter(mode_combination(j.modes) for j in ok)
    for c in COMBOS:
        out[f"share_{_slug(c)}"] = _r(combos.get(c, 0) / len(ok)) if ok else None
    for m in VEHICLE_MODES:
        out[f"use_{m.value}"] = _r(sum(m in j.modes for j in ok) / len(ok)) if ok else None
    if exact is not journeys:
        both = [(j, e) for j, e in zip(journeys, exact, strict=True) if e.ok]
        miss = [j for j, e in both if not j.ok or j.cost > e.cost * (1 + 1e-6) + 1e-6]
        gaps = [(j.cost - e.cost) / e.cost for j, e in both if j.ok and e.cost > 0]
        out["miss_rate"] = _r(len(miss) / len(both)) if both else None
        out["mean_gap"] = _r(float(np.mean(gaps))) if gaps else None
        out["exact_cost_mean"] = _r(np.mean([e.cost for _, e in both])) if both else None
    return out


def _slug(text: str) -> str:
    return text.replace(" + ", "_").replace(" ", "_")


def _r(x, nd=6):
    return None if x is None or not math.isfinite(float(x)) else round(float(x), nd)


# ---------------------------------------------------------------- closed loop
def closed_scenario(scenario_path: Path, levels: Mapping, seed: int, out: Path):
    """The base scenario with the cell's levels applied, writing its ledger under ``out``."""
    sc = load_scenario(scenario_path)
    out.mkdir(parents=True, exist_ok=True)
    changes: dict = {"seed": int(seed), "output": out / "ledger"}
    hub_file = Path(levels.get("layout", sc.hubs))
    if any(k in levels for k in ("modes", "fleet_scale", "soc", "chargers")):
        net = network(sc.net_file)
        doc = layout_doc(hub_file, levels, net)
        hub_file = out / "layout.yaml"
        hub_file.write_text(yaml.safe_dump(doc, sort_keys=False))
    changes["hubs"] = hub_file.resolve()
    if "algorithm" in levels:
        from ..routing import Algorithm

        changes["algorithm"] = Algorithm(levels["algorithm"])
    if "solver" in levels:
        from ..routing import Solver

        changes["solver"] = Solver(levels["solver"])
    if "prune" in levels:
        changes["prune"] = levels["prune"]
    if "calibration" in levels:
        from ..calibrate import apply, load

        changes["params"] = apply(sc.params, load(levels["calibration"]))
        changes["calibration"] = Path(levels["calibration"])
    policy = {k: v for k, v in levels.items() if k in POLICY_FACTORS}
    if "reservation" in levels:
        r = levels["reservation"]
        policy["reservation"] = {m: (r if isinstance(r, str) else
                                     r.get(m.value, sc.policies.reservation[m]))
                                 for m in VEHICLE_MODES}
    if "vans" in levels or "strategy" in levels:
        from ..rebalancing import Rebalancing

        reb = sc.policies.rebalancing or Rebalancing()
        if levels.get("vans") == 0 or levels.get("strategy") == "none":
            policy["rebalancing"] = None
        else:
            policy["rebalancing"] = dataclasses.replace(
                reb, vans=levels.get("vans", reb.vans),
                strategy=levels.get("strategy", reb.strategy))
    if "availability" in levels:
        changes["availability"] = levels["availability"]
    if policy:
        changes["policies"] = sc.policies.replace(**policy)
    if "demand_scale" in levels:
        if sc.trips is not None:
            from ..errors import StudyError

            raise StudyError("demand_scale needs a scenario with rates, not a trips file",
                             file=scenario_path, field="demand", value=str(sc.trips))
        changes["rates"] = tuple(Rate(r.begin_s, r.end_s, r.per_hour * levels["demand_scale"])
                                 for r in sc.rates)
    if any(k in levels for k in ("profile", "alpha", "ban", "max_transitions")):
        profiles = sc.profiles
        if levels.get("profile"):
            profiles = (Profile(Path(levels["profile"]).stem, 1.0,
                                load_profile(levels["profile"])),)
        new = []
        for p in profiles:
            alpha = {m.value: v for m, v in p.prefs.alpha.items()}
            alpha.update(levels.get("alpha") or {})
            ban = levels["ban"] if levels.get("ban") is not None else \
                [m.value for m in p.prefs.banned]
            tmax = levels.get("max_transitions", p.prefs.max_transitions)
            new.append(Profile(p.name, p.share, Preferences.build(alpha=alpha, ban=ban,
                                                                  max_transitions=tmax),
                               p.max_stockouts))
        changes["profiles"] = tuple(new)
    return dataclasses.replace(sc, **changes)


def evaluate_closed(base: Mapping, levels: Mapping, seed: int, out: Path
                    ) -> tuple[dict, dict, list]:
    """One closed-loop run of the cell; returns (metrics, timings, per-hub rows)."""
    from ..runner import run

    sc = closed_scenario(base["scenario"], levels, seed, out)
    runner_log = logging.getLogger("ehubsim.runner")
    level = runner_log.level
    runner_log.setLevel(logging.ERROR)  # a cell's warnings are its summary's, not the console's
    try:
        result = run(sc)
    finally:
        runner_log.setLevel(level)
    s = result.summary
    done = s.completed
    metrics = {"travellers": s.travellers, "completed": done,
               "completion_rate": s.completion_rate, "failed": s.failed,
               "teleported": s.teleported,
               "planned_time_median_s": s.planned_travel_time_s.median,
               "realised_time_median_s": s.realised_travel_time_s.median,
               "planned_time_mean_s": s.planned_travel_time_s.mean,
               "realised_time_mean_s": s.realised_travel_time_s.mean,
               "replans": s.replans, "stockouts": s.stockouts,
               "full_docks": s.full_dock_events, "pickups": s.pickups,
               "walked_after_stockouts": s.walked_after_stockouts,
               "stockouts_expected_by_plan": s.stockouts_expected_by_plan,
               "van_km": s.rebalancing.van_km if s.rebalancing else 0.0,
               "vehicles_moved": sum(s.rebalancing.vehicles_moved.values())
               if s.rebalancing else 0}
    ratio = [r.realised_travel_time_s / r.planned_travel_time_s for r in result.records
             if r.completed and r.planned_travel_time_s and r.realised_travel_time_s is not None]
    metrics["realised_over_planned"] = _r(np.median(ratio)) if ratio else None
    for name, r in [*s.fidelity.by_mode().items(), ("journey", s.fidelity.journey)]:
        metrics[f"fidelity_{name}_median"] = r.median
        metrics[f"fidelity_{name}_p90"] = r.p90
    for m in VEHICLE_MODES:
        used = s.travellers_by_vehicle_mode.get(m.value)
        metrics[f"use_{m.value}"] = used.share if used else None
        metrics[f"energy_{m.value}_wh"] = s.energy_used_wh.get(m.value)
    for c in COMBOS:
        n = s.mode_combinations[c].travellers if c in s.mode_combinations else 0
        metrics[f"share_{_slug(c)}"] = _r(n / done) if done else None
    with (sc.output / "hub_series.csv").open(newline="") as fh:
        hub_rows = hub_stockouts(list(csv.DictReader(fh)))
    metrics["stockout_minutes"] = _r(sum(r["stockout_minutes"] for r in hub_rows), 2)
    timings = {"wall_s": s.wall_s, "sumo_step_s": s.sumo_step_s,
               "plugin_s": s.plugin_s, "router_median_ms": s.router_ms.median}
    return metrics, timings, hub_rows

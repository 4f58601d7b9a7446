"""Fleet sizing, the second stage after the sites: spread a vehicle budget over a layout's hubs
so that the closed loop runs out of vehicles as little as possible.

Round 0 spreads each mode's budget over the hubs offering it in proportion to their docks (or
keeps the layout's fleet). Every round is a closed-loop study of the current fleet (the study
runner: one run per seed, on Dask where there are several), which reads each hub's stock-outs
(travellers who found no vehicle there, and the minutes with none available; means over the
seeds) and spare vehicles (the fewest available during any run: vehicles nobody needed). Then
vehicles move, one at a time, from the hub without stock-outs with the most spare to the hub
with the most stock-outs per vehicle it has received this round (up to ``move_share`` of the
mode's fleet, never beyond the docks). The layout of the round with the
fewest stock-outs (then stock-out minutes) is the result.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Mapping
from pathlib import Path

from .._files import write_csv
from ..errors import InputError, OutputError
from ..hubs import Hub, HubMode, load_layout
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..outputs import write_text, write_together
from ..scenario import Scenario
from .files import write_layout
from .problem import PlacementError

log = logging.getLogger(__name__)


def parse_budget(text: str) -> dict[Mode, int]:
    """``ebike=300,escooter=200`` -> {mode: vehicles}."""
    out = {}
    for part in text.split(","):
        name, sep, value = part.strip().partition("=")
        try:
            mode, n = Mode(name.strip()), int(value)
        except ValueError:
            mode, n = None, -1
        if not sep or mode not in VEHICLE_MODES or n < 0:
            raise PlacementError("expected MODE=VEHICLES, comma-separated", field="--budget",
                                 value=part)
        out[mode] = n
    return out


def spread(hubs: list[Hub], budget: Mapping[Mode, int]) -> list[Hub]:
    """Each mode's budget over the hubs offering it, in proportion to docks (largest
    remainders; a mode's docks are its own and its even part of shared ones), fully charged;
    modes not in the budget keep their fleet."""
    out = list(hubs)
    for mode, n in budget.items():
        idx = [i for i, h in enumerate(hubs) if mode in h.modes]
        docks = sum(hubs[i].fair_capacity(mode) for i in idx)
        if n > docks:
            raise PlacementError(f"more {mode}s than the layout's {docks} docks",
                                 field="--budget", value=f"{mode}={n}")
        if not idx:
            raise PlacementError(f"no hub of the layout offers {mode}", field="--budget",
                                 value=f"{mode}={n}")
        share = [n * hubs[i].fair_capacity(mode) / docks for i in idx]
        got = [math.floor(s) for s in share]
        for j in sorted(range(len(idx)), key=lambda j: (got[j] - share[j], j))[:n - sum(got)]:
            got[j] += 1
        for i, v in zip(idx, got, strict=True):
            out[i] = _with_fleet(out[i], mode, [1.0] * v)
    for h in out:
        for mode in h.modes:
            if h.room(mode) < 0:  # modes kept beyond their part of shared docks
                raise PlacementError(f"hub {h.id}: its shared docks cannot hold the fleet",
                                     field="--budget", value=mode.value)
    return out


def _with_fleet(hub: Hub, mode: Mode, soc: list[float]) -> Hub:
    modes = dict(hub.modes)
    modes[mode] = HubMode(modes[mode].docks, tuple(soc), modes[mode].charge_power_w)
    return dataclasses.replace(hub, modes=modes)


def rebalance(hubs: list[Hub], stockouts: Mapping[tuple[str, str], tuple[float, float]],
              spare: Mapping[tuple[str, str], int], move_share: float) -> tuple[list[Hub], int]:
    """The fleet after one round's moves, and how many vehicles moved. ``stockouts``: (hub,
    mode) -> (travellers turned away, minutes without a vehicle), means over seeds."""
    hubs = list(hubs)
    index = {h.id: i for i, h in enumerate(hubs)}
    moved = 0
    for mode in VEHICLE_MODES:
        offering = [h for h in hubs if mode in h.modes]
        total = sum(h.modes[mode].vehicles for h in offering)
        limit = math.ceil(move_share * total)
        left = {h.id: spare.get((h.id, mode.value), 0) for h in offering}
        need = {h.id: stockouts.get((h.id, mode.value), (0, 0.0)) for h in offering}
        got = dict.fromkeys(need, 0)
        for _ in range(limit):
            receivers = [hid for hid in need if need[hid][0] > 0 and
                         hubs[index[hid]].room(mode) > 0]
            donors = [hid for hid in left if left[hid] > 0 and need[hid][0] == 0]
            if not receivers or not donors:
                break
            to = max(receivers, key=lambda h: (need[h][0] / (1 + got[h]), need[h][1], h))
            frm = max(donors, key=lambda h: (left[h], h))
            a, b = hubs[index[frm]], hubs[index[to]]
            soc = sorted(a.modes[mode].soc)
            hubs[index[frm]] = _with_fleet(a, mode, soc[:-1])
            hubs[index[to]] = _with_fleet(b, mode, [*b.modes[mode].soc, soc[-1]])
            left[frm] -= 1
            got[to] += 1
            moved += 1
    return hubs, moved


def size_fleet(scenario: Scenario, out: str | Path, *, budget: Mapping[Mode, int] | None = None,
               rounds: int = 4, move_share: float = 0.1, seeds: int = 1,
               scheduler: str | None = None, workers: int | None = None,
               progress=None) -> list[dict]:
    """Run ``rounds`` rounds (see the module); writes ``round_<n>/`` (the layout and its study),
    ``fleet.csv`` (one row per round and mode) and ``sized.yaml`` under ``out``. One seed is the
    scenario's own and runs in this process; more run on a Dask LocalCluster (or
    ``scheduler``)."""
    if isinstance(rounds, bool) or not isinstance(rounds, int) or not 1 <= rounds <= 100:
        raise PlacementError("must be a whole number in [1, 100]", field="--rounds",
                             value=rounds)
    if isinstance(seeds, bool) or not isinstance(seeds, int) or not 1 <= seeds <= 1000:
        raise PlacementError("must be a whole number in [1, 1000]", field="--seeds",
                             value=seeds)
    if not 0 < move_share <= 1:
        raise PlacementError("must be in (0, 1]", field="--move-share", value=move_share)
    from ..outputs import FolderLock, Outputs

    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError("is a file; give a folder", field="--out", value=str(out))
    plan = Outputs().inputs_from(scenario.inputs(), "scenario's input")
    for name in ("fleet.csv", "sized.yaml"):
        plan.file(out / name, "--out")
    for n in range(rounds):  # each round's layout, study file and study folder
        plan.tree(out / f"round_{n}", "--out")
    plan.check()
    with FolderLock(out, "ehubsim fleet", field="--out"):
        return _size_fleet(scenario, out, budget, rounds, move_share, seeds, scheduler,
                           workers, progress)


def _size_fleet(scenario, out, budget, rounds, move_share, seeds, scheduler, workers,
                progress) -> list[dict]:
    import yaml

    from ..study import load_study, run_study

    net = Network(scenario.net_file)
    hubs = load_layout(scenario.hubs, net)
    if budget:
        hubs = spread(hubs, budget)
    seed_list = [scenario.seed] if seeds == 1 else list(range(seeds))
    rows: list[dict] = []
    best: tuple[tuple[float, float], int, list[Hub]] | None = None
    for n in range(rounds):
        folder = out / f"round_{n}"
        layout = write_layout(folder / "layout.yaml", hubs, net,
                              f"ehubsim fleet: round {n} of {scenario.path.name}")
        spec = folder / "study.yaml"
        write_text(spec, yaml.safe_dump({
            "name": f"fleet round {n}", "kind": "closed-loop", "base": str(scenario.path),
            "factors": {"layout": [str(layout.resolve())]}, "seeds": seed_list,
            "output": str((folder / "study").resolve())}))
        done = run_study(load_study(spec), scheduler=scheduler, workers=workers,
                         serial=seeds == 1 and scheduler is None, progress=False)
        if done.failed:
            raise OutputError(f"round {n}: {len(done.failed)} runs failed: "
                              f"{done.failed[0]['error']}", file=folder / "study")
        per_hub: dict[tuple[str, str], list[dict]] = {}
        for record in done.records:
            for r in record["hubs"]:
                per_hub.setdefault((r["hub"], r["mode"]), []).append(r)
        stockouts = {key: (sum(r["stockouts"] for r in rs) / len(rs),
                           sum(r["stockout_minutes"] for r in rs) / len(rs))
                     for key, rs in per_hub.items()}
        spare = {key: min(r["min_available"] for r in rs) for key, rs in per_hub.items()}
        total = (sum(e for e, _ in stockouts.values()), sum(t for _, t in stockouts.values()))
        completion = [r["metrics"]["completion_rate"] for r in done.records]
        for mode in VEHICLE_MODES:
            if not any(mode in h.modes for h in hubs):
                continue
            mine = [v for (_, m), v in stockouts.items() if m == mode.value]
            rows.append({"round": n, "mode": mode.value,
                         "vehicles": sum(h.modes[mode].vehicles for h in hubs if mode in h.modes),
                         "stockouts": round(sum(e for e, _ in mine), 3),
                         "stockout_minutes": round(sum(t for _, t in mine), 2),
                         "hubs_with_stockouts": sum(1 for e, _ in mine if e > 0),
                         "completion_rate": round(sum(completion) / len(completion), 6),
                         "seeds": len(done.records)})
        if best is None or total < best[0]:
            best = (total, n, hubs)
        hubs, moved = rebalance(hubs, stockouts, spare, move_share)
        for r in rows:
            if r["round"] == n:
                r["moved_after"] = moved
        if progress:
            progress(f"round {n}: {total[0]:g} stock-outs, {total[1]:.1f} stock-out minutes "
                     f"(mean of {len(done.records)} runs); {moved} vehicles moved")
        if moved == 0:
            break
    if best is None:
        raise ValueError(f"rounds must be at least 1, not {rounds}")
    (fewest, minutes), round_n, sized = best
    header = (f"ehubsim fleet: round {round_n} of {scenario.path.name}, the fewest stock-outs "
              f"({fewest:g}, {minutes:.1f} minutes)")
    write_together({out / "fleet.csv": lambda tmp: write_csv(tmp, rows),
                    out / "sized.yaml": lambda tmp: write_layout(tmp, sized, net, header)})
    return rows

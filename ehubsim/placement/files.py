"""Inputs and outputs of ``ehubsim place``: candidate sites, O-D weights, the chosen layout,
``chosen.csv``, the leave-one-out values and their map."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import yaml

from .._files import read_csv
from ..demand import ODPair
from ..errors import ODError
from ..hubs import MAX_DOCKS, Hub, HubMode
from ..modes import VEHICLE_MODES, Mode
from ..network import Network
from ..tools import sites
from .problem import PlacementError

DEFAULT_SITE_FLEET = "ebike=10/20,escooter=8/15"


def parse_fleet(text: str, field: str = "--site-fleet") -> dict[Mode, tuple[int, int]]:
    """``ebike=10/20,escooter=8/15`` -> {mode: (vehicles, docks)}."""
    out: dict[Mode, tuple[int, int]] = {}
    for part in text.split(","):
        name, sep, spec = part.strip().partition("=")
        veh, slash, docks = spec.partition("/")
        try:
            mode = Mode(name.strip())
            v, d = int(veh), int(docks)
        except ValueError:
            mode, v, d = None, -1, -1
        if not sep or not slash or mode not in VEHICLE_MODES or not 0 <= v <= d <= MAX_DOCKS:
            raise PlacementError("expected MODE=VEHICLES/DOCKS, comma-separated, vehicles <= "
                                 f"docks <= {MAX_DOCKS}, modes among "
                                 f"{[m.value for m in VEHICLE_MODES]}", field=field, value=part)
        out[mode] = (v, d)
    return out


def site_candidates(net: Network, n: int, seed: int, fleet: dict[Mode, tuple[int, int]],
                    exclude: Sequence[str] = ()) -> list[Hub]:
    """``n`` sites drawn (seeded, in proportion to street length, without replacement) from the
    edges where a hub with ``fleet``'s modes may stand (as ``ehubsim sites`` lists them), each
    at the middle of its edge with that fleet, fully charged."""
    taken = set(exclude)
    edges = [e for e in sites(net, list(fleet)) if net.edge_ids[e] not in taken]
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= len(edges):
        raise PlacementError(f"sites:N needs 1 <= N <= {len(edges)} (the eligible edges)",
                             field="--candidates", value=f"sites:{n}")
    length = net.length_m[edges]
    rng = np.random.default_rng(seed)
    picked = rng.choice(len(edges), size=n, replace=False, p=length / length.sum())
    params = net.params
    return [Hub(f"s{i:04d}", net.edge_ids[edges[j]], round(float(length[j]) / 2, 2),
                {m: HubMode(d, (1.0,) * v, params[m].charge_power_w)
                 for m, (v, d) in fleet.items()})
            for i, j in enumerate(sorted(int(x) for x in picked))]


def read_weights(path: str | Path, pairs: Sequence[ODPair], column: str) -> list[float]:
    """The ``column`` of the O-D CSV, one non-negative number per row, in the pairs' order."""
    cols, rows = read_csv(path, ODError, "O-D")
    if column not in cols:
        raise ODError(f"no such column; the columns are {cols}", file=path, field="--weights",
                      value=column)
    by_id = {}
    for n, row in enumerate(rows, start=2):
        rid = (row.get("id") or "").strip() or f"line{n}"
        text = (row.get(column) or "").strip()
        try:
            w = float(text)
        except ValueError:
            w = math.nan
        if not math.isfinite(w) or w < 0:
            raise ODError("a weight is a finite number >= 0", file=path,
                          field=f"line {n}: {column}", value=text)
        by_id[rid] = w
    return [by_id[p.id] for p in pairs]


def hub_entry(hub: Hub, net: Network) -> dict:
    """A layout entry for ``hub``, exactly where it is (edge and position, no snapping)."""
    entry: dict = {"id": hub.id}
    if hub.name:
        entry["name"] = hub.name
    entry |= {"edge": hub.edge, "pos": round(float(hub.pos_m), 2), "modes": {}}
    for mode, spec in hub.modes.items():
        socs = [round(s, 4) for s in spec.soc]
        m = {"vehicles": spec.vehicles, "docks": spec.docks,
             "soc": socs[0] if socs and len(set(socs)) == 1 else (socs or 1.0)}
        if spec.charge_power_w != net.params[mode].charge_power_w:
            m["charge_power_w"] = spec.charge_power_w
        entry["modes"][mode.value] = m
    if hub.shared:
        groups = [{"modes": [m.value for m in g.modes], "docks": g.docks} for g in hub.shared]
        entry["shared_docks"] = groups[0] if len(groups) == 1 else groups
    return entry


def write_layout(path: str | Path, hubs: Sequence[Hub], net: Network, header: str) -> Path:
    from ..outputs import write_text

    comment = "".join(f"# {line}\n" for line in header.splitlines())
    return write_text(path, comment + yaml.safe_dump({"hubs": [hub_entry(h, net) for h in hubs]},
                                                     sort_keys=False, default_flow_style=None,
                                                     width=100))

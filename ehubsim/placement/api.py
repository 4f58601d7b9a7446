"""What ``ehubsim place`` does, callable from Python: choose sites, or value a layout."""

from __future__ import annotations

import html
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._files import write_csv
from ..demand import read_od
from ..hubs import Hub, load_layout
from ..network import Network
from ..preferences import Preferences
from .bound import Bound, lp_bound, one_rental_options, one_rental_score, solve_bound
from .files import DEFAULT_SITE_FLEET, parse_fleet, read_weights, site_candidates, write_layout
from .problem import Objective, PlacementError, PlacementProblem
from .search import Placement, greedy, leave_one_out, record_step

log = logging.getLogger(__name__)
METHODS = ("greedy", "milp", "auto")
AUTO_MILP_OPTIONS = 50_000  #: ``auto`` solves the bound up to this many journey columns
AUTO_MILP_SECONDS = 120.0


@dataclass
class Chosen:
    placement: Placement
    method: str
    bound: Bound | None
    one_rental: float            # the chosen sites' one-rental objective
    layout: Path
    csv: Path

    @property
    def gap(self) -> float | None:
        """(bound - chosen sites' one-rental objective) / bound, where a bound was solved."""
        if self.bound is None or self.bound.bound <= 0:
            return None
        return (self.bound.bound - self.one_rental) / self.bound.bound


def candidates_of(net: Network, spec: str, *, seed: int = 0, site_fleet: str | None = None,
                  fixed: Sequence[Hub] = ()) -> list[Hub]:
    """A layout file's hubs, or ``sites:N`` drawn on the net (see :func:`site_candidates`)."""
    if spec.startswith("sites:"):
        try:
            n = int(spec.split(":", 1)[1])
        except ValueError:
            raise PlacementError("sites:N takes a whole number", field="--candidates",
                                 value=spec) from None
        return site_candidates(net, n, seed, parse_fleet(site_fleet or DEFAULT_SITE_FLEET),
                               exclude=[h.edge for h in fixed])
    return load_layout(spec, net)


def problem_for(net: Network, candidates: list[Hub], od: str | Path, prefs: Preferences, *,
                weights: str | None = None, fixed: Sequence[Hub] = (),
                objective: str = "cost") -> PlacementProblem:
    pairs = read_od(od, net)
    w = read_weights(od, pairs, weights) if weights else None
    return PlacementProblem(net, candidates, pairs, prefs, weights=w, fixed=fixed,
                            objective=Objective.parse(objective))


def choose(problem: PlacementProblem, k: int, out: str | Path, *, method: str = "auto",
           progress=None, time_limit_s: float | None = None) -> Chosen:
    """Choose ``k`` sites, write the layout ``out`` and ``chosen.csv`` beside it; the MILP
    bound stops at ``time_limit_s`` (default: AUTO_MILP_SECONDS with auto, 600 s with milp)."""
    if method not in METHODS:
        raise PlacementError(f"unknown method; expected one of {list(METHODS)}",
                             field="--method", value=method)
    placement = greedy(problem, k, progress=progress) if method != "milp" else None
    one = problem.restricted(2)
    options = one_rental_options(one)
    bound = None
    if method != "greedy":
        limit = time_limit_s or (600.0 if method == "milp" else AUTO_MILP_SECONDS)
        if progress:
            progress(f"bound: the one-rental MILP on {options[0].size:,} journey columns "
                     f"(time limit {limit:g} s)")
        bound = solve_bound(one, k, options=options, time_limit_s=limit,
                            max_options=10**8 if method == "milp" else AUTO_MILP_OPTIONS)
        if bound is None and method == "auto":  # too large a MILP: its LP relaxation
            if progress:
                progress(f"bound: {options[0].size:,} journey columns, too many for the "
                         "MILP: its LP relaxation by column generation")
            bound = lp_bound(one, k, options=options, time_limit_s=limit)
    used = "greedy" if method == "greedy" else "auto: greedy"
    if bound is not None and (placement is None or problem.evaluate(bound.open)
                              > placement.objective + 1e-9):
        chosen = [int(i) for i in np.flatnonzero(bound.open & problem.candidate)]
        placement = Placement(problem, chosen, [], problem.evaluate(bound.open), bound.seconds,
                              f"the one-rental {bound.kind}'s sites")
        labels = problem.labels(bound.open)
        for i in np.flatnonzero(problem.fixed).tolist():
            record_step(problem, placement.steps, "fixed", problem.hubs[i].id, "", labels, 0.0)
        for i in chosen:
            record_step(problem, placement.steps, "milp", problem.hubs[i].id, "", labels, 0.0)
        used = bound.kind.lower()
    if placement is None:
        raise PlacementError(f"the one-rental MILP has {options[0].size:,} journey columns, too "
                             "many to build; use --method greedy", field="--method",
                             value=method)
    open_ = placement.open
    hubs = [problem.hubs[i] for i in np.flatnonzero(problem.fixed)] + \
        [problem.hubs[i] for i in placement.chosen]
    out = Path(out)
    csv_path = chosen_csv(out)
    result = Chosen(placement, used, bound, one_rental_score(one, open_, options), out,
                    csv_path)
    summary = problem.summary(problem.labels(open_))
    header = [f"Chosen by ehubsim place ({used}): {len(placement.chosen)} sites of "
              f"{int(problem.candidate.sum())} candidates, {int(problem.fixed.sum())} fixed, "
              f"for {len(problem.pairs)} O-D pairs",
              f"objective {problem.objective}: {summary['objective']:.6g} per traveller; "
              f"vehicle share {summary['vehicle_share']:.1%}, mean generalised cost "
              f"{summary['mean_cost_s']:.1f} s"]
    if bound is not None:
        header.append(f"one-rental objective {result.one_rental:.6g}, {bound.kind} bound "
                      f"{bound.bound:.6g} ({'optimal' if bound.optimal else 'time limit'}), "
                      f"gap {result.gap or 0.0:.2%}")
    from ..outputs import write_together

    write_together({  # the layout and its steps: replaced together, or neither
        out: lambda tmp: write_layout(tmp, hubs, problem.net, "\n".join(header)),
        csv_path: lambda tmp: write_csv(tmp, [vars(s) for s in placement.steps])})
    return result


def chosen_csv(out: Path) -> Path:
    """The steps' CSV that ``choose`` writes beside the layout ``out``."""
    out = Path(out)
    return out.with_suffix(".csv") if out.suffix else out.parent / (out.name + ".csv")


def value_layout(problem: PlacementProblem, out: str | Path, map_path: str | Path | None = None
                 ) -> list[dict]:
    """Leave-one-out value of every hub of the problem's fixed layout: a CSV sorted by value
    (least valuable first), and a map of them on the net's streets."""
    rows = leave_one_out(problem, problem.fixed)
    write_csv(out, rows)
    if map_path is not None:
        from ..report import _ramp, leaflet_page, map_point, street_lines

        net = problem.net
        place = map_point(net)
        top = max((abs(r["value"]) for r in rows), default=0) or 1.0
        points = []
        by_id = {h.id: h for h in problem.hubs}
        for r in rows:
            hub = by_id[r["hub"]]
            lat, lon = place(*net.point_xy(net.edge_index[hub.edge], hub.pos_m))
            share = max(r["value"], 0.0) / top
            points.append({"id": hub.id, "lat": lat, "lon": lon, "r": 4 + 12 * share ** 0.5,
                           "color": _ramp(1.0 - share),
                           "popup": f"<b>{html.escape(hub.name or hub.id)}</b> "
                                    f"({html.escape(hub.id)})<br>value: "
                                    f"{r['value']:.4g} ({problem.objective})"})
        leaflet_page(Path(map_path), "hub values", points,
                     f"leave-one-out value ({problem.objective}):<br>large blue: most "
                     "valuable<br>small red: least", streets=street_lines(net),
                     geo=net.has_geo)
    return rows

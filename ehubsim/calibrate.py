"""Calibration from realised trips: fit the plan's free parameters to what SUMO did.

    ehubsim calibrate OUTPUT [OUTPUT ...] -o calibration.yaml

Reads each run folder's ``trips.csv`` and the mode parameters it planned with
(``summary.json``), lays every kept plan's legs against their realised times
(:func:`ehubsim.summary.aligned_legs`) and fits, per mode with at least ``MIN_LEGS`` legs, how
far the realised time runs past the planned one:

* a ride: ``realised - planned = d_start + d_junction x junctions crossed + d_rate x its
  planned time`` (the ride's own, without the waits at the hubs),
  which becomes ``start_s`` (the start from a standstill), ``junction_s`` (each junction's
  yielding and slowing in traffic) and ``speed_factor`` (the planned speeds over 1 + d_rate);
* a walk: ``realised - planned = d_edge x edges walked + d_rate x its planned time``:
  ``edge_s`` (the pedestrian model's late end of each edge) and ``speed_factor``.

The fit is least squares with a soft L1 loss (``scipy.optimize.least_squares``, scale 10 s), so
that the few rides caught in a jam do not drag every plan late, and within bounds that keep
every parameter meaningful (no negative delay). A scenario loads the file with
``router: {calibration: FILE}`` (its ``modes`` are laid over the scenario's own); a
closed-loop study can vary it as the factor ``calibration``. Fit on one run, judge on another
seed (``benchmarks/bench_fidelity.py --calibrate``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._files import read_csv, read_yaml
from .errors import InputError
from .ledger import FinalRecord
from .modes import Mode, ModeParams, mode_params
from .summary import Ratio, aligned_legs, planned_with

MIN_LEGS = 20  #: a mode with fewer legs keeps its parameters
SCALE_S = 10.0  #: the soft L1 loss's scale: residuals beyond it count less than squared
#: the fields a calibration sets, per kind of mode
FIELDS = {"walk": ("edge_s", "speed_factor"),
          "vehicle": ("start_s", "junction_s", "speed_factor")}


@dataclass(frozen=True)
class ModeFit:
    mode: Mode
    legs: int
    before: Ratio
    after: Ratio
    fields: dict[str, float]  #: the fitted values (the planned-with ones where unchanged)


def load_runs(folders: Sequence[str | Path]) -> list[tuple[list[FinalRecord],
                                                             dict[Mode, ModeParams]]]:
    """(final records, the mode parameters planned with) of each run folder; typed errors."""
    runs = []
    for folder in map(Path, folders):
        trips, summary = folder / "trips.csv", folder / "summary.json"
        if not trips.is_file() or not summary.is_file():
            raise InputError("is not a run's output folder (no trips.csv and summary.json)",
                             file=folder, field="OUTPUT")
        params = planned_with(folder)
        if params is None:
            raise InputError("is unreadable or names no mode_params (a run from before "
                             "calibration existed?)", file=summary, field="mode_params")
        _, rows = read_csv(trips, InputError, "run's trips")
        records = []
        for n, row in enumerate(rows, start=2):
            try:
                records.append(FinalRecord.from_row(row))
            except (KeyError, ValueError) as exc:
                raise InputError(f"is not a run's trips.csv: {exc}", file=trips,
                                 field=f"line {n}") from None
        runs.append((records, params))
    return runs


def fit(runs) -> list[ModeFit]:
    """The fitted parameters of every mode (see the module); the runs must have planned with
    the same mode parameters (each a mode's own rows of the fit)."""
    from scipy.optimize import least_squares

    legs: dict[Mode, list[tuple[float, float, int, float]]] = {m: [] for m in Mode}
    params = runs[0][1]
    for records, run_params in runs:
        if run_params != params:
            raise InputError("the runs planned with different mode parameters: calibrate "
                             "runs of one set-up together", field="OUTPUT")
        for _, leg, planned_s, realised_s in aligned_legs(records, run_params):
            if leg is not None:
                n = len(leg.edges) if leg.mode is Mode.WALK else max(len(leg.edges) - 1, 0)
                legs[leg.mode].append((planned_s, realised_s, n, leg.time_s))
    out = []
    for mode in Mode:
        p = params[mode]
        rows = np.array(legs[mode], dtype=float).reshape(-1, 4)
        want, took, pieces, moving = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3]
        names = FIELDS["vehicle" if mode.is_vehicle else "walk"]
        now = {"start_s": p.start_s or 0.0, "junction_s": p.junction_s,
               "edge_s": p.edge_s or 0.0, "speed_factor": p.speed_factor}
        fields = {k: now[k] for k in names}
        after = want
        if len(rows) >= MIN_LEGS:
            # the rate applies to the leg's own time, not to the waits at hubs beside it
            cols = ([np.ones_like(want)] if mode.is_vehicle else []) + [pieces, moving]
            X = np.stack(cols, axis=1)
            extra = took - want
            lo = ([-now["start_s"]] if mode.is_vehicle else []) + \
                [-(now["junction_s"] if mode.is_vehicle else now["edge_s"]), -0.5]
            hi = [np.inf] * (len(lo) - 1) + [2.0]
            x0 = np.maximum(np.zeros(X.shape[1]), np.array(lo) + 1e-3)  # inside the bounds
            res = least_squares(_residual, x0, args=(X, extra),
                                loss="soft_l1", f_scale=SCALE_S, bounds=(lo, hi))
            b = res.x
            after = want + X @ b
            per_piece = "junction_s" if mode.is_vehicle else "edge_s"
            if mode.is_vehicle:
                fields["start_s"] = now["start_s"] + b[0]
            fields[per_piece] = now[per_piece] + b[-2]
            fields["speed_factor"] = now["speed_factor"] / (1.0 + b[-1])
        out.append(ModeFit(mode, len(rows), Ratio.of((took / want).tolist()),
                           Ratio.of((took / after).tolist()),
                           {k: round(float(v), 4) for k, v in fields.items()}))
    return out


def _residual(b: np.ndarray, X: np.ndarray, extra: np.ndarray) -> np.ndarray:
    return X @ b - extra


def write(path: Path, fits: list[ModeFit], sources: Sequence[str | Path]) -> None:
    from .outputs import write_text

    head = ["# ehubsim calibrate: the plan's free parameters fitted on the realised legs of",
            *(f"#   {s}" for s in sources),
            "# (router: {calibration: THIS FILE} in a scenario lays these modes over its own)",
            "#   mode      legs  realised / planned median (p90) before -> after"]
    for f in fits:
        if f.legs:
            head.append(f"#   {f.mode.value:9s} {f.legs:5d}  x{f.before.median:.3f} "
                        f"(x{f.before.p90:.3f}) -> x{f.after.median:.3f} (x{f.after.p90:.3f})")
    import yaml

    body = yaml.safe_dump({"modes": {f.mode.value: f.fields for f in fits if f.legs >= MIN_LEGS}},
                          sort_keys=False)
    write_text(path, "\n".join(head) + "\n" + body)


def load(path: str | Path, *, file=None, field: str = "router.calibration") -> dict:
    """The ``modes`` overrides of a calibration file (checked as mode parameters); typed
    errors name ``file`` and ``field`` where the file is named, and the file where it is bad."""
    path = Path(path)
    if not path.is_file():
        raise InputError("calibration file not found", file=file, field=field, value=str(path))
    doc = read_yaml(path, InputError, "calibration")
    if not isinstance(doc, Mapping) or set(doc) != {"modes"} \
            or not isinstance(doc["modes"], Mapping):
        raise InputError("a calibration file holds one mapping, modes: {mode: {field: value}}",
                         file=path, field="(top level)")
    allowed = {*FIELDS["walk"], *FIELDS["vehicle"]}
    for mode, fields in doc["modes"].items():
        for key in (fields or {}) if isinstance(fields, Mapping) else ():
            if key not in allowed:
                raise InputError(f"not a calibrated field; expected some of {sorted(allowed)}",
                                 file=path, field=f"modes.{mode}.{key}", value=key)
    mode_params(doc["modes"], file=path)  # every value checked here
    return {str(m): dict(v or {}) for m, v in doc["modes"].items()}


def merge(overrides: Mapping | None, calibration: Mapping) -> dict:
    """The scenario's ``modes`` overrides with a calibration's laid over them."""
    out = {str(m): dict(v or {}) for m, v in (overrides or {}).items()}
    for mode, fields in calibration.items():
        out.setdefault(mode, {}).update(fields)
    return out


def apply(params: Mapping[Mode, ModeParams], calibration: Mapping) -> dict[Mode, ModeParams]:
    """``params`` with a calibration's fields set."""
    out = dict(params)
    for name, fields in calibration.items():
        mode = Mode(name)
        out[mode] = dataclasses.replace(out[mode], **fields)
    return out


__all__ = ["FIELDS", "MIN_LEGS", "ModeFit", "apply", "fit", "load", "load_runs", "merge",
           "write"]

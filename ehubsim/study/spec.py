"""The study file: what to vary, over which seeds, against which baseline.

    kind: static                       # or closed-loop
    base:                              # closed-loop: a scenario file
      net: ../../sumo_scenarios/dublin_cc/dcc.net.xml.gz      #   (base: scenario.yaml)
      od: ../../sumo_scenarios/dublin_cc/od_pairs.csv
      profile: no_ecar.yaml            # optional: the preferences of every pair
      sample: 200                      # optional: O-D pairs drawn per seed (default: all)
    factors:                           # the full factorial of these levels ...
      layout: ../../hub_layouts/dublin_bikes_0[125]0.yaml    # files, or a glob
      fleet_scale: [0.5, 1, 2]
    cells:                             # ... unless the combinations are listed
      - {layout: ..., fleet_scale: 1}
    seeds: 3                           # a count (0, 1, 2) or a list; the same for every cell
    baseline: {fleet_scale: 1}         # the cell others are compared with (levels it fixes)
    metrics: [cost_mean, share_walk_only]   # the summary's metrics (default: all)
    plots: [{x: fleet_scale, y: cost_mean}]  # default: every metric of the summary against
                                             # every numeric factor, and mode shares
    output: ../../out/my_study         # default: out/<study name>

Factors: ``layout`` (files or globs), ``fleet_scale`` (vehicles per hub x, docks kept), ``soc``
(every vehicle's charge, or ``{mode: charge}``), ``modes`` (the vehicle modes hubs offer:
``all`` = every mode at every hub whose street allows it, or a list), ``profile`` (a profile
file), ``alpha`` (``{mode: factor}``), ``ban`` (a list of modes), ``max_transitions``,
``algorithm``, ``solver`` and ``prune`` (the MILP's: ``milp`` only), ``handling_s`` (seconds to
unlock and, again, to dock a vehicle: one number for every vehicle mode, ``{mode: s}`` or
``default``; static studies), ``speeds`` (``free``, or ``{sumocfg: F, at_s: T}``: SUMO's edge
speeds at time T of that configuration's background traffic), and for closed-loop studies
``reservation`` (``hold`` / ``none`` / per mode), ``demand_scale`` (the scenario's rates x),
``calibration`` (a file of ``ehubsim calibrate``, or several), the operator's ``vans`` (0:
none; the scenario's other rebalancing settings, or the defaults), ``strategy`` (``none`` /
``threshold`` / ``optimal``), ``chargers`` (per hub mode), ``availability`` (``now`` /
``expected``) and every numeric policy of :mod:`ehubsim.policies` (``dismount_s``,
``speed_lag_s``, ...).
"""

from __future__ import annotations

import functools
import glob
import hashlib
import itertools
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .._files import input_file, read_yaml
from ..errors import InputError, StudyError
from ..modes import VEHICLE_MODES, Mode
from ..policies import NUMERIC as POLICY_FACTORS
from ..policies import check_value as check_policy
from ..routing import Algorithm, Solver, option_problem

KINDS = ("static", "closed-loop")
STATIC_FACTORS = ("layout", "fleet_scale", "soc", "modes", "profile", "alpha", "ban",
                  "max_transitions", "algorithm", "solver", "prune", "handling_s", "speeds")
CLOSED_FACTORS = (*STATIC_FACTORS[:-2], "reservation", "demand_scale", "calibration",
                  "availability", "vans", "strategy", "chargers",
                  *POLICY_FACTORS)
_TOP = {"kind", "base", "factors", "cells", "seeds", "baseline", "metrics", "plots", "output",
        "name"}
MAX_CELLS = 100_000
#: the journeys' mode combinations that get a share_ metric
COMBOS = ["walk only", *(" + ".join(["walk", *c]) for n in range(1, 4)
                         for c in itertools.combinations([m.value for m in VEHICLE_MODES], n))]
#: the mode combinations' share metrics (share_no_path, share_off_hub are not among them)
SHARES = [f"share_{c.replace(' + ', '_').replace(' ', '_')}" for c in COMBOS]
_USES = [f"use_{m.value}" for m in VEHICLE_MODES]
#: realised / planned time of the legs of each mode and of journeys (ehubsim.summary.Fidelity)
_FIDELITY = [f"fidelity_{w}_{s}" for w in (*(m.value for m in Mode), "journey")
             for s in ("median", "p90")]
#: every metric a cell's result has, by kind
METRICS = {
    "static": ("pairs", "journeys", "no_journey_share", "time_limit_hits", "share_no_path",
               "share_off_hub", "cost_mean", "cost_median",
               "travel_time_mean_s", "travel_time_median_s", "transitions_mean", *SHARES,
               *_USES, "miss_rate", "mean_gap", "exact_cost_mean", "hubs"),
    "closed-loop": ("travellers", "completed", "completion_rate", "failed", "teleported",
                    "planned_time_median_s", "realised_time_median_s", "planned_time_mean_s",
                    "realised_time_mean_s", "replans", "stockouts", "full_docks", "pickups",
                    "realised_over_planned", *_FIDELITY, *_USES,
                    *(f"energy_{m.value}_wh" for m in VEHICLE_MODES), *SHARES,
                    "stockout_minutes", "walked_after_stockouts", "stockouts_expected_by_plan",
                    "van_km", "vehicles_moved"),
}
_NAME_OK = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-. +=,")


@dataclass(frozen=True)
class Cell:
    """One combination of factor levels. ``levels`` holds the values as given (layout
    resolved to an absolute path); ``label`` is what tables and plots show."""

    levels: Mapping[str, Any]
    label: str

    def level_text(self, factor: str) -> str:
        return level_text(factor, self.levels.get(factor))


@dataclass(frozen=True)
class Study:
    path: Path
    name: str
    kind: str
    base: Mapping[str, Any]  #: net, od, profile, sample (static) or scenario (closed-loop)
    factors: tuple[str, ...]            # in the file's order
    cells: tuple[Cell, ...]
    seeds: tuple[int, ...]
    baseline: Cell | None
    metrics: tuple[str, ...] | None
    plots: tuple[Mapping[str, str], ...] | None
    output: Path
    digest: str = field(default="")     # hash of the base's contents, for the cell keys


def level_text(factor: str, value) -> str:
    """A level as a short label: a layout by its file stem, mappings as k=v."""
    if value is None:
        return ""
    if factor == "layout":
        return Path(str(value)).stem
    if factor in ("profile", "calibration", "sumocfg"):  # a file by its stem, not its folder
        return Path(str(value)).stem
    if isinstance(value, Mapping):
        return ",".join(f"{k}={level_text(str(k), v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "+".join(map(str, value)) or "none"
    if isinstance(value, bool):
        return "true" if value else "false"
    return f"{value:g}" if isinstance(value, float) else str(value)


def _err(msg, path, fld, value=None):
    return StudyError(msg, file=path, field=fld, value=value)


def _file(value, base: Path, path, where) -> Path:
    return input_file(value, base, StudyError, path, where)


def file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with Path(path).open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def load_study(path: str | Path) -> Study:
    """Read and validate a study file; every problem is a :class:`StudyError` naming the
    file, field and value, raised before anything runs."""
    path = Path(path).resolve()
    doc = read_yaml(path, StudyError, "study")
    if not isinstance(doc, Mapping):
        raise _err("a study is a mapping", path, "(top level)", type(doc).__name__)
    unknown = set(doc) - _TOP
    if unknown:
        key = sorted(map(str, unknown))[0]
        raise _err(f"unknown key; expected some of {sorted(_TOP)}", path, key, key)
    here = path.parent
    kind = doc.get("kind", "static")
    if kind not in KINDS:
        raise _err(f"must be one of {list(KINDS)}", path, "kind", kind)
    base = _base(doc.get("base"), kind, here, path)
    allowed = STATIC_FACTORS if kind == "static" else CLOSED_FACTORS
    raw = doc.get("factors") or {}
    if not isinstance(raw, Mapping):
        raise _err("must be a mapping of factor -> list of levels", path, "factors", raw)
    factors: dict[str, list] = {}
    for name, levels in raw.items():
        where = f"factors.{name}"
        if name not in allowed:
            raise _err(f"unknown factor for a {kind} study; expected some of {list(allowed)}",
                       path, where, name)
        if name == "layout" and isinstance(levels, str):
            levels = [levels]
        if not isinstance(levels, list) or not levels:
            raise _err("must be a non-empty list of levels", path, where, levels)
        factors[name] = [_level(name, v, here, path, f"{where}[{n}]", kind)
                         for n, v in enumerate(levels)]
        if name == "layout":
            factors[name] = [p for group in factors[name] for p in group]
    cells = _cells(doc.get("cells"), factors, here, path, kind)
    for c in cells:
        lv = c.levels
        problem = option_problem(lv.get("algorithm", "exact"), lv.get("solver", "highs"),
                                 lv.get("prune", True))
        if problem:
            raise _err(problem, path, "cells" if doc.get("cells") else "factors", c.label)
    if len(cells) > MAX_CELLS:
        raise _err(f"more than {MAX_CELLS:,} cells", path, "factors", len(cells))
    seeds = _seeds(doc.get("seeds", 1), path)
    if len(cells) * len(seeds) > MAX_CELLS * 10:
        raise _err(f"more than {MAX_CELLS * 10:,} results (cells x seeds)", path, "seeds",
                   len(cells) * len(seeds))
    order = list(factors) or sorted({k for c in cells for k in c.levels})
    baseline = _baseline(doc.get("baseline"), cells, path)
    metrics = doc.get("metrics")
    if metrics is not None and (not isinstance(metrics, list) or not metrics
                                or not all(isinstance(m, str) for m in metrics)):
        raise _err("must be a non-empty list of metric names", path, "metrics", metrics)
    for n, m in enumerate(metrics or []):
        _metric(m, kind, path, f"metrics[{n}]")
    plots = doc.get("plots")
    if plots is not None:
        if not isinstance(plots, list) or not all(isinstance(p, Mapping) and set(p) <= {"x", "y"}
                                                  and "y" in p for p in plots):
            raise _err("must be a list of {x: factor, y: metric}", path, "plots", plots)
        for n, p in enumerate(plots):
            if p.get("x") is not None and p["x"] not in order:
                raise _err("x must be one of the study's factors", path, f"plots[{n}].x",
                           p["x"])
            _metric(p["y"], kind, path, f"plots[{n}].y")
    name = doc.get("name", path.stem)
    if not isinstance(name, str) or not name or name in (".", "..") \
            or not set(name) <= _NAME_OK or name.startswith("."):
        raise _err("must be a name: letters, digits and _-.+=, (no path: the study's "
                   "results go to out/<name>)", path, "name", name)
    out = doc.get("output")
    if out is not None and (not isinstance(out, str) or not out):
        raise _err("must be a folder path", path, "output", out)
    output = (here / out).resolve() if out else (Path.cwd() / "out" / name)
    digest = hashlib.sha256(json.dumps(
        {k: (file_digest(v) if isinstance(v, Path) else v) for k, v in sorted(base.items())},
        sort_keys=True).encode()).hexdigest()
    return Study(path, name, kind, base, tuple(order), tuple(cells), seeds, baseline,
                 tuple(metrics) if metrics else None, tuple(plots) if plots else None,
                 output, digest)


def _metric(name, kind, path, where) -> str:
    import difflib

    if not isinstance(name, str) or name not in METRICS[kind]:
        near = difflib.get_close_matches(str(name), METRICS[kind], n=1)
        raise _err(f"unknown metric of a {kind} study" + (f"; did you mean {near[0]!r}?"
                                                           if near else ""), path, where, name)
    return name


def check_scheduler(address: str | None, field: str = "--scheduler") -> str | None:
    """A Dask scheduler address (``tcp://host:port``, ``tls://``, ``ws(s)://``, ``inproc://``
    or ``host:port``), else an :class:`InputError`."""
    if address is None:
        return None
    from urllib.parse import urlsplit

    text = address.strip()
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    ok = scheme in ("tcp", "tls", "ws", "wss", "inproc", "ucx")
    if ok and scheme != "inproc":
        try:
            parts = urlsplit(f"{scheme}://{rest}")
            ok = bool(parts.hostname) and parts.port is not None and not parts.path.strip("/")
        except ValueError:
            ok = False
    if not ok:
        raise InputError("must be a Dask scheduler address such as tcp://HOST:PORT (schemes "
                         "tcp, tls, ws, wss, inproc, ucx)", field=field, value=address)
    return text


def _base(doc, kind, here, path) -> dict:
    if kind == "closed-loop":
        if isinstance(doc, Mapping) and set(doc) == {"scenario"}:
            doc = doc["scenario"]
        return {"scenario": _file(doc, here, path, "base")}
    if not isinstance(doc, Mapping):
        raise _err("must be a mapping {net, od[, profile, sample]}", path, "base", doc)
    unknown = set(doc) - {"net", "od", "profile", "sample"}
    if unknown:
        raise _err("unknown key; expected some of ['net', 'od', 'profile', 'sample']", path,
                   f"base.{sorted(map(str, unknown))[0]}", sorted(map(str, unknown))[0])
    for req in ("net", "od"):
        if req not in doc:
            raise _err("missing", path, f"base.{req}")
    out: dict[str, Any] = {"net": _file(doc["net"], here, path, "base.net"),
           "od": _file(doc["od"], here, path, "base.od"),
           "profile": _file(doc["profile"], here, path, "base.profile")
           if doc.get("profile") is not None else None}
    sample = doc.get("sample")
    if sample is not None and (isinstance(sample, bool) or not isinstance(sample, int)
                               or sample <= 0):
        raise _err("must be a whole number > 0", path, "base.sample", sample)
    out["sample"] = sample
    return out


def _level(name, value, here, path, where, kind_of_study):
    """A validated level (layouts: the list of files it names)."""
    if name == "layout":
        if not isinstance(value, str) or not value:
            raise _err("must be a layout file or a glob", path, where, value)
        if any(ch in value for ch in "*?["):
            found = sorted(Path(p).resolve() for p in glob.glob(str(here / value)))
            if not found:
                raise _err("the glob matches no file", path, where, value)
            return [str(p) for p in found]
        return [str(_file(value, here, path, where))]
    if name in ("fleet_scale", "demand_scale"):
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value) or value < 0 or value > 1000:
            raise _err("must be a number in [0, 1000]", path, where, value)
        return float(value)
    if name == "soc":
        if isinstance(value, Mapping):
            return {str(_mode(m, path, where, vehicle=True)): _fraction(v, path, f"{where}.{m}")
                    for m, v in value.items()}
        return _fraction(value, path, where)
    if name == "modes":
        if value == "all":
            return "all"
        if not isinstance(value, list) or not value:
            raise _err("must be 'all' or a non-empty list of vehicle modes", path, where, value)
        return [str(_mode(m, path, where, vehicle=True)) for m in value]
    if name == "profile":
        return str(_file(value, here, path, where))
    if name == "calibration":  # a file of ehubsim calibrate, checked now
        from ..calibrate import load

        cal = _file(value, here, path, where)
        try:
            load(cal)
        except InputError as exc:
            raise _err(f"not a calibration file: {exc}", path, where, value) from None
        return str(cal)
    if name == "alpha":
        if not isinstance(value, Mapping) or not value:
            raise _err("must map mode -> factor", path, where, value)
        out = {}
        for m, v in value.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                    or v <= 0:
                raise _err("must be a finite number > 0", path, f"{where}.{m}", v)
            out[str(_mode(m, path, where))] = float(v)
        return out
    if name == "ban":
        if not isinstance(value, list):
            raise _err("must be a list of vehicle modes", path, where, value)
        return [str(_mode(m, path, where, vehicle=True)) for m in value]
    if name == "max_transitions":
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 20:
            raise _err("must be a whole number in [0, 20]", path, where, value)
        return value
    if name in ("algorithm", "solver"):
        kind = Algorithm if name == "algorithm" else Solver
        try:
            got = kind(value)
        except ValueError:
            raise _err(f"unknown {name}; expected one of {[v.value for v in kind]}",
                       path, where, value) from None
        if kind is Algorithm and kind_of_study == "closed-loop" \
                and Algorithm(got).closed_loop_problem:
            raise _err(Algorithm(got).closed_loop_problem, path, where, value)
        return got.value
    if name == "handling_s":
        def seconds(v, at):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= 3600:
                raise _err("must be seconds in [0, 3600]", path, at, v)
            return float(v)
        if value == "default":
            return value
        if isinstance(value, Mapping) and value:
            return {str(_mode(m, path, where, vehicle=True)): seconds(v, f"{where}.{m}")
                    for m, v in value.items()}
        return seconds(value, where)
    if name == "prune":
        if not isinstance(value, bool):
            raise _err("must be true or false", path, where, value)
        return value
    if name == "speeds":
        if value == "free":
            return "free"
        if not isinstance(value, Mapping) or set(value) != {"sumocfg", "at_s"}:
            raise _err("must be 'free' or {sumocfg: FILE, at_s: T}", path, where, value)
        at = value["at_s"]
        if isinstance(at, bool) or not isinstance(at, (int, float)) or not 0 < at <= 86400:
            raise _err("must be a time in (0, 86400] s", path, f"{where}.at_s", at)
        return {"sumocfg": str(_file(value["sumocfg"], here, path, f"{where}.sumocfg")),
                "at_s": float(at)}
    if name == "availability":
        if value not in ("now", "expected"):
            raise _err("must be now or expected", path, where, value)
        return value
    if name == "strategy":
        if value not in ("none", "threshold", "optimal"):
            raise _err("must be none, threshold or optimal", path, where, value)
        return value
    if name in ("vans", "chargers"):
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 10_000:
            raise _err("must be a whole number in [0, 10000]", path, where, value)
        return value
    if name in POLICY_FACTORS:
        try:
            return check_policy(name, value, path, where)
        except InputError as exc:
            raise _err(str(exc).split(" (file")[0], path, where, value) from None
    if name == "reservation":
        if value in ("hold", "none"):
            return value
        if not isinstance(value, Mapping) or not all(v in ("hold", "none")
                                                     for v in value.values()):
            raise _err("must be hold, none, or {mode: hold | none}", path, where, value)
        return {str(_mode(m, path, where, vehicle=True)): v for m, v in value.items()}
    raise _err("unknown factor", path, where, name)  # pragma: no cover - checked before


def _mode(name, path, where, *, vehicle=False) -> Mode:
    try:
        mode = Mode.parse(str(name), file=path, field=where, error=StudyError)
    except InputError as exc:
        raise _err(str(exc).split(" (file")[0], path, where, name) from None
    if vehicle and mode not in VEHICLE_MODES:
        raise _err("must be a vehicle mode", path, where, name)
    return mode


def _fraction(value, path, where) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not 0.0 <= value <= 1.0:
        raise _err("must be a charge in [0, 1]", path, where, value)
    return float(value)


def _label(levels: Mapping) -> str:
    return " ".join(f"{k}={level_text(k, v)}" for k, v in levels.items()) or "base"


def _cells(raw, factors: dict, here, path, kind) -> list[Cell]:
    if raw is None:
        names = list(factors)
        combos = itertools.product(*(factors[n] for n in names)) if names else [()]
        return [Cell(dict(zip(names, combo, strict=True)),
                     _label(dict(zip(names, combo, strict=True)))) for combo in combos]
    if not isinstance(raw, list) or not raw:
        raise _err("must be a non-empty list of {factor: level}", path, "cells", raw)
    allowed = STATIC_FACTORS if kind == "static" else CLOSED_FACTORS
    out = []
    for n, c in enumerate(raw):
        if not isinstance(c, Mapping) or not c:
            raise _err("must be a mapping of factor -> level", path, f"cells[{n}]", c)
        levels = {}
        for name, value in c.items():
            if name not in allowed:
                raise _err(f"unknown factor; expected some of {list(allowed)}", path,
                           f"cells[{n}].{name}", name)
            lv = _level(name, value, here, path, f"cells[{n}].{name}", kind)
            if name == "layout":
                if len(lv) != 1:
                    raise _err("a cell names one layout file", path, f"cells[{n}].layout",
                               value)
                lv = lv[0]
            levels[name] = lv
        out.append(Cell(levels, _label(levels)))
    labels = [c.label for c in out]
    if len(set(labels)) != len(labels):
        dup = next(lb for lb in labels if labels.count(lb) > 1)
        raise _err("the same cell is listed twice", path, "cells", dup)
    return out


def _seeds(raw, path) -> tuple[int, ...]:
    if isinstance(raw, bool):
        raise _err("must be a count > 0 or a list of seeds", path, "seeds", raw)
    if isinstance(raw, int):
        if not 0 < raw <= 10_000:
            raise _err("must be a count in [1, 10000] or a list of seeds", path, "seeds", raw)
        return tuple(range(raw))
    if isinstance(raw, list) and raw and all(isinstance(s, int) and not isinstance(s, bool)
                                             and s >= 0 for s in raw):
        if len(set(raw)) != len(raw):
            raise _err("seeds must be distinct", path, "seeds", raw)
        return tuple(raw)
    raise _err("must be a count > 0 or a non-empty list of whole numbers >= 0", path, "seeds",
               raw)


def _baseline(raw, cells: list[Cell], path) -> Cell | None:
    if raw is None:
        return None
    if not isinstance(raw, Mapping) or not raw:
        raise _err("must be a mapping of factor -> level naming one cell", path, "baseline",
                   raw)
    want = {k: level_text(k, v) for k, v in raw.items()}
    match = [c for c in cells if all(c.level_text(k) == v for k, v in want.items())]
    if len(match) != 1:
        raise _err("must name exactly one cell of the study" if not match else
                   f"names {len(match)} cells; fix more factors", path, "baseline",
                   dict(raw))
    return match[0]


@functools.lru_cache(maxsize=1)
def code_digest() -> str:
    """A hash of the package's own sources: results computed by other code are not reused,
    whatever its version string says."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for f in sorted(root.rglob("*.py")):
        h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def cell_key(study: Study, cell: Cell, seed: int) -> str:
    """The identity of one result: the base's and the layout's contents, the levels, the
    seed and the code that computes it (:func:`code_digest`), hashed. A re-run skips what it
    finds under this key."""
    levels: dict[str, Any] = {}
    for k, v in sorted(cell.levels.items()):
        if k in ("layout", "profile", "calibration"):
            levels[k] = file_digest(Path(v))
        elif k == "speeds" and isinstance(v, Mapping):
            levels[k] = {**v, "sumocfg": file_digest(Path(v["sumocfg"]))}
        else:
            levels[k] = v
    blob = json.dumps({"kind": study.kind, "base": study.digest, "levels": levels,
                       "seed": seed, "code": code_digest()}, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]

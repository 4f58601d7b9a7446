"""The scenario file of a closed-loop run: loading, validation, defaults.

Paths are relative to the scenario file. Every field (defaults in brackets)::

    sumo:
      config: ../sumo_scenarios/dublin_cc/dcc.sumocfg   # required: the SUMO configuration
      end_s: 3600               # [the config's end, else 3600] when the run stops
      gui: false                # [false] run sumo-gui (through traci), hubs shown with stock
      args: []                  # [] extra SUMO command-line arguments
    hubs: ../hub_layouts/dublin_bikes_100.yaml          # required: a hub layout
    demand:                     # required: rates over O-D pairs, or an explicit trips file
      od: ../sumo_scenarios/dublin_cc/od_pairs.csv       # O-D pairs (see `ehubsim route`)
      rates:                    # travellers per hour, piecewise constant, Poisson arrivals
        - {begin_s: 0, end_s: 3600, per_hour: 2000}
      # or  trips: trips.csv    # id,depart_s,from_edge,to_edge[,from_pos,to_pos][,profile]
    profiles:                   # [one neutral profile] preference mix, shares sum to 1
      - {name: neutral, share: 0.7}
      - {name: walker, share: 0.3, alpha: {walk: 0.8}, ban: [ecar], max_transitions: 2}
      # per profile also max_stockouts: [3] hubs found without a vehicle before the traveller
      #   gives up on vehicles and walks the rest of the way (null: never gives up)
    router:
      algorithm: exact          # [exact] or milp, milp-reduced, paper-on-foot, paper-reduced
      solver: highs             # [highs] or cbc: the MILP's solver (milp only)
      prune: true               # [true] false: every arc of the MILP, as the study (milp only)
      calibration: fit.yaml     # [none] planning parameters fitted by ehubsim calibrate, laid
                                #   over modes: (start_s, junction_s, edge_s, speed_factor)
      speed_interval_s: 60      # [60] how often live edge speeds are read from SUMO (each
                                #   reading reaches the router policies.speed_lag_s later)
      availability: now         # [now] or expected: a hub counts for a pickup (a drop-off)
                                #   if a vehicle (a dock) is expected there at arrival
    policies:                   # every tuned behaviour of the loop: ehubsim.policies.FIELDS
      reservation: {ebike: none, escooter: none, ecar: hold}   # [none] hold | none, per mode
      charge_interval_s: 60     # [60] how often docked vehicles recharge
      gbfs_interval_s: 60       # [none] write a GBFS 3.0 feed of the hubs under output/gbfs/
      dismount_s: 120           # [120] ... and speed_lag_s, hub_departure_gap_s, ...
      rebalancing: {vans: 2, capacity: 12, interval_s: 600, strategy: optimal}  # [none]
    modes: {}                   # [defaults] per-mode parameter overrides (see ehubsim.modes)
    seed: 42                    # [0] drives every random draw of the run
    output: ../out/run          # [out/<scenario name>] folder for the ledger
    strict: false               # [false] O-D pairs / trip rows that cannot be walked are an
                                #   error (else left out and reported in the summary)

Every problem is a :class:`ScenarioError` naming the file, field and value, raised before SUMO
starts.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ._files import input_file, read_csv, read_text, read_yaml
from .errors import InputError, ScenarioError
from .modes import Mode, ModeParams, mode_params
from .policies import Policies, parse_policies
from .preferences import Preferences, profile_from_mapping
from .routing import Algorithm, Solver, option_problem

_TOP = {"sumo", "hubs", "demand", "profiles", "router", "policies", "modes", "seed", "output",
        "strict"}
_SUMO = {"config", "end_s", "gui", "args"}
_DEMAND = {"od", "rates", "trips"}
_ROUTER = {"algorithm", "solver", "prune", "speed_interval_s", "calibration", "availability"}
#: what a plan counts on at a hub: the stock now, or the stock expected at arrival
AVAILABILITY = ("now", "expected")
MAX_PER_HOUR = 1_000_000  #: a rate above this is a typo (a city's whole hour of trips)


MAX_STOCKOUTS = 3  #: a traveller turned away by this many empty hubs walks the rest


@dataclass(frozen=True)
class Profile:
    name: str
    share: float
    prefs: Preferences
    max_stockouts: int | None = MAX_STOCKOUTS  #: None: looks for a vehicle until it arrives


@dataclass(frozen=True)
class Rate:
    begin_s: float
    end_s: float
    per_hour: float


@dataclass(frozen=True)
class Scenario:
    """A validated scenario; paths are absolute."""

    path: Path
    sumo_config: Path
    net_file: Path
    end_s: float
    gui: bool
    sumo_args: tuple[str, ...]
    hubs: Path
    od: Path | None
    rates: tuple[Rate, ...]
    trips: Path | None
    profiles: tuple[Profile, ...]
    algorithm: Algorithm
    solver: Solver  #: the MILP's (algorithm milp only)
    prune: bool  #: the MILP's bound-based pruning (algorithm milp only)
    speed_interval_s: float
    policies: Policies  #: every tuned behaviour of the closed loop (ehubsim.policies)
    params: Mapping[Mode, ModeParams]
    seed: int
    output: Path
    strict: bool = False  #: O-D pairs or trip rows that cannot be walked are an error
    calibration: Path | None = None  #: the calibration file laid over ``modes`` (if any)
    availability: str = "now"  #: now | expected (:mod:`ehubsim.loop.outlook`)


    def inputs(self) -> list[Path]:
        """Every file the run reads: the scenario, SUMO's configuration and the files it names
        (net, routes, additionals), the layout, the O-D or trips file."""
        return [p for p in (self.path, self.sumo_config, self.net_file, self.hubs, self.od,
                            self.trips, self.calibration) if p] + sumocfg_inputs(self.sumo_config)


def sumocfg_inputs(cfg: Path) -> list[Path]:
    """The input files a SUMO configuration names (``net-file``, ``route-files``,
    ``additional-files``, ...), resolved against its folder."""
    try:
        root = ET.parse(cfg).getroot()
    except (ET.ParseError, OSError):
        return []
    out = []
    for el in root.iter():
        if el.tag.endswith(("-file", "-files")) and el.get("value") and \
                not el.tag.endswith("output-file"):
            out += [(Path(cfg).parent / v.strip()).resolve()
                    for v in str(el.get("value")).split(",") if v.strip()]
    return out


def _err(msg, path, fld, value=None):
    return ScenarioError(msg, file=path, field=fld, value=value)


def _keys(doc, allowed, path, where):
    if not isinstance(doc, Mapping):
        raise _err("must be a mapping", path, where, doc)
    unknown = set(doc) - allowed
    if unknown:
        key = sorted(unknown)[0]
        raise _err(f"unknown key; expected some of {sorted(allowed)}", path,
                   f"{where}.{key}" if where else key, key)


def _file(doc, key, base, path, where) -> Path:
    return input_file(doc.get(key), base, ScenarioError, path, where)


def _number(value, path, where, *, positive=False, minimum=0.0):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _err("must be a finite number", path, where, value)
    if value < minimum or (positive and value <= 0):
        raise _err(f"must be {'>' if positive else '>='} {minimum}", path, where, value)
    return float(value)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (see the module docstring for the format)."""
    path = Path(path).resolve()
    doc = read_yaml(path, ScenarioError, "scenario")
    _keys(doc, _TOP, path, "")
    base = path.parent
    for req in ("sumo", "hubs", "demand"):
        if req not in doc:
            raise _err("missing", path, req)

    sumo = doc["sumo"]
    _keys(sumo, _SUMO, path, "sumo")
    cfg = _file(sumo, "config", base, path, "sumo.config")
    net_file, cfg_end = _read_sumocfg(cfg, path)
    end_s = _number(sumo.get("end_s", cfg_end or 3600), path, "sumo.end_s", positive=True)
    gui = sumo.get("gui", False)
    if not isinstance(gui, bool):
        raise _err("must be true or false", path, "sumo.gui", gui)
    args = sumo.get("args", [])
    if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
        raise _err("must be a list of strings", path, "sumo.args", args)

    hubs = _file(doc, "hubs", base, path, "hubs")

    demand = doc["demand"]
    _keys(demand, _DEMAND, path, "demand")
    if ("trips" in demand) == ("od" in demand or "rates" in demand):
        raise _err("give either od + rates, or trips", path, "demand", sorted(demand))
    od = trips = None
    rates: list[Rate] = []
    if "trips" in demand:
        trips = _file(demand, "trips", base, path, "demand.trips")
    else:
        od = _file(demand, "od", base, path, "demand.od")
        raw = demand.get("rates")
        if not isinstance(raw, list) or not raw:
            raise _err("must be a non-empty list of {begin_s, end_s, per_hour}", path,
                       "demand.rates", raw)
        for n, r in enumerate(raw):
            where = f"demand.rates[{n}]"
            _keys(r, {"begin_s", "end_s", "per_hour"}, path, where)
            for key in ("begin_s", "end_s", "per_hour"):
                if key not in r:
                    raise _err("missing", path, f"{where}.{key}")
            b = _number(r["begin_s"], path, f"{where}.begin_s")
            e = _number(r["end_s"], path, f"{where}.end_s")
            if e <= b:
                raise _err("end_s must be after begin_s", path, f"{where}.end_s", r["end_s"])
            per_hour = _number(r["per_hour"], path, f"{where}.per_hour")
            if per_hour > MAX_PER_HOUR:
                raise _err(f"must be <= {MAX_PER_HOUR:,} travellers per hour", path,
                           f"{where}.per_hour", r["per_hour"])
            rates.append(Rate(b, e, per_hour))

    profiles_doc = doc.get("profiles", [{"name": "neutral", "share": 1.0}])
    if not isinstance(profiles_doc, list) or not profiles_doc:
        raise _err("must be a non-empty list", path, "profiles", profiles_doc)
    profiles = []
    for n, p in enumerate(profiles_doc):
        where = f"profiles[{n}]"
        _keys(p, {"name", "share", "alpha", "ban", "max_transitions", "max_stockouts"}, path,
              where)
        name = p.get("name")
        if not isinstance(name, str) or not name:
            raise _err("must be a name", path, f"{where}.name", name)
        share = _number(p.get("share"), path, f"{where}.share", positive=True)
        patience = p.get("max_stockouts", MAX_STOCKOUTS)
        if patience is not None and (isinstance(patience, bool) or not isinstance(patience, int)
                                     or patience < 1):
            raise _err("must be a whole number >= 1, or null (never gives up)", path,
                       f"{where}.max_stockouts", patience)
        body = {k: v for k, v in p.items() if k not in ("name", "share", "max_stockouts")}
        try:
            prefs = profile_from_mapping(body, file=path, where=where)
        except InputError as exc:
            raise ScenarioError(str(exc).split(" (file")[0], file=path, field=exc.field,
                                value=exc.value) from None
        profiles.append(Profile(name, share, prefs, patience))
    if len({p.name for p in profiles}) != len(profiles):
        raise _err("profile names must be unique", path, "profiles",
                   [p.name for p in profiles])
    total = sum(p.share for p in profiles)
    if not math.isclose(total, 1.0, abs_tol=1e-6):
        raise _err("profile shares must sum to 1", path, "profiles", round(total, 6))

    router = doc.get("router", {})
    _keys(router, _ROUTER, path, "router")
    try:
        algorithm = Algorithm(router.get("algorithm", "exact"))
    except ValueError:
        raise _err(f"unknown algorithm; expected one of {[a.value for a in Algorithm]}", path,
                   "router.algorithm", router.get("algorithm")) from None
    if algorithm.closed_loop_problem:
        raise _err(algorithm.closed_loop_problem, path, "router.algorithm", algorithm.value)
    try:
        solver = Solver(router.get("solver", "highs"))
    except ValueError:
        raise _err(f"unknown solver; expected one of {[v.value for v in Solver]}", path,
                   "router.solver", router.get("solver")) from None
    prune = router.get("prune", True)
    if not isinstance(prune, bool):
        raise _err("must be true or false", path, "router.prune", prune)
    if option_problem(algorithm, solver, prune):
        raise _err(option_problem(algorithm, solver, prune), path,
                   "router.solver" if solver is not Solver.HIGHS else "router.prune",
                   solver.value if solver is not Solver.HIGHS else prune)
    speed_iv = _number(router.get("speed_interval_s", 60), path, "router.speed_interval_s",
                       positive=True)

    policies = parse_policies(doc.get("policies"), path, end_s=end_s)
    availability = router.get("availability", "now")
    if availability not in AVAILABILITY:
        raise _err(f"must be one of {list(AVAILABILITY)}", path, "router.availability",
                   availability)

    calibration = None
    overrides = doc.get("modes") or {}
    if router.get("calibration") is not None:
        from . import calibrate

        given = router["calibration"]
        if not isinstance(given, str) or not given:
            raise _err("must be a calibration file (ehubsim calibrate)", path,
                       "router.calibration", given)
        calibration = (base / given).resolve()
        overrides = calibrate.merge(overrides, calibrate.load(calibration, file=path))
    try:
        params = mode_params(overrides, file=path)
    except InputError as exc:
        raise ScenarioError(str(exc).split(" (file")[0], file=path, field=exc.field,
                            value=exc.value) from None
    seed = doc.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**31:
        raise _err("must be a whole number in [0, 2^31) (SUMO's --seed)", path, "seed", seed)
    out = doc.get("output")
    if out is not None and (not isinstance(out, str) or not out):
        raise _err("must be a folder path", path, "output", out)
    output = (base / out).resolve() if out else (Path.cwd() / "out" / path.stem)
    strict = doc.get("strict", False)
    if not isinstance(strict, bool):
        raise _err("must be true or false", path, "strict", strict)
    if trips is not None:
        _check_trips(trips, path)
    return Scenario(path, cfg, net_file, end_s, gui, tuple(args), hubs, od, tuple(rates), trips,
                    tuple(profiles), algorithm, solver, prune, speed_iv, policies, params, seed,
                    output, strict, calibration, availability)


def _read_sumocfg(cfg: Path, path: Path) -> tuple[Path, float | None]:
    """The net file and the end time a SUMO configuration names."""
    try:
        root = ET.fromstring(read_text(cfg, ScenarioError, "SUMO config"))
    except ET.ParseError as exc:
        raise _err(f"SUMO config is not valid XML: {exc}", path, "sumo.config", str(cfg)) from None
    net = root.find(".//net-file")
    if net is None or not net.get("value"):
        raise _err("SUMO config names no net-file", path, "sumo.config", str(cfg))
    net_file = (cfg.parent / str(net.get("value")).split(",")[0]).resolve()
    if not net_file.is_file():
        raise _err("the SUMO config's net-file does not exist", path, "sumo.config",
                   str(net_file))
    end = root.find(".//time/end")
    if end is None:
        return net_file, None
    return net_file, time_value(end.get("value"), cfg, "time.end")


def time_value(text, file, where) -> float:
    """A SUMO time option's value in seconds (a number; SUMO also reads h:m:s)."""
    value = None
    if isinstance(text, str) and text.strip():
        parts = text.strip().split(":")
        try:
            nums = [float(x) for x in parts]
        except ValueError:
            nums = None
        if nums and len(nums) <= 4 and all(math.isfinite(x) for x in nums):
            value = 0.0
            for x, unit in zip(reversed(nums), (1, 60, 3600, 86400), strict=False):
                value += x * unit
    if value is None or value < 0:
        raise ScenarioError("must be a time in seconds (or h:m:s) >= 0", file=file,
                            field=where, value="(no value)" if text is None else text)
    return value


def _check_trips(trips: Path, path: Path) -> None:
    """Columns, unique ids and finite departure times of a trips file (edges are checked
    against the network with the demand)."""
    cols, rows = read_csv(trips, ScenarioError, "trips")
    need = {"id", "depart_s", "from_edge", "to_edge"}
    if not need <= set(cols):
        raise ScenarioError(f"trips file needs columns {sorted(need)}", file=trips,
                            field="header", value=cols)
    if not rows:
        raise ScenarioError("trips file has no trips, only a header", file=trips, field="rows",
                            value=0)
    seen: dict[str, int] = {}
    for n, row in enumerate(rows, start=2):
        rid = (row.get("id") or "").strip()
        if not rid:
            raise ScenarioError("trip without id", file=trips, field=f"line {n}: id", value=rid)
        if rid in seen:
            raise ScenarioError(f"trip id repeated (first on line {seen[rid]})", file=trips,
                                field=f"line {n}: id", value=rid)
        seen[rid] = n
        raw = row.get("depart_s")
        try:
            depart = float(raw)
        except (TypeError, ValueError):
            depart = math.nan
        if not math.isfinite(depart):
            raise ScenarioError("depart_s must be a finite number of seconds", file=trips,
                                field=f"line {n}: depart_s", value=raw)

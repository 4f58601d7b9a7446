"""ehubsim: multi-modal trips through shared e-mobility hubs in SUMO.

Route O-D pairs through a hub layout, run the closed loop in SUMO, run studies on Dask, place
hubs and size fleets, bring in a GBFS feed, and report on a run. "ehubsim COMMAND --help"
gives each command's options."""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import logging
import statistics
import sys
from pathlib import Path

from .errors import (
    EhubsimError,
    InputError,
    OutputError,
    ProfileError,
    RunInterrupted,
    SimulationError,
)
from .hubs import HubState, load_layout
from .journey import Journey, Status
from .network import Network
from .outputs import atomic
from .preferences import MAX_TRANSITIONS, Preferences, load_profile
from .routing import Algorithm, Solver, make_router, option_problem
from .summary import RunSummary

log = logging.getLogger("ehubsim")
_PACKAGED = Path(__file__).resolve().parent  # a wheel ships the default scenario inside
#: one hour of Dublin City Centre: the wheel's copy, else the source tree's
DEFAULT_SCENARIO = next((root / "sumo_scenarios" / "dublin_cc" / "scenario.yaml"
                         for root in (_PACKAGED, _PACKAGED.parent)
                         if (root / "sumo_scenarios" / "dublin_cc" / "scenario.yaml").is_file()),
                        _PACKAGED.parent / "sumo_scenarios" / "dublin_cc" / "scenario.yaml")
#: where the default scenario's ledger goes: out/dublin_cc in the current folder
DEFAULT_OUTPUT = Path("out") / "dublin_cc"


def _alpha(text: str) -> tuple[str, float]:
    mode, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"expected MODE=VALUE, got {text!r}")
    try:
        return mode, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"alpha value is not a number: {text!r}") from None


def _modes_list(text: str) -> list[str]:
    return [m.strip() for m in text.split(",") if m.strip()]


def _alphas(text: str) -> list[tuple[str, float]]:
    return [_alpha(part.strip()) for part in text.split(",") if part.strip()]


def _profile_options(p) -> None:
    p.add_argument("--max-transitions", type=int, default=None, metavar="N",
                   help="T_max, the most mode changes (default 4, or the profile's)")
    # one value a flag (comma-separated, or the flag again), so that no option swallows the
    # positional arguments after it (``--ban ecar NET``)
    p.add_argument("--ban", action="extend", type=_modes_list, default=[],
                   metavar="MODE[,MODE]", help="modes not to use (repeatable)")
    p.add_argument("--alpha", action="extend", type=_alphas, default=[],
                   metavar="MODE=VALUE[,...]",
                   help="preference factor per mode (1 = neutral, 1e5 = not preferred)")
    p.add_argument("--profile", help="YAML profile with alpha, ban, max_transitions")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="ehubsim", description=__doc__)
    p.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("route", help="route O-D pairs through a hub layout")
    r.add_argument("net", help="SUMO network (.net.xml or .net.xml.gz)")
    r.add_argument("--hubs", required=True, help="hub layout YAML")
    r.add_argument("--od", required=True, help="O-D CSV")
    r.add_argument("--algorithm", default="exact", choices=[a.value for a in Algorithm])
    r.add_argument("--solver", default="highs", choices=[v.value for v in Solver],
                   help="the MILP's solver (milp only; default highs)")
    r.add_argument("--no-prune", dest="prune", action="store_false",
                   help="keep every arc of the MILP, as the study solved it (milp only)")
    _profile_options(r)
    r.add_argument("--out", help="write JSON lines here instead of standard output")
    run = sub.add_parser("run", help="run a closed-loop scenario in SUMO")
    run.add_argument("scenario", nargs="?",
                     help="scenario YAML (default: Dublin City Centre, one hour, written to "
                     "out/dublin_cc here)")
    run.add_argument("-o", "--out", metavar="FOLDER",
                     help="the ledger's folder (default: the scenario's output)")
    run.add_argument("--end-s", type=_finite_positive, metavar="S",
                     help="stop the run at S seconds (default: the scenario's sumo.end_s)")
    run.add_argument("--gui", action="store_true", help="run sumo-gui, hubs shown with stock")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--report", action="store_true", help="write the report (plots, map)")
    cal = sub.add_parser("calibrate", help="fit the plan's free parameters to realised "
                         "trips (ehubsim.calibrate)")
    cal.add_argument("outputs", nargs="+", metavar="OUTPUT", help="run output folders")
    cal.add_argument("-o", "--out", required=True, help="the calibration file to write (YAML)")
    st = sub.add_parser("study", help="run a study: cells x seeds, on Dask, with a report")
    st.add_argument("study", help="study YAML: kind (static | closed-loop), base, factors "
                    "(or cells), seeds, baseline, metrics, plots, output")
    st.add_argument("--scheduler", metavar="ADDRESS",
                    help="an existing Dask scheduler (default: a LocalCluster started here)")
    st.add_argument("--workers", type=int, metavar="N",
                    help="LocalCluster worker processes (default: one per core)")
    st.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    st.add_argument("--no-progress", action="store_true", help="no progress bar")
    st.add_argument("--fresh", action="store_true", help="start afresh in an output folder "
                    "that holds another study's results (they are removed)")
    od = sub.add_parser("od", help="draw O-D pairs on a net, or check an O-D file against it")
    odsub = od.add_subparsers(dest="od_command", required=True)
    sample = odsub.add_parser("sample", help="walkable O-D pairs, as many per distance band")
    sample.add_argument("net")
    sample.add_argument("-n", type=int, default=500, help="pairs (default 500)")
    sample.add_argument("--seed", type=_natural, default=0)
    sample.add_argument("--bands", help="straight-line bands in metres, e.g. 0-500,500-1500,"
                        "1500- (default: the Dublin study's 300-1000,...,3500- on a net that spans "
                        "them, else five bands over the net's own extent)")
    sample.add_argument("-o", "--out", required=True, help="O-D CSV to write")
    check = odsub.add_parser("check", help="list the rows of an O-D file that cannot be walked")
    check.add_argument("net")
    check.add_argument("od")
    check.add_argument("--snap-limit", type=_finite_positive, default=50.0, metavar="M",
                       help="farthest an O-D point given by lon/lat may lie from a walkable "
                       "edge (default 50 m)")
    si = sub.add_parser("sites", help="the edges where a hub with these modes may stand")
    si.add_argument("net")
    si.add_argument("--modes", default="", help="vehicle modes, comma-separated (ebike,ecar)")
    si.add_argument("-o", "--out", help="CSV of the edges (edge, length, x, y, lon, lat)")
    si.add_argument("--geojson", help="GeoJSON of the edges' shapes, in lon/lat")
    rp = sub.add_parser("report", help="plots and a map of a run's output folder")
    rp.add_argument("folder", help="the run's output folder (trips.csv, hub_series.csv, ...)")
    gi = sub.add_parser("gbfs-import", help="a GBFS feed (or a station list) as a hub layout")
    gi.add_argument("feed", help="gbfs.json (v2.3 / v3.0) with its files, their folder, or a "
                    "JSON station list")
    gi.add_argument("--net", required=True, help="SUMO network the stations snap onto")
    gi.add_argument("-o", "--out", required=True, help="layout YAML to write")
    gi.add_argument("--snap-limit", type=_finite_positive, default=50.0, metavar="M",
                    help="farthest a station may lie from a usable edge (default 50 m)")
    gi.add_argument("--map-type", action="append", default=[], metavar="KEY=MODE",
                    help="import a vehicle type as a mode: KEY is a vehicle_type_id, a form "
                    "factor (bicycle) or form/propulsion (bicycle/human); a feed without "
                    "vehicle types takes bicycle (repeatable)")
    pl = sub.add_parser("place", help="choose k hub sites for an O-D set (--candidates), or "
                        "value each hub of a layout (--value)")
    pl.add_argument("net", help="SUMO network")
    what = pl.add_mutually_exclusive_group(required=True)
    what.add_argument("--candidates", metavar="LAYOUT|sites:N",
                      help="possible sites: a layout (modes and fleet per site), or N sites "
                      "drawn on the net's eligible edges (--seed, --site-fleet)")
    what.add_argument("--value", metavar="LAYOUT",
                      help="leave-one-out value of every hub of this layout (a CSV)")
    pl.add_argument("--od", required=True, help="O-D CSV")
    pl.add_argument("--weights", metavar="COLUMN", help="a column of the O-D CSV: pair weights")
    pl.add_argument("--k", type=int, help="sites to choose (besides --fixed)")
    _profile_options(pl)
    pl.add_argument("--objective", default="cost",
                    help="cost (generalised cost saved, default), vehicle_share, time_saved")
    pl.add_argument("--fixed", metavar="LAYOUT", help="hubs kept whatever is chosen")
    pl.add_argument("--method", default="auto", help="greedy (greedy + swaps), milp (the "
                    "one-rental MILP's optimum), auto (greedy, with the MILP bound where it is "
                    "small enough, else its LP relaxation's by column generation; the better "
                    "sites of the two)")
    pl.add_argument("--time-limit", type=_finite_positive, default=None, metavar="S",
                    help="the bound's time limit in seconds (default 120 with auto, 600 "
                    "with milp); its gap to the chosen sites is printed either way")
    pl.add_argument("--seed", type=int, default=0, help="seed of sites:N (default 0)")
    pl.add_argument("--site-fleet", default=None, metavar="MODE=VEH/DOCKS,...",
                    help="modes and fleet of a drawn site (default ebike=10/20,escooter=8/15)")
    pl.add_argument("--map", metavar="HTML", help="with --value: the values on a map")
    pl.add_argument("-o", "--out", required=True,
                    help="chosen layout YAML (chosen.csv is written beside it), or the values "
                    "CSV with --value")
    fl = sub.add_parser("fleet", help="spread a vehicle budget over a scenario's hubs by rounds "
                        "of closed-loop runs, against stock-outs")
    fl.add_argument("scenario", help="scenario YAML (its layout: the sites)")
    fl.add_argument("--budget", metavar="MODE=N,...",
                    help="vehicles per mode (default: the layout's fleet)")
    fl.add_argument("--rounds", type=int, default=4, help="closed-loop runs (default 4)")
    fl.add_argument("--move-share", type=float, default=0.1, metavar="F",
                    help="most vehicles moved per round, as a share of the fleet (0.1)")
    fl.add_argument("--seeds", type=int, default=1, help="runs per round: 1 is the scenario's "
                    "seed, in this process; more (seeds 0..N-1) run on Dask (default 1)")
    fl.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler")
    fl.add_argument("--workers", type=int, metavar="N", help="LocalCluster worker processes")
    fl.add_argument("-o", "--out", required=True, help="output folder")
    it = sub.add_parser("init", help="a working scenario for your own city: SUMO config, "
                        "background traffic, O-D pairs, hub sites, a scenario and a study")
    it.add_argument("net", help="SUMO network (.net.xml or .net.xml.gz)")
    it.add_argument("-o", "--out", required=True, metavar="FOLDER",
                    help="a new (or empty) folder for the scenario")
    it.add_argument("--hubs", type=int, default=10, metavar="K",
                    help="hub sites to choose (the study compares K and K/2; default 10)")
    it.add_argument("--demand", type=float, default=600.0, metavar="PER_HOUR",
                    help="travellers an hour (default 600)")
    it.add_argument("--background", type=float, default=300.0, metavar="PER_HOUR",
                    help="background cars an hour from SUMO's randomTrips (default 300; 0: "
                    "none)")
    it.add_argument("--pairs", type=int, default=200, metavar="N",
                    help="O-D pairs to draw (default 200)")
    it.add_argument("--seed", type=_natural, default=0, help="seed of every draw (default 0)")
    b = sub.add_parser("build-net", help="convert an osmnx edge-list CSV into a SUMO network")
    b.add_argument("csv", help="edge list (u, v, key, highway, lanes, maxspeed, geometry, ...)")
    b.add_argument("out", help="output .net.xml or .net.xml.gz")
    return p


def _preferences(args) -> Preferences:
    base = load_profile(args.profile) if args.profile else Preferences()
    alpha = {str(m): v for m, v in base.alpha.items()}
    alpha.update(dict(args.alpha))
    ban = {str(m) for m in base.banned} | set(args.ban)
    tmax = base.max_transitions if args.max_transitions is None else args.max_transitions
    if tmax < 0:
        raise ProfileError("must be >= 0", field="--max-transitions", value=tmax)
    if tmax > MAX_TRANSITIONS:
        raise ProfileError(f"must be <= {MAX_TRANSITIONS}", field="--max-transitions",
                           value=tmax)
    return Preferences.build(alpha=alpha, ban=sorted(ban), max_transitions=tmax)


def _outputs(inputs, files=(), trees=()):
    """The command's output plan, checked: ``files`` and ``trees`` are (path, option) pairs;
    an output that is one of the ``inputs`` (or would replace files in a folder holding one)
    is refused before any work starts."""
    from .outputs import Outputs

    plan = Outputs().inputs_from(p for p in inputs if p)
    for path, field in files:
        if path:
            plan.file(path, field)
    for path, field in trees:
        if path:
            plan.tree(path, field)
    plan.check()
    return plan


def _finite_positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number of metres > 0, got {text!r}")
    return value


def _natural(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0, got {text!r}")
    return value


def cmd_route(args) -> int:
    from .demand import read_od

    prefs = _preferences(args)
    problem = option_problem(args.algorithm, args.solver, args.prune)
    if problem:
        raise InputError(problem, field="--algorithm", value=args.algorithm)
    _outputs([args.net, args.hubs, args.od, args.profile], [(args.out, "--out")])
    net = Network(args.net)
    hubs = load_layout(args.hubs, net)
    pairs = read_od(args.od, net)
    state = HubState(hubs, net.params)
    router = make_router(net, state, algorithm=args.algorithm, solver=args.solver,
                         prune=args.prune)
    counts = {s: 0 for s in Status}
    sequences: dict[str, int] = {}
    solve_ms, travel_s = [], []
    with contextlib.ExitStack() as stack:  # the file replaces the old one once all is routed
        out = stack.enter_context(atomic(args.out)) if args.out else sys.stdout
        for pair in pairs:
            if not pair.valid:
                journey = Journey(Status.INVALID, algorithm=router.name, exact=router.exact,
                                  reason=pair.reason)
            else:
                journey = router.route(*pair.places, prefs)
            counts[journey.status] += 1
            if journey.ok:
                key = " > ".join(m.value for m in journey.modes)
                sequences[key] = sequences.get(key, 0) + 1
                solve_ms.append(journey.solve_ms)
                travel_s.append(journey.travel_time_s)
            out.write(json.dumps(journey.as_dict(pair.id)) + "\n")
    if args.out:
        summary = ", ".join(f"{n} {s}" for s, n in counts.items() if n)
        print(f"routed {len(pairs)} O-D pairs over {len(hubs)} hubs with {router.name}: "
              f"{summary} -> {args.out}")
        if solve_ms:
            print(f"  median travel time {statistics.median(travel_s) / 60:.1f} min, "
                  f"median solve {statistics.median(solve_ms):.3f} ms per query")
            for key, n in sorted(sequences.items(), key=lambda kv: (-kv[1], kv[0]))[:8]:
                print(f"  {n / len(solve_ms):6.1%}  {key}")
    return 0


def cmd_run(args) -> int:
    from .runner import run
    from .scenario import load_scenario

    scenario = load_scenario(args.scenario or DEFAULT_SCENARIO)
    out = args.out or (None if args.scenario else DEFAULT_OUTPUT)
    if out is not None:
        scenario = dataclasses.replace(scenario, output=Path(out).resolve())
    if args.end_s is not None:
        scenario = dataclasses.replace(scenario, end_s=args.end_s)
    try:
        result = run(scenario, gui=args.gui or None, progress=not args.no_progress)
    except (RunInterrupted, SimulationError, OutputError) as exc:
        result = exc.result
        if result is not None:
            _print_summary(scenario, result.summary)
        print(f"ehubsim: {exc}", file=sys.stderr)
        if result is not None and isinstance(exc, OutputError):
            print(f"ehubsim: {len(result.records)} final records were kept in memory; "
                  "the files hold what was written before the failure", file=sys.stderr)
        return exc.exit_code if isinstance(exc, RunInterrupted) else 1
    _print_summary(scenario, result.summary)
    if args.report:
        return cmd_report(scenario.output)
    return 0


def cmd_report(folder) -> int:
    from .report import INPUTS, write_report

    folder = Path(folder)
    _outputs([folder / name for name in INPUTS], trees=[(folder / "report", "folder")])
    files, note = write_report(folder)
    print(f"report: {len(files)} files in {Path(folder) / 'report'}"
          + (f" ({note})" if note else ""))
    return 0


def cmd_od(args) -> int:
    import numpy as np

    from . import tools

    if args.od_command == "sample":
        _outputs([args.net], [(args.out, "--out")])
        bands = tools.parse_bands(args.bands) if args.bands else None
        if not 0 < args.n <= tools.MAX_OD_PAIRS:
            raise InputError(f"must be a whole number in [1, {tools.MAX_OD_PAIRS:,}]",
                             field="-n", value=args.n)
        net = Network(args.net)
        bands = bands or tools.fitted_bands(net)
        rows = tools.sample_od(net, args.n, np.random.default_rng(args.seed), bands)
        tools.write_od(Path(args.out), rows)
        shown = ",".join(f"{lo:g}-{'' if hi == float('inf') else f'{hi:g}'}" for lo, hi in bands)
        print(f"wrote {len(rows)} O-D pairs (bands {shown} m, seed {args.seed}) to "
              f"{args.out}")
        return 0
    net = Network(args.net)
    pairs = tools.check_od(net, args.od, snap_limit_m=args.snap_limit)
    bad = [p for p in pairs if not p.valid]
    for p in pairs:
        snap = "" if p.snap_m is None else " (snapped " + ", ".join(
            "-" if d != d else f"{d:.1f} m" for d in p.snap_m) + ")"
        if not p.valid or snap:
            print(f"{p.id}: {p.reason or 'ok'}{snap}")
    print(f"{args.od}: {len(bad)} of {len(pairs)} rows cannot be walked" if bad else
          f"{args.od}: every row can be walked")
    return 1 if bad else 0


def cmd_sites(args) -> int:
    from . import tools
    from .modes import Mode

    _outputs([args.net], [(args.out, "--out"), (args.geojson, "--geojson")])
    modes = [Mode.parse(m.strip(), field="--modes") for m in args.modes.split(",")
             if m.strip()]
    net = Network(args.net)
    edges = tools.sites(net, modes)
    tools.write_sites(net, edges, args.out, args.geojson)
    what = ", ".join(str(m) for m in modes) or "walking"
    to_stdout = not args.out and not args.geojson
    print(f"{len(edges)} of {net.n_edges} edges may hold a hub with {what}"
          + (f" -> {args.out}" if args.out else "")
          + (f", {args.geojson}" if args.geojson else ""),
          file=sys.stderr if to_stdout else sys.stdout)
    if not edges:
        walkable = int(net.allows[Mode.WALK].sum())
        hint = ("no edge of the net takes pedestrians: build it with sidewalks (netconvert "
                "--sidewalks.guess, or osmnx edges through ehubsim build-net)") if not walkable \
            else (f"{walkable} edges take pedestrians, but none of them also "
                  f"{'takes ' + what if modes else 'lies in the largest walkable part'}")
        print(f"hint: {hint}", file=sys.stderr)
    return 0


def cmd_init(args) -> int:
    from .scaffold import init

    _outputs([args.net], trees=[(args.out, "--out")])
    done = init(args.net, args.out, hubs=args.hubs, demand_per_hour=args.demand,
                background_per_hour=args.background, seed=args.seed, pairs=args.pairs,
                progress=lambda msg: print(f"  {msg}", file=sys.stderr))
    print(f"wrote {len(done.files)} files to {done.folder}: pedestrian model "
          f"{done.pedestrian_model}, {done.background} background cars, layouts of "
          f"{', '.join(str(n) for n in done.hubs.values())} hubs")
    for note in done.notes:
        print(f"  note: {note}")
    print(f"next: ehubsim run {Path(args.out) / 'scenario.yaml'}")
    return 0


def cmd_gbfs_import(args) -> int:
    from .gbfs import import_feed, write_layout

    feed = Path(args.feed)
    # a feed's files lie beside its gbfs.json: all of them are inputs
    _outputs([args.net, feed, feed.parent if feed.is_file() else None], [(args.out, "--out")])
    from .gbfs import parse_type_map

    type_map = parse_type_map(args.map_type)
    net = Network(args.net)
    imported = import_feed(args.feed, net, snap_limit_m=args.snap_limit, type_map=type_map)
    if not imported.hubs:
        print(f"ehubsim: error: {imported.diagnosis()}", file=sys.stderr)
        return 1
    write_layout(imported, Path(args.out), Path(args.feed).name)
    for sid, why in imported.skipped_stations[:20]:
        print(f"  skipped station {sid}: {why}")
    if len(imported.skipped_stations) > 20:
        print(f"  ... and {len(imported.skipped_stations) - 20} more stations skipped")
    for tid, why in imported.skipped_types:
        print(f"  skipped vehicle type {tid}: {why}")
    print(f"imported {len(imported.hubs)} hubs ({len(imported.skipped_stations)} stations "
          f"skipped) -> {args.out}")
    return 0


def cmd_calibrate(args) -> int:
    from . import calibrate

    folders = [Path(f) for f in args.outputs]
    _outputs([p for f in folders for p in (f / "trips.csv", f / "summary.json")],
             [(args.out, "--out")])
    fits = calibrate.fit(calibrate.load_runs(folders))
    print("mode      legs  realised / planned: median (p90) before -> after; fitted")
    for f in fits:
        if f.legs:
            kept = "" if f.legs >= calibrate.MIN_LEGS else \
                f" (fewer than {calibrate.MIN_LEGS} legs: kept)"
            print(f"{f.mode.value:9s} {f.legs:5d}  x{f.before.median:.3f} (x{f.before.p90:.3f})"
                  f" -> x{f.after.median:.3f} (x{f.after.p90:.3f}); "
                  + ", ".join(f"{k} {v:g}" for k, v in f.fields.items()) + kept)
    calibrate.write(Path(args.out), fits, args.outputs)
    print(f"  -> {args.out} (a scenario loads it with router: {{calibration: FILE}})")
    return 0


def cmd_place(args) -> int:
    from .placement import PlacementError
    from .placement.api import candidates_of, choose, chosen_csv, problem_for, value_layout

    prefs = _preferences(args)
    cand_file = args.candidates if args.candidates and not args.candidates.startswith(
        "sites:") else None
    outs = [(args.out, "--out"), (args.map, "--map")]
    if not args.value:
        outs.append((chosen_csv(Path(args.out)), "--out (its .csv beside it)"))
    _outputs([args.net, args.od, cand_file, args.value, args.fixed, args.profile], outs)
    net = Network(args.net)
    if args.value:
        layout = load_layout(args.value, net)
        problem = problem_for(net, [], args.od, prefs, weights=args.weights, fixed=layout,
                              objective=args.objective)
        rows = value_layout(problem, args.out, args.map)
        print(f"valued {len(rows)} hubs for {len(problem.pairs)} O-D pairs ({problem.objective}"
              f") -> {args.out}" + (f", {args.map}" if args.map else ""))
        for r in rows[:5]:
            print(f"  least: {r['hub']} {r['value']:.4g}")
        return 0
    if args.k is None:
        raise PlacementError("give the number of sites to choose", field="--k")
    fixed = load_layout(args.fixed, net) if args.fixed else []
    cands = candidates_of(net, args.candidates, seed=args.seed, site_fleet=args.site_fleet,
                          fixed=fixed)
    problem = problem_for(net, cands, args.od, prefs, weights=args.weights, fixed=fixed,
                          objective=args.objective)
    import time

    def progress(text: str) -> None:  # each step on stderr, so a long bound is not silence
        print(f"  {text}", file=sys.stderr, flush=True)

    started = time.perf_counter()
    chosen = choose(problem, args.k, args.out, method=args.method, progress=progress,
                    time_limit_s=args.time_limit)
    total = time.perf_counter() - started
    p = chosen.placement
    s = problem.summary(problem.labels(p.open))
    print(f"chose {len(p.chosen)} of {int(problem.candidate.sum())} sites ({chosen.method}) "
          f"for {len(problem.pairs)} O-D pairs in {total:.1f} s (the sites' search "
          f"{p.seconds:.1f} s) -> {chosen.layout}, {chosen.csv}")
    print(f"  {problem.objective}: {s['objective']:.4g} per traveller; vehicle share "
          f"{s['vehicle_share']:.1%}; mean generalised cost {s['mean_cost_s'] / 60:.1f} min")
    if chosen.bound is not None:
        print(f"  one rental: {chosen.one_rental:.4g}, {chosen.bound.kind} bound "
              f"{chosen.bound.bound:.4g} "
              f"({'optimal' if chosen.bound.optimal else 'time limit'}), gap "
              + (f"{chosen.gap:.2%}" if chosen.gap is not None else "none (no ride beats "
                 "walking)"))
    if p.note:
        print(f"  {p.note}")
    return 0


def cmd_fleet(args) -> int:
    from .placement.fleet import parse_budget, size_fleet
    from .scenario import load_scenario
    from .study.spec import check_scheduler

    check_scheduler(args.scheduler)
    scenario = load_scenario(args.scenario)
    budget = parse_budget(args.budget) if args.budget else None
    rows = size_fleet(scenario, args.out, budget=budget, rounds=args.rounds,
                      move_share=args.move_share, seeds=args.seeds, scheduler=args.scheduler,
                      workers=args.workers, progress=print)
    for r in rows:
        print(f"  round {r['round']} {r['mode']}: {r['vehicles']} vehicles, {r['stockouts']} "
              f"stock-outs at {r['hubs_with_stockouts']} hubs, {r['stockout_minutes']} min")
    print(f"fleet: {Path(args.out) / 'fleet.csv'}, {Path(args.out) / 'sized.yaml'}")
    return 0


def cmd_study(args) -> int:
    from .study import load_study, run_study

    study = load_study(args.study)
    if args.workers is not None and not 1 <= args.workers <= 256:
        raise InputError("must be in [1, 256] worker processes", field="--workers",
                         value=args.workers)
    done = run_study(study, scheduler=args.scheduler, workers=args.workers,
                     serial=args.serial, progress=not args.no_progress, fresh=args.fresh)
    print(f"{study.name}: {len(study.cells)} cells x {len(study.seeds)} seeds; ran "
          f"{done.ran}, already done {done.skipped}, failed {len(done.failed)}")
    for r in done.failed[:5]:
        print(f"  failed: {r['cell']} seed {r['seed']}: {r['error']}")
    print(f"  report: {study.output / 'report.md'} (results.csv, summary.csv, plots)")
    return 1 if done.failed else 0


def _print_summary(scenario, s: RunSummary) -> None:
    name = f"{scenario.path.parent.name}/{scenario.path.name}"
    print(f"{name} (run {s.outcome}): {s.travellers} travellers, {s.completed} completed"
          f" ({(s.completion_rate or 0):.1%}), {s.failed} failed, "
          f"{s.teleported} teleported; {s.replans} replans, "
          f"{s.stockouts} stock-outs, {s.full_dock_events} full docks")
    if s.reason:
        print(f"  {s.reason}")
    p, r = s.planned_travel_time_s.median, s.realised_travel_time_s.median
    if p and r:
        print(f"  median travel time planned {p / 60:.1f} min, realised {r / 60:.1f} min")
    f = s.fidelity
    parts = [f"{m} x{r.median:.2f} (p90 x{r.p90:.2f}, {r.legs})"
             for m, r in [*f.by_mode().items(), ("journeys", f.journey)] if r.legs]
    if parts:
        print("  realised / planned time, median: " + ", ".join(parts))
    if s.mode_combinations:
        print("  journeys (completed): " + ", ".join(
            f"{c} {v.share:.0%}" for c, v in s.mode_combinations.items()))
    if s.not_spawned.travellers or s.invalid_od.count:
        print(f"  left out: {s.not_spawned.travellers} travellers not spawned, "
              f"{s.invalid_od.count} O-D rows not walkable")
    if s.router_ms.routings:
        print(f"  router: {s.router_ms.routings} routings, median {s.router_ms.median} ms; "
              f"SUMO stepping {s.sumo_step_s} s, plugin {s.plugin_s} s")
    print(f"  ledger: {scenario.output}/trips.csv, hub_series.csv, summary.json")


def main(argv: list[str] | None = None) -> int:
    """The command line; exit codes: 0 done, 1 internal error or a failed run (SUMO died, a
    write failed), 2 bad input, 130 / 143 stopped by SIGINT / SIGTERM."""
    args = _parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
        if args.command == "route":
            return cmd_route(args)
        if args.command == "run":
            return cmd_run(args)
        if args.command == "study":
            return cmd_study(args)
        if args.command == "calibrate":
            return cmd_calibrate(args)
        if args.command == "place":
            return cmd_place(args)
        if args.command == "fleet":
            return cmd_fleet(args)
        if args.command == "od":
            return cmd_od(args)
        if args.command == "sites":
            return cmd_sites(args)
        if args.command == "gbfs-import":
            return cmd_gbfs_import(args)
        if args.command == "report":
            return cmd_report(args.folder)
        if args.command == "init":
            return cmd_init(args)
        if args.command == "build-net":
            from .osm_edges import build_net

            _outputs([args.csv], [(args.out, "out")])
            print(f"wrote {build_net(args.csv, args.out)}")
            return 0
    except InputError as exc:
        print(f"ehubsim: error: {exc}", file=sys.stderr)
        return 2
    except RunInterrupted as exc:
        print(f"ehubsim: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("ehubsim: interrupted", file=sys.stderr)
        return 130
    except (EhubsimError, OSError) as exc:
        print(f"ehubsim: error: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:
        if args.verbose:
            raise
        print(f"ehubsim: internal error: {type(exc).__name__}: {exc} (run with -v for the "
              "traceback)", file=sys.stderr)
        return 1
    return 1


if __name__ == "__main__":
    raise SystemExit(main())


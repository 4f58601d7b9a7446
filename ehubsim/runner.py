"""One closed-loop run: check everything, start SUMO through the bridge, step the plugin, and
close the ledger whatever ends the run.

    result = run(load_scenario("scenario.yaml"))      # a RunResult
    result.summary.completion_rate, result.records[0].status   # a TripStatus

Before SUMO starts: the network, layout, demand and SUMO's options (``sumo --save-
configuration`` parses them without loading the net) are validated, the output folder is
checked writable and apart from every input, and the previous ledger is replaced. The run
adds ``--end END --seed SEED`` to SUMO's command line after ``-c CONFIG`` (and the scenario's
``sumo.args`` after those). Then SIGINT and SIGTERM only ask the loop to stop after the current
step (a second one stops at once); any ending - a signal, an exception, SUMO dying, a full
disk - fails every traveller still under way with ``run interrupted: ...`` and writes
``summary.json`` with its ``outcome`` before the error reaches the caller.
"""

from __future__ import annotations

import contextlib
import logging
import signal
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from . import sumo_bridge as bridge
from .demand import travellers
from .errors import (
    EhubsimError,
    OutputError,
    RunInterrupted,
    ScenarioError,
    SimulationError,
)
from .hubs import has_chargers, load_layout
from .ledger import FinalRecord, Ledger
from .loop import EhubPlugin
from .modes import STRIPING_DAWDLING, Mode, planning_params
from .network import Network
from .scenario import Scenario, time_value
from .summary import InvalidOD, LeftOut, RunSummary, Timing

log = logging.getLogger(__name__)
EXIT_CODES = {"completed": 0, "SIGINT": 130, "SIGTERM": 143}


@dataclass
class RunResult:
    """What a run leaves: its summary, every traveller's final record (a
    :class:`~ehubsim.ledger.FinalRecord` per row of ``trips.csv``, kept in memory even where a
    write failed) and the output folder."""

    summary: RunSummary
    records: list[FinalRecord]
    output: Path

    @property
    def outcome(self) -> str:
        return self.summary.outcome


@dataclass
class Prepared:
    network: Network
    hubs: list
    demand: list
    notes: dict


def prepare(scenario: Scenario, *, gui: bool = False) -> Prepared:
    """Everything a run needs that can be checked before SUMO starts (typed errors)."""
    if scenario.solver.value == "cbc" and scenario.algorithm.value == "milp":
        from ._extras import advice, missing

        if missing("cbc"):
            raise ScenarioError(advice("cbc", "the CBC solver"), file=scenario.path,
                                field="router.solver", value="cbc")
    if gui and not bridge.has_display():
        raise ScenarioError("sumo-gui needs a display: DISPLAY is not set (run headless, or "
                            "under xvfb-run)", file=scenario.path, field="sumo.gui", value=True)
    try:
        options = bridge.effective_options(scenario.sumo_config, scenario.sumo_args)
    except ValueError as exc:
        raise ScenarioError(f"SUMO rejects its options: {exc}", file=scenario.path,
                            field="sumo.args", value=list(scenario.sumo_args)) from None
    for name in ("begin", "end", "step-length"):  # SUMO reads time values only when it runs
        if name in options:
            try:
                time_value(options[name], scenario.sumo_config, name)
            except ScenarioError as exc:
                given = any(a.lstrip("-") == name for a in scenario.sumo_args)
                raise ScenarioError(f"SUMO option --{name} must be a time in seconds",
                                    file=scenario.path if given else scenario.sumo_config,
                                    field="sumo.args" if given else name,
                                    value=exc.value) from None
    mesosim = options.get("mesosim", "false").lower() in ("true", "1")
    if mesosim and _number(options, "lateral-resolution", -1.0) > 0:
        given = any(a.lstrip("-") == "lateral-resolution" for a in scenario.sumo_args)
        raise ScenarioError("SUMO's mesoscopic model does not run its sublane model (SUMO: "
                            "'Sublane dynamics are not supported by mesoscopic simulation'): "
                            "give --lateral-resolution -1 with --mesosim",
                            file=scenario.path if given else scenario.sumo_config,
                            field="sumo.args" if given else "lateral-resolution",
                            value=options["lateral-resolution"])
    warnings = _option_warnings(options)
    for w in warnings:
        log.warning("%s", w)
    params = planning_params(scenario.params, options.get("pedestrian.model", "striping"),
                             _number(options, "step-length", 1.0),
                             mesosim=mesosim,
                             dawdling=_number(options, "pedestrian.striping.dawdling",
                                              STRIPING_DAWDLING))
    net = Network(scenario.net_file, params)
    passing = "" if mesosim else passing_warning(net, options)
    if passing:
        warnings.append(passing)
        log.warning("%s", passing)
    if scenario.policies.gbfs_interval_s and not net.has_geo:
        raise ScenarioError("a GBFS feed gives stations in lon/lat, and the network has no geo "
                            "projection", file=scenario.path, field="policies.gbfs_interval_s",
                            value=scenario.policies.gbfs_interval_s)
    hubs = load_layout(scenario.hubs, net)
    _check_rebalancing(scenario, hubs)
    demand = travellers(scenario, net)
    notes = {"not_spawned": demand.not_spawned, "invalid_od": demand.invalid_od,
             "warnings": warnings}
    return Prepared(net, hubs, demand.travellers, notes)


def _check_rebalancing(scenario: Scenario, hubs) -> None:
    """The vans' depot is a hub of the layout, and some hub offers what they carry."""
    reb = scenario.policies.rebalancing
    if reb is None:
        return
    ids = [h.id for h in hubs]
    if reb.depot is not None and reb.depot not in ids:
        raise ScenarioError(f"not a hub of the layout {scenario.hubs.name}", file=scenario.path,
                            field="policies.rebalancing.depot", value=reb.depot)
    if not any(m in h.modes for h in hubs for m in reb.modes):
        raise ScenarioError("no hub of the layout offers what the vans carry",
                            file=scenario.path, field="policies.rebalancing.modes",
                            value=[m.value for m in reb.modes])


def passing_warning(net: Network, options: dict[str, str]) -> str:
    """A warning where e-cars share single lanes with the bikes and scooters and SUMO runs
    without its sublane model: there a car cannot pass a bike in its lane (SUMO's lane-change
    model keeps vehicles whole in a lane) and follows it, which the plan does not price."""
    if _number(options, "lateral-resolution", 0.0) > 0:
        return ""
    share = net.shared_lane_share(Mode.ECAR)
    if share < 0.05:
        return ""
    return (f"e-cars share their one lane with e-bikes or e-scooters on {share:.0%} of their "
            "streets and SUMO runs without its sublane model: a car cannot pass a bike in "
            "its lane there and follows it, which the plan does not price (e-cars x1.18 their "
            "plan on Dublin so); --lateral-resolution 0.8 lets cars pass within a lane, as "
            "drivers do")


def _number(options: dict[str, str], name: str, default: float) -> float:
    try:
        return float(options.get(name, default))
    except ValueError:
        return default


def _option_warnings(options: dict[str, str]) -> list[str]:
    out = []
    model = options.get("pedestrian.model", "striping")
    if model not in ("nonInteracting", "striping"):
        out.append(f"SUMO's pedestrian model is {model!r}: ehubsim plans walks for "
                   "'striping' or 'nonInteracting', so realised walks may differ from the plan")
    step = _number(options, "step-length", 1.0)
    if step > 1.0:
        out.append(f"SUMO's step length is {step:g} s: stages end on step boundaries, so each "
                   "walk and ride is realised up to a step later than planned")
    return out


def _output_plan(scenario: Scenario):
    """The run's outputs, checked apart from every input: the ledger's files and, with a GBFS
    feed, the feed's files (a run replaces these and nothing else in its folder)."""
    from .gbfs import FeedWriter
    from .outputs import OutputConflict, Outputs

    out = scenario.output
    if out.exists() and not out.is_dir():
        raise ScenarioError("the output folder is a file", file=scenario.path, field="output",
                            value=str(out))
    plan = Outputs().inputs_from(scenario.inputs())
    files = [out / name for name in Ledger.FILES]
    if scenario.policies.gbfs_interval_s:
        gbfs = out / "gbfs"
        if gbfs.exists() and not gbfs.is_dir():
            raise ScenarioError("the GBFS feed's folder is a file (or a broken link)",
                                file=scenario.path, field="policies.gbfs_interval_s",
                                value=str(gbfs))
        files += FeedWriter.files(gbfs)
    try:
        for f in files:
            plan.file(f, "output")
        plan.check()
    except OutputConflict as exc:
        raise ScenarioError(str(exc).split(" (field")[0], file=scenario.path, field="output",
                            value=exc.value) from None
    return plan


def _open_ledger(scenario: Scenario, hubs) -> Ledger:
    out = scenario.output
    try:
        return Ledger(out, chargers=has_chargers(hubs))
    except OSError as exc:
        raise ScenarioError(f"cannot write the output folder: {exc.strerror or exc}",
                            file=scenario.path, field="output", value=str(out)) from None


class _Signals:
    """SIGINT and SIGTERM as a request to stop after the current step; a second signal
    raises at once. Installed only in the main thread (signal handlers live there)."""

    def __init__(self):
        self.received: tuple[str, int] | None = None
        self._old = {}

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._old[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        name = signal.Signals(signum).name
        if self.received is not None:
            raise RunInterrupted(name, EXIT_CODES[name])
        self.received = (name, EXIT_CODES[name])

    def check(self) -> None:
        if self.received is not None:
            raise RunInterrupted(*self.received)

    def __exit__(self, *exc):
        for sig, old in self._old.items():
            signal.signal(sig, old)
        return False


def run(scenario: Scenario, *, gui: bool | None = None, progress: bool = False,
        conn=None, on_step=None) -> RunResult:
    """Run a scenario headless with libsumo (or sumo-gui through traci).

    ``conn`` chooses the connection module (libsumo, or traci); ``on_step(plugin, conn)`` is
    called after every step (checks, custom output). Returns the :class:`RunResult` of a run
    that reached its end (every traveller arrived, or the end time); raises
    :class:`RunInterrupted` (a signal), :class:`SimulationError` (SUMO failed),
    :class:`OutputError` (a write failed) or the error that stopped it, each after the ledger
    was closed and with the result as its ``result``."""
    from .outputs import FolderLock

    gui = scenario.gui if gui is None else gui
    _output_plan(scenario)
    prepared = prepare(scenario, gui=gui)
    # one run per folder: held until the ledger is closed, dropped by the kernel if we die
    with FolderLock(scenario.output, "ehubsim run", field="output", file=scenario.path,
                    error=ScenarioError):
        return _run_locked(scenario, prepared, gui, progress, conn, on_step)


def _run_locked(scenario: Scenario, prepared: Prepared, gui: bool, progress: bool, conn,
                on_step) -> RunResult:
    ledger = _open_ledger(scenario, prepared.hubs)
    conn = conn or bridge.connection(gui)
    cmd = bridge.sumo_command(scenario.sumo_config, end_s=scenario.end_s, seed=scenario.seed,
                              args=scenario.sumo_args, gui=gui)
    plugin = None
    outcome, reason = "completed", "simulation ended before arrival"
    error: BaseException | None = None
    steps, sumo_s, wall = 0, 0.0, time.perf_counter()
    bar = None
    with _Signals() as signals:
        try:
            bridge.start(conn, cmd)
            try:
                plugin = EhubPlugin(conn, scenario, network=prepared.network,
                                    hubs=prepared.hubs, demand=prepared.demand, ledger=ledger,
                                    notes=prepared.notes)
                if progress:
                    from tqdm import tqdm

                    bar = tqdm(total=int(scenario.end_s), unit="sim s", leave=False)
                sumo_errors = bridge.sumo_errors(conn)
                while True:
                    signals.check()
                    try:
                        if plugin.bridge.time() >= scenario.end_s:
                            break
                        t0 = time.perf_counter()
                        plugin.bridge.step()
                        sumo_s += time.perf_counter() - t0
                    except sumo_errors as exc:
                        signals.check()  # SUMO died of the same Ctrl-C
                        raise SimulationError(f"SUMO stopped: {exc}") from exc
                    plugin.step()
                    if on_step is not None:
                        on_step(plugin, conn)
                    steps += 1
                    if bar is not None:
                        bar.update(1)
                    if not plugin.pending and not plugin.active:
                        break
            finally:
                if bar is not None:
                    bar.close()
        except RunInterrupted as exc:
            outcome, reason, error = "interrupted", f"run interrupted: {exc.signal_name}", exc
        except KeyboardInterrupt:  # no handler outside the main thread
            error = RunInterrupted("SIGINT", EXIT_CODES["SIGINT"])
            outcome, reason = "interrupted", "run interrupted: SIGINT"
        except Exception as exc:
            outcome, error = "error", exc
            what = str(exc) if isinstance(exc, EhubsimError) else f"{type(exc).__name__}: {exc}"
            reason = f"run interrupted: {what}"
        finally:
            timing = Timing(steps, round(sumo_s, 3),
                            round(plugin.plugin_s, 3) if plugin else 0.0,
                            round(time.perf_counter() - wall, 3))
            closed = plugin.close(reason, timing, outcome=outcome) if plugin else None
            if closed is None:  # SUMO or the plugin did not start: nobody entered
                notes = prepared.notes
                closed = ledger.close(RunSummary(
                    outcome, reason, timing=timing,
                    not_spawned=LeftOut(sum(notes["not_spawned"].values()),
                                        dict(notes["not_spawned"])),
                    invalid_od=InvalidOD(**notes["invalid_od"]),
                    warnings=list(notes["warnings"])))
            summary = closed
            bridge.close(conn)
    if error is None and ledger.failure is not None:
        outcome, error = "error", ledger.failure
    result = RunResult(summary, list(ledger.final.values()), scenario.output)
    if error is not None:
        if isinstance(error, OutputError) or ledger.failure is not None:
            error = ledger.failure or error
        if isinstance(error, EhubsimError):
            error.result = result
        else:  # any other exception that ended the run takes it too, if it will
            with contextlib.suppress(AttributeError, TypeError):
                error.__dict__["result"] = result
        raise error
    return result


__all__ = ["RunResult", "prepare", "run"]

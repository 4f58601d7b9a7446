"""``ehubsim init``: a working scenario for your own city from a SUMO net.

It writes, into a new folder, everything a closed-loop run and a study need, each built the
way the project builds Dublin's:

* the net, copied (the folder stands alone);
* ``background.rou.xml``: background cars from SUMO's own ``randomTrips.py`` (routed by
  duarouter, ``--validate``), where the net has streets cars may drive;
* ``scenario.sumocfg``: SUMO's configuration, the pedestrian model chosen for the net (and the
  reason written beside it), the sublane model where e-cars share lanes with bikes;
* ``od_pairs.csv``: walkable O-D pairs, as many in each straight-line band fitted to the net
  (:func:`ehubsim.tools.fitted_bands`);
* ``hubs_<K>.yaml`` and ``hubs_<K/2>.yaml``: hub sites chosen by ``place`` (greedy with swaps)
  among the net's eligible ``sites`` for those O-D pairs;
* ``scenario.yaml``: an hour of demand at ``--demand`` travellers an hour over the pairs;
* ``study.yaml``: a closed-loop study comparing the two hub counts over two seeds;
* ``README.md``: what was written and how to run it.

The folder must be new or empty: nothing there is overwritten.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import InputError
from .modes import Mode
from .network import Network
from .outputs import OutputConflict, write_text


@dataclass
class Initialised:
    folder: Path
    files: list[Path] = field(default_factory=list)
    pedestrian_model: str = ""
    reason: str = ""
    background: int = 0         # background vehicles written
    hubs: dict[int, int] = field(default_factory=dict)  # layout size -> hubs chosen
    notes: list[str] = field(default_factory=list)


def random_trips_script() -> Path:
    """SUMO's ``tools/randomTrips.py``: under $SUMO_HOME, else the eclipse-sumo package's."""
    homes = [os.environ.get("SUMO_HOME")]
    try:
        import sumo  # the eclipse-sumo wheel

        homes.append(getattr(sumo, "SUMO_HOME", None))
    except ImportError:
        pass
    for home in homes:
        if home and (Path(home) / "tools" / "randomTrips.py").is_file():
            return Path(home) / "tools" / "randomTrips.py"
    raise InputError("SUMO's randomTrips.py was not found (set SUMO_HOME, or pip install "
                     "eclipse-sumo)", field="SUMO_HOME", value=os.environ.get("SUMO_HOME"))


def pedestrian_model(net: Network) -> tuple[str, str]:
    """The pedestrian model for ``net`` and why."""
    if net.walkingareas:
        return "striping", (f"the net has {net.walkingareas} walking areas: SUMO's striping "
                            "model walks them and its crossings, waiting for the walkers' "
                            "green at signals, and the plan prices the same ways")
    return "nonInteracting", ("the net has no walking areas: under striping SUMO's walkers "
                              "would jump its junctions all the same, and nonInteracting "
                              "moves them at their own speed at a fraction of the cost")


def init(net_path, folder, *, hubs: int = 10, demand_per_hour: float = 600.0,
         background_per_hour: float = 300.0, seed: int = 0, pairs: int = 200,
         hour_s: float = 3600.0, progress=None) -> Initialised:
    """Write the scenario folder (see the module's text); returns what was written."""
    say = progress or (lambda _msg: None)
    net_path = Path(net_path)
    folder = Path(folder)
    if hubs < 2:
        raise InputError("must be at least 2 (the study compares K and K/2 hubs)",
                         field="--hubs", value=hubs)
    for name, value in (("--demand", demand_per_hour), ("--background", background_per_hour)):
        if not (math.isfinite(value) and value >= 0):
            raise InputError("must be a finite number >= 0", field=name, value=value)
    if demand_per_hour <= 0:
        raise InputError("must be > 0: a scenario needs travellers", field="--demand",
                         value=demand_per_hour)
    if folder.exists() and (not folder.is_dir() or any(folder.iterdir())):
        raise OutputConflict("must be a new or empty folder (init overwrites nothing)",
                             field="-o", value=str(folder))
    net = Network(net_path)  # a net that does not load fails here, before anything is written
    from . import tools
    from .placement.api import candidates_of, choose, problem_for
    from .preferences import Preferences

    model, reason = pedestrian_model(net)
    eligible = len(tools.sites(net, (Mode.EBIKE, Mode.ESCOOTER)))
    if eligible < hubs:
        raise InputError(f"the net has {eligible} edges where a hub with e-bikes and "
                         f"e-scooters may stand (walkable and rideable, in the connected "
                         "part), fewer than the hubs asked for; see ehubsim sites",
                         file=net_path, field="--hubs", value=hubs)
    folder.mkdir(parents=True, exist_ok=True)
    done = Initialised(folder.resolve(), pedestrian_model=model, reason=reason)
    net_name = net_path.name
    shutil.copyfile(net_path, folder / net_name)
    done.files.append(folder / net_name)

    rng = np.random.default_rng(seed)
    bands = tools.fitted_bands(net)
    say(f"O-D pairs: {pairs} in bands {', '.join(f'{lo:g}-{hi:g}' for lo, hi in bands)} m")
    od = tools.write_od(folder / "od_pairs.csv", tools.sample_od(net, pairs, rng, bands))
    done.files.append(od)

    sizes = [hubs // 2, hubs]
    prefs = Preferences()
    candidates = candidates_of(net, f"sites:{min(eligible, max(4 * hubs, 40))}", seed=seed)
    problem = problem_for(net, candidates, od, prefs)
    for k in sizes:
        say(f"hub sites: choosing {k} of {len(candidates)} (place --method greedy)")
        chosen = choose(problem, k, folder / f"hubs_{k}.yaml", method="greedy")
        done.hubs[k] = len(chosen.placement.chosen)
        done.files += [chosen.layout, chosen.csv]

    routes = None
    if background_per_hour > 0:
        if not net.main_component[Mode.ECAR].any():
            done.notes.append("no background traffic: no street of the net takes cars")
        else:
            say(f"background: SUMO's randomTrips at {background_per_hour:g} cars an hour")
            done.background = _background(net_path, folder / "background.rou.xml",
                                          background_per_hour, hour_s, seed)
            if done.background:
                routes = "background.rou.xml"
                done.files.append(folder / routes)
            else:
                done.notes.append("no background traffic: randomTrips found no routable trip")
    from .runner import passing_warning

    lateral = bool(passing_warning(net, {}))  # the runner's own test, so its warning is moot
    end_s = hour_s + 1800
    done.files.append(write_text(folder / "scenario.sumocfg",
                                 _sumocfg(net_name, routes, model, reason, lateral, end_s,
                                          seed)))
    done.files.append(write_text(folder / "scenario.yaml", _scenario(
        net_name, hubs, demand_per_hour, hour_s, end_s, seed, pairs, bands)))
    done.files.append(write_text(folder / "study.yaml", _study(sizes)))
    done.files.append(write_text(folder / "README.md", _readme(done, net_name, sizes,
                                                               demand_per_hour, hour_s)))
    return done


def _background(net_path: Path, out: Path, per_hour: float, hour_s: float, seed: int) -> int:
    """Background cars by SUMO's randomTrips (fringe-weighted, routed by duarouter, only
    trips that route) written to ``out`` where there are any: returns how many."""
    script = random_trips_script()
    with tempfile.TemporaryDirectory(prefix="ehubsim-init-") as tmp:
        trips, routes = Path(tmp) / "trips.xml", Path(tmp) / out.name  # duarouter's
        # alternatives file lands beside the routes, in tmp, not in the scenario's folder
        cmd = [sys.executable, str(script), "-n", str(net_path.resolve()), "-o", str(trips),
               "-r", str(routes), "-b", "0", "-e", f"{hour_s:g}",
               "-p", f"{3600.0 / per_hour:.6g}", "--seed", str(seed), "--validate",
               "--fringe-factor", "5", "--min-distance", "300",
               "--vehicle-class", "passenger", "--prefix", "bg"]
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)
        if proc.returncode != 0 or not routes.is_file():
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
            raise InputError("SUMO's randomTrips failed: " + " | ".join(tail), file=net_path,
                             field="--background", value=per_hour)
        import xml.etree.ElementTree as ET

        n = sum(1 for el in ET.parse(routes).getroot() if el.tag in ("vehicle", "trip"))
        if n:
            shutil.move(routes, out)
    return n


def _sumocfg(net: str, routes: str | None, model: str, reason: str, lateral: bool,
             end_s: float, seed: int) -> str:
    import textwrap

    route_line = f'\n        <route-files value="{routes}"/>' if routes else ""
    comment = "\n             ".join(textwrap.wrap(f"pedestrian model: {reason}", 80))
    side = ("""
        <!-- SUMO's sublane model: e-cars pass the e-bikes they share single lanes with, as
             drivers do (in the lane model they follow them, slower than planned) -->
        <lateral-resolution value="0.8"/>""" if lateral else "")
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- written by ehubsim init -->
<configuration>
    <input>
        <net-file value="{net}"/>{route_line}
    </input>
    <time>
        <begin value="0"/>
        <end value="{end_s:g}"/>
        <step-length value="1"/>
    </time>
    <processing>
        <time-to-teleport value="300"/>
        <ignore-junction-blocker value="30"/>
        <!-- {comment} -->
        <pedestrian.model value="{model}"/>{side}
    </processing>
    <report>
        <no-step-log value="true"/>
        <no-warnings value="true"/>
    </report>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
</configuration>
"""


def _scenario(net: str, hubs: int, per_hour: float, hour_s: float, end_s: float, seed: int,
              pairs: int, bands) -> str:
    band_text = ", ".join(f"{lo:g}-{hi:g}" for lo, hi in bands)
    return f"""# Written by ehubsim init on {net}: one hour of travellers at {per_hour:g} an hour
# over {pairs} O-D pairs (straight-line bands {band_text} m), {hubs} hubs chosen by place.
# Travellers spawn during the first hour; the run goes on until {end_s:g} s so late trips end.
sumo:
  config: scenario.sumocfg
  end_s: {end_s:g}
hubs: hubs_{hubs}.yaml
demand:
  od: od_pairs.csv
  rates:
    - {{begin_s: 0, end_s: {hour_s:g}, per_hour: {per_hour:g}}}
profiles:
  - {{name: neutral, share: 0.7}}
  - {{name: active, share: 0.3, alpha: {{walk: 0.9, ebike: 0.8}}, ban: [ecar]}}
router:
  algorithm: exact
policies:
  reservation: {{ebike: none, escooter: none, ecar: hold}}
seed: {seed}
output: out/run
"""


def _study(sizes) -> str:
    layouts = ", ".join(f"hubs_{k}.yaml" for k in sizes)
    return f"""# Written by ehubsim init: the closed loop with {' and '.join(map(str, sizes))} hubs,
# two seeds each, paired against the smaller layout.  Run: ehubsim study study.yaml
kind: closed-loop
base: scenario.yaml
factors:
  layout: [{layouts}]
seeds: 2
baseline: {{layout: hubs_{min(sizes)}}}
output: out/study
"""


def _readme(done: Initialised, net: str, sizes, per_hour: float, hour_s: float) -> str:
    lines = [f"# An ehubsim scenario on {net}", "",
             "Written by `ehubsim init`. Run it and read its summary:", "",
             "    ehubsim run scenario.yaml          # the ledger in out/run",
             "    ehubsim report out/run             # plots and the map",
             "    ehubsim study study.yaml           # the two hub counts compared", "",
             "| file | what |", "|---|---|",
             f"| `{net}` | the SUMO net (a copy) |",
             f"| `scenario.sumocfg` | SUMO's configuration: pedestrian model "
             f"`{done.pedestrian_model}` ({done.reason}) |"]
    if done.background:
        lines.append(f"| `background.rou.xml` | {done.background} background cars in "
                     f"{hour_s:g} s, SUMO's randomTrips.py, routed by duarouter |")
    lines += ["| `od_pairs.csv` | walkable O-D pairs, as many per straight-line band "
              "(`ehubsim od sample`) |"]
    for k in sizes:
        lines.append(f"| `hubs_{k}.yaml`, `hubs_{k}.csv` | {done.hubs[k]} hub sites chosen by "
                     "`ehubsim place --method greedy`, and its steps |")
    lines += [f"| `scenario.yaml` | the closed loop: {per_hour:g} travellers an hour |",
              "| `study.yaml` | a closed-loop study of the hub counts |", ""]
    lines += [f"Note: {n}." for n in done.notes]
    return "\n".join(lines) + "\n"

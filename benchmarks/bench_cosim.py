"""Closed-loop benchmark: the Dublin City Centre scenario (one hour of demand, background traffic).

    python benchmarks/bench_cosim.py [SCENARIO.yaml]

Prints the wall time split into SUMO stepping and plugin work (the plugin's share of SUMO's
own stepping time is the figure the target is set on), routings per second, and planned versus
realised travel times. Both times are measured in the same process and the same run.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from ehubsim.runner import run
from ehubsim.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ROOT / "sumo_scenarios" / "dublin_cc" / "scenario.yaml"


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    scenario = load_scenario(argv[0] if argv else DEFAULT)
    t = time.perf_counter()
    s = run(scenario)
    wall = time.perf_counter() - t
    sumo, plugin = s["sumo_step_s"], s["plugin_s"]
    router = s["router_ms"]
    print(f"scenario {scenario.path.name}: {s['travellers']} travellers over "
          f"{s['steps']} simulated seconds")
    print(f"wall {wall:.1f} s (set-up and SUMO start {wall - s['wall_s']:.1f} s, loop "
          f"{s['wall_s']:.1f} s): SUMO stepping {sumo:.1f} s, plugin {plugin:.1f} s "
          f"= {plugin / sumo:.1%} of SUMO's stepping time (target <= 25%)")
    print(f"router: {router['routings']} routings, {router['total_s']:.2f} s in total, median "
          f"{router['median']:.3f} ms = {1e3 / router['median']:.0f} routings/s "
          f"(target >= 300/s); {router['routings'] / plugin:.0f} routings per plugin second")
    p, r = s["planned_travel_time_s"], s["realised_travel_time_s"]
    print(f"travel time of completed trips: planned median {p['median']:.0f} s, realised "
          f"median {r['median']:.0f} s (ratio {r['median'] / p['median']:.2f}); mean "
          f"{p['mean']:.0f} s vs {r['mean']:.0f} s")
    print(f"completed {s['completed']} ({s['completion_rate']:.1%}), failed {s['failed']}, "
          f"teleported {s['teleported']}; replans {s['replans']}, stock-outs "
          f"{s['stockouts']}, full docks {s['full_dock_events']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

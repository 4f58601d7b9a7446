"""The main job: route the Dublin City Centre study's 500 O-D pairs through the 100 Dublin Bikes
hubs with the exact router, print a summary and write one JSON line per pair.

    python run_sim.py [OUT.jsonl]        (default: out/dublin_cc_routes.jsonl)
"""

import sys
from pathlib import Path

from ehubsim.cli import main

ROOT = Path(__file__).resolve().parent
SCENARIO = ROOT / "sumo_scenarios" / "dublin_cc"

if __name__ == "__main__":
    out = Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "out" / "dublin_cc_routes.jsonl")
    out.parent.mkdir(parents=True, exist_ok=True)
    raise SystemExit(main(["route", str(SCENARIO / "dcc.net.xml.gz"),
                           "--hubs", str(ROOT / "hub_layouts" / "dublin_bikes_100.yaml"),
                           "--od", str(SCENARIO / "od_pairs.csv"), "--out", str(out)]))

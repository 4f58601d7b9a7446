"""The main job: a closed-loop run, headless, with a progress bar, a printed summary and the
ledger written to the scenario's output folder.

    python run_sim.py [SCENARIO.yaml]     (default: one hour of Dublin City Centre)
"""

import sys

from ehubsim.cli import main

if __name__ == "__main__":
    raise SystemExit(main(["run", *sys.argv[1:]]))

"""Run the default scenario headless: ``python run_sim.py [SCENARIO.yaml]``."""

from ehubsim.cli import main

if __name__ == "__main__":
    raise SystemExit(main(["run", *__import__("sys").argv[1:]]))

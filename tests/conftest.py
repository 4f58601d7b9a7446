from __future__ import annotations

from pathlib import Path

import pytest

from ehubsim.hubs import HubState, parse_hubs
from ehubsim.modes import mode_params, planning_params
from ehubsim.network import Network
from ehubsim.routing import make_router

from .oracle import Oracle

NETS = Path(__file__).parent / "nets"
ROOT = Path(__file__).parent.parent


@pytest.fixture(scope="session")
def range_net():
    return Network(NETS / "range.net.xml")


@pytest.fixture(scope="session")
def grid_net():
    return Network(NETS / "grid.net.xml")


@pytest.fixture(scope="session")
def dublin_net():
    """Dublin City Centre, read once (live speeds untouched: tests that change them build
    their own)."""
    return Network(ROOT / "sumo_scenarios" / "dublin_cc" / "dcc.net.xml.gz")


@pytest.fixture(scope="session")
def range_oracle():
    return Oracle(NETS / "range.net.xml", mode_params())


@pytest.fixture(scope="session")
def grid_oracle():
    return Oracle(NETS / "grid.net.xml", mode_params())


#: a plan for a simulator that ends each edge's walk late (SUMO's nonInteracting model at a 2 s
#: step: each edge walked costs 2 s more), whose drivers dawdle and start from a standstill,
#: with calibrated junction delays and speed factors: every router and the oracle price them
STEPPED = planning_params(mode_params({
    "walk": {"speed_factor": 0.9}, "ebike": {"junction_s": 1.5, "speed_factor": 0.95},
    "escooter": {"junction_s": 0.5}, "ecar": {"junction_s": 2.5, "speed_factor": 0.8}}),
    "nonInteracting", 2.0)


@pytest.fixture(scope="session")
def stepped_net():
    return Network(NETS / "grid.net.xml", STEPPED)


@pytest.fixture(scope="session")
def stepped_oracle():
    return Oracle(NETS / "grid.net.xml", STEPPED)


def build(net, entries, algorithm="exact"):
    hubs = parse_hubs(entries, net)
    state = HubState(hubs, net.params)
    return hubs, state, make_router(net, state, algorithm=algorithm)


def stock_of(state):
    """{(hub id, mode): (best soc or None, free docks)} for the oracle."""
    out = {}
    for i, mode in state.slots():
        soc = state.best_soc[mode][i]
        out[(state.hubs[i].id, mode)] = (None if soc < 0 else float(soc),
                                         int(state.free_docks[mode][i]))
    return out

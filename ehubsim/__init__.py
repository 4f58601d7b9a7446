"""ehubsim: plan and simulate trips through shared e-mobility hubs in Eclipse SUMO.

    from ehubsim import Network, load_layout, HubState, make_router, Place, Preferences
    from ehubsim import load_scenario, run          # the closed loop; run() -> RunResult
"""

import importlib
from typing import TYPE_CHECKING

from .errors import (
    EhubsimError,
    InputError,
    LayoutError,
    NetworkError,
    ODError,
    OutputError,
    ProfileError,
    RunInterrupted,
    ScenarioError,
    SimulationError,
    SolverError,
)

if TYPE_CHECKING:
    from .hubs import Hub, HubCounters, HubState, load_layout, parse_hubs
    from .journey import Journey, Leg, Place, Status
    from .loop import EhubPlugin
    from .modes import Mode, mode_params
    from .network import Network
    from .preferences import Preferences
    from .routing import Algorithm, Router, make_router
    from .runner import RunResult, run
    from .scenario import Scenario, load_scenario
    from .summary import Fidelity, RunSummary

#: what ``from ehubsim import X`` loads X from, when first asked (``import ehubsim`` alone loads
#: no numba, HiGHS, SUMO, Dask or matplotlib)
_LAZY = {
    **dict.fromkeys(("Hub", "HubCounters", "HubState", "load_layout", "parse_hubs"), ".hubs"),
    **dict.fromkeys(("Journey", "Leg", "Place", "Status"), ".journey"),
    **dict.fromkeys(("Mode", "mode_params"), ".modes"),
    "Network": ".network", "EhubPlugin": ".loop", "Preferences": ".preferences",
    **dict.fromkeys(("Algorithm", "Router", "make_router"), ".routing"),
    **dict.fromkeys(("RunResult", "run"), ".runner"),
    **dict.fromkeys(("Scenario", "load_scenario"), ".scenario"),
    **dict.fromkeys(("Fidelity", "RunSummary"), ".summary"),
}


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))


__version__ = "0.2.0"

__all__ = [
    "Algorithm", "EhubPlugin", "EhubsimError", "Fidelity", "Hub", "HubCounters", "HubState",
    "InputError", "Journey", "LayoutError", "Leg", "Mode", "Network", "NetworkError", "ODError",
    "OutputError", "Place", "Preferences", "ProfileError", "Router", "RunInterrupted", "RunResult",
    "RunSummary", "Scenario", "ScenarioError", "SimulationError", "SolverError", "Status",
    "load_layout", "load_scenario", "make_router", "mode_params", "parse_hubs", "run",
]

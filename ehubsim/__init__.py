"""ehubsim: plan and simulate trips through shared e-mobility hubs in Eclipse SUMO.

    from ehubsim import Network, load_layout, HubState, make_router, Place, Preferences
    from ehubsim import load_scenario, run          # the closed loop; run() -> RunResult
"""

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
from .hubs import Hub, HubCounters, HubState, load_layout, parse_hubs
from .journey import Journey, Leg, Place, Status
from .modes import Mode, mode_params
from .network import Network
from .plugin import EhubPlugin
from .preferences import Preferences
from .routing import Algorithm, Router, make_router
from .runner import RunResult, run
from .scenario import Scenario, load_scenario

__version__ = "0.2.0"

__all__ = [
    "Algorithm", "EhubPlugin", "EhubsimError", "Hub", "HubCounters", "HubState", "InputError",
    "Journey", "LayoutError", "Leg", "Mode", "Network", "NetworkError", "ODError",
    "OutputError", "Place", "Preferences", "ProfileError", "Router", "RunInterrupted",
    "RunResult", "Scenario", "ScenarioError", "SimulationError", "SolverError", "Status",
    "load_layout", "load_scenario", "make_router", "mode_params", "parse_hubs", "run",
]

"""ehubsim: plan and simulate trips through shared e-mobility hubs in Eclipse SUMO."""

from .errors import EhubsimError, InputError, LayoutError
from .hubs import Hub, HubState, load_layout
from .journey import Journey, Leg, Place, Status
from .modes import Mode, mode_params
from .network import Network
from .preferences import Preferences
from .routing import Algorithm, make_router

__version__ = "0.1.0"

__all__ = [
    "Algorithm", "EhubsimError", "Hub", "HubState", "InputError", "Journey", "LayoutError",
    "Leg", "Mode", "Network", "Place", "Preferences", "Status", "load_layout", "make_router",
    "mode_params",
]

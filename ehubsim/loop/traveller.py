"""A traveller of the closed loop: its phases, the events that move it between them (one table,
:data:`TRANSITIONS`), and what it carries: its plan, its rental, its stages in SUMO."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from ..demand import TravellerSpec
from ..journey import Leg
from ..ledger import RealisedLeg, TripRecord
from ..modes import Mode
from ..preferences import Preferences
from ..sumo_bridge import WAIT_S, Stage

PUSHED = (Mode.EBIKE, Mode.ESCOOTER)  #: the modes a rider can get off and walk
#: how often persons and rentals removed by SUMO are looked for (a list of each); a rider is
#: looked at on its vehicle's arrival, else once its vehicle is gone from this list
_PRESENCE_CHECK_S = 30.0
_RECHECK_S = 1.0  #: how often a walker past its earliest arrival is looked at
assert _PRESENCE_CHECK_S < WAIT_S / 2  # a decision-point wait must outlast the plugin's look
# every tuned behaviour (the speed lag, the departure gap, re-routing, lane ends, held lanes,
# the crossing, the exit wait, dismounting, replans per step) is a policy: ehubsim.policies


class Phase(enum.Enum):
    """Where a traveller is (its value says so in a failure's reason)."""

    SPAWNED = "spawned"
    TO_PICKUP = "walking to a pickup hub"
    UNLOCKING = "unlocking a vehicle at a hub"
    RIDING = "riding"
    PUSHING = "walking a vehicle to its drop-off hub"
    FINAL_WALK = "walking to the destination"


class Event(enum.Enum):
    """What moves a traveller from one phase to the next (the plugin hands SUMO its stages)."""

    WALK_TO_HUB = "walks to a hub (to pick up, or on after a stock-out)"
    WALK_HOME = "walks to the destination"
    UNLOCK = "waits at a hub while its vehicle is unlocked or its exit is busy"
    BOARD = "boards its vehicle"
    GET_OFF = "gets off in a queue that stands and walks the vehicle on"


_AT_HUB = frozenset({Phase.TO_PICKUP, Phase.RIDING, Phase.PUSHING})  # it stands at a hub
#: the traveller's state machine: event -> (the phases it may happen in, the phase after it).
#: Arrivals end a phase (at a hub: the next event; at the destination, or leaving SUMO: the
#: traveller's one final record), as do the failures any phase may end in.
TRANSITIONS: dict[Event, tuple[frozenset[Phase], Phase]] = {
    Event.WALK_TO_HUB: (_AT_HUB | {Phase.SPAWNED}, Phase.TO_PICKUP),
    Event.WALK_HOME: (_AT_HUB | {Phase.SPAWNED}, Phase.FINAL_WALK),
    Event.UNLOCK: (_AT_HUB, Phase.UNLOCKING),
    Event.BOARD: (_AT_HUB | {Phase.UNLOCKING}, Phase.RIDING),
    Event.GET_OFF: (frozenset({Phase.RIDING}), Phase.PUSHING),
}


@dataclass
class Rental:
    vehicle: str        # fleet vehicle id
    sumo_id: str        # the SUMO vehicle carrying it on this ride
    mode: Mode
    from_hub: int
    to_hub: int
    soc: float
    dock_held: bool
    route: np.ndarray  # edge indices of the vehicle's route
    exit: tuple[int, str] = (-1, "")  # (hub, edge) it leaves from
    arrived: bool = False
    walked_m: float = 0.0  # the walk to the drop-off hub of a rider who got off on the way
    planned_s: float | None = None  # its moving time as planned at pace 1; None: not the plan's
    boarded_s: float | None = None  # when its rider boarded


@dataclass
class PlannedLeg:
    """A leg still to travel, with what is held for it: the vehicle at its pickup hub (its id)
    and a dock at its drop-off hub."""

    leg: Leg
    vehicle: str | None = None
    dock: bool = False
    pace: float = 1.0  # the mode's pace it was planned at (:mod:`ehubsim.loop.pace`)
    expected: float | None = None  # vehicles expected at the pickup hub on arrival, as planned
    arrival_s: float | None = None  # the planned arrival at the pickup hub


@dataclass
class Traveller:
    spec: TravellerSpec
    prefs: Preferences
    record: TripRecord
    plan: list[PlannedLeg] = field(default_factory=list)
    phase: Phase = Phase.SPAWNED
    rental: Rental | None = None
    current: RealisedLeg | None = None
    inserted: bool = False
    spawn_s: float = 0.0
    token: int = 0  # bumps whenever a new stage is handed to SUMO
    #: handles of the stages handed to SUMO, by role ("hub": the wait at a hub that ends the
    #: walk or the ride; "walk"; "cross", "unlock", "ride": a rental's stages before it)
    stages: dict[str, Stage] = field(default_factory=dict)
    rides: int = 0
    replan_at_dock: bool = False
    replans_now: int = 0
    stockouts: int = 0

    @property
    def ride(self) -> Rental:
        """The rental of a rider (from unlocking to docking); asking a traveller without one
        is a state error."""
        if self.rental is None:
            raise RuntimeError(f"traveller {self.spec.id} has no rental ({self.phase.value})")
        return self.rental

    def move(self, event: Event) -> None:
        """Take ``event``: the phase it leads to, if the traveller's phase allows it."""
        allowed, after = TRANSITIONS[event]
        if self.phase not in allowed:
            raise RuntimeError(f"traveller {self.spec.id}: {event.name} is no event of "
                               f"{self.phase.name}")
        self.phase = after

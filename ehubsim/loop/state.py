"""What the parts of the closed loop share: :class:`LoopState` declares the plugin's state and
the steps one part calls in another, so that each part (a mixin of
:class:`~ehubsim.loop.plugin.EhubPlugin`) says what it relies on and a type checker can hold it
to that. Nothing here runs: :class:`EhubPlugin` sets the state and its parts define the
steps."""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..gbfs import FeedWriter
    from ..hubs import HubCounters, HubState
    from ..journey import Leg, Place
    from ..ledger import Ledger, TripRecord
    from ..modes import Mode
    from ..network import Network
    from ..policies import Policies
    from ..preferences import Preferences
    from ..routing import Router
    from ..scenario import Scenario
    from ..sumo_bridge import SumoBridge
    from .outlook import Outlook
    from .pace import Pace
    from .traveller import Traveller
    from .vans import Vans


class LoopState:
    """The closed loop's state (set by :class:`~ehubsim.loop.plugin.EhubPlugin`)."""

    sc: Scenario
    policy: Policies
    net: Network
    state: HubState
    router: Router
    bridge: SumoBridge
    ledger: Ledger
    gbfs: FeedWriter | None
    hub_index: dict[str, int]
    profiles: dict[str, Preferences]
    patience: dict[str, int | None]  #: stock-outs a profile bears before it walks
    walk_only: dict[str, Preferences]  #: each profile's preferences with every vehicle banned
    notes: dict
    now: float
    active: dict[str, Traveller]  #: SUMO person id -> traveller under way
    rentals: dict[str, Traveller]  #: SUMO vehicle id -> rider
    pending: list
    counts: HubCounters
    initial_stock: dict[tuple[int, Mode], int]
    lost: Counter  #: (mode, reason) of vehicles that never came back
    spawned: int
    gave_up: int
    rerouted: int
    lane_ends: int
    dismounted: int
    exits_closed: int
    router_ms: list[float]
    plugin_s: float
    closed: bool
    _leaving: dict[int, list[float]]  #: hub -> when its rentals leave, sorted
    _inserting: dict[tuple[int, str], str]  #: (hub, edge) -> rental boarded, not yet inserted
    _closed_exits: set[tuple[int, Mode]]
    _edge_step_s: float
    _speeds_due: tuple[float, np.ndarray, dict] | None
    pace: Pace
    _chargers: bool
    outlook: Outlook
    expected_stockouts: int
    vans: Vans | None

    if TYPE_CHECKING:  # the steps one part calls in another (defined by the parts)
        def _pid(self, traveller_id: str) -> str: ...
        def _later(self, tr: Traveller, when: float) -> None: ...
        def _route(self, record: TripRecord, origin: Place, dest: Place, prefs): ...
        def _release(self, tr: Traveller) -> None: ...
        def _next_leg(self, tr: Traveller, now: float, *, initial: bool = False,
                      wait_s: float = 0.0) -> None: ...
        def _walk_end(self, tr: Traveller, leg: Leg, start: float) -> float: ...
        def _replan(self, tr: Traveller, hub: int, now: float, why: str, *, count=True,
                    wait_s: float = 0.0) -> None: ...
        def _close_leg(self, tr: Traveller, now: float, distance_m: float,
                       energy_wh=0.0) -> None: ...
        def _finish(self, tr: Traveller, status: str, reason: str, now: float, *,
                    ending: bool = False) -> None: ...
        def _end_ride(self, tr: Traveller, now: float) -> None: ...
        def _cross(self, tr: Traveller, pid: str, edge: str, pos: float) -> float: ...
        def _leave_at(self, hub: int, now: float, earliest: float) -> float: ...
        def _off_net(self, on_net: set[str]) -> list[tuple[str, Traveller]]: ...

"""Live hub state: holds, pickups, drop-offs and charging keep stock within [0, docks]."""

from __future__ import annotations

import pytest

from ehubsim.hubs import HubState, parse_hubs
from ehubsim.modes import Mode

BIKE = Mode.EBIKE


@pytest.fixture
def state(grid_net):
    hubs = parse_hubs([{"id": "a", "edge": "x00", "modes": {
        "ebike": {"vehicles": 3, "docks": 4, "soc": [0.2, 0.9, 0.5]}}}], grid_net)
    return HubState(hubs, grid_net.params)


def test_holds_take_the_best_vehicle_and_hide_it(state):
    v = state.hold_vehicle(0, BIKE)
    assert state.soc[v] == 0.9
    assert state.available(0, BIKE) == 2 and state.stock(0, BIKE) == 3
    assert state.best_soc[BIKE][0] == 0.5  # what routers see
    assert state.take(0, BIKE, v) == v and state.stock(0, BIKE) == 2
    state.release_vehicle(0, BIKE, "a/ebike/0")
    assert state.available(0, BIKE) == 2


def test_docks_and_dock_holds(state):
    assert state.free_docks[BIKE][0] == 1
    assert state.hold_dock(0, BIKE)
    assert state.free_docks[BIKE][0] == 0 and not state.hold_dock(0, BIKE)
    assert not state.can_dock(0, BIKE) and state.can_dock(0, BIKE, held=True)
    with pytest.raises(RuntimeError, match="no free dock"):
        state.dock(0, BIKE, "x", 0.5)
    state.dock(0, BIKE, "x", 0.5, held=True)
    assert state.stock(0, BIKE) == 4 == state.docks(0, BIKE)
    assert state.dock_holds(0, BIKE) == 0


def test_charging_is_capped_at_full_and_tells_the_routers(state, grid_net):
    changed = state.watch()
    state.charge(3600.0)  # 100 W for an hour into a 450 Wh battery: +0.222
    socs = sorted(state.soc[v] for v in state.docked(0, BIKE))
    assert socs == pytest.approx([0.2 + 100 / 450, 0.5 + 100 / 450, 1.0])
    assert 0 in changed[BIKE]
    state.charge(10 * 3600.0)
    assert all(state.soc[v] == 1.0 for v in state.docked(0, BIKE))


def test_router_sees_holds(state, grid_net):
    from ehubsim.journey import Place
    from ehubsim.preferences import Preferences
    from ehubsim.routing import make_router

    router = make_router(grid_net, state)
    for _ in range(3):
        state.hold_vehicle(0, BIKE)
    assert state.best_soc[BIKE][0] == -1.0
    j = router.route(Place("x00", 10), Place("x33", 10), Preferences())
    assert BIKE not in j.modes


def test_a_closed_hub_mode_rents_nothing_new_but_keeps_holds_and_returns(state):
    held = state.hold_vehicle(0, BIKE)
    changed = state.watch()
    state.close(0, BIKE)
    assert state.closed(0, BIKE) and 0 in changed[BIKE]  # routers refresh
    assert state.available(0, BIKE) == 0 and state.best_soc[BIKE][0] == -1.0
    assert state.take(0, BIKE, held) == held  # a held vehicle is still handed over
    state.dock(0, BIKE, "x", 0.7)  # returns are taken
    assert state.stock(0, BIKE) == 3 and state.best_soc[BIKE][0] == -1.0
    state.close(0, BIKE, closed=False)
    assert state.available(0, BIKE) == 3 and state.best_soc[BIKE][0] == 0.7


def test_a_watcher_sees_every_changed_hub_until_it_is_dropped(state):
    """The tables refresh only the rows of hubs whose stock or charge changed: each reader's
    sets get every change (two readers, each emptying its own), and a dropped reader is
    forgotten rather than fed for the rest of the run."""
    import gc

    first, second = state.watch(), state.watch()
    v = state.hold_vehicle(0, BIKE)
    assert first[BIKE] == {0} == second[BIKE] and not first[Mode.ECAR]
    first[BIKE].clear()
    state.take(0, BIKE, v)
    state.charge(600.0)
    assert first[BIKE] == {0} == second[BIKE]
    del second
    gc.collect()
    assert len(state._watchers) == 1

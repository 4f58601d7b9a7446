"""The traveller's state machine: one table of phases and events, followed by every traveller
of a real closed-loop run."""

from __future__ import annotations

from collections import Counter

import pytest

from ehubsim.loop import TRANSITIONS, Event, Phase, Traveller
from ehubsim.runner import run

from .helpers import BIKES_ONLY, HUB_A, HUB_B, HUB_C, TWO_RIDERS, scenario


def test_an_event_a_phase_does_not_allow_is_refused():
    tr = Traveller(spec=type("S", (), {"id": "t"})(), prefs=None, record=None)
    assert tr.phase is Phase.SPAWNED
    with pytest.raises(RuntimeError, match="BOARD is no event of SPAWNED"):
        tr.move(Event.BOARD)
    tr.move(Event.WALK_TO_HUB)
    tr.move(Event.BOARD)
    with pytest.raises(RuntimeError, match="UNLOCK is no event of SPAWNED"):
        Traveller(spec=type("S", (), {"id": "u"})(), prefs=None, record=None).move(Event.UNLOCK)
    assert tr.phase is Phase.RIDING


def test_every_phase_but_the_first_is_reached_and_every_event_leads_somewhere():
    reached = {after for _, after in TRANSITIONS.values()}
    assert reached == set(Phase) - {Phase.SPAWNED}
    assert all(allowed for allowed, _ in TRANSITIONS.values())


def test_the_travellers_of_a_run_follow_the_table(tmp_path, monkeypatch):
    moves: Counter = Counter()
    real = Traveller.move

    def watched(self, event):
        moves[(self.phase, event)] += 1
        real(self, event)

    monkeypatch.setattr(Traveller, "move", watched)
    sc = scenario(tmp_path, hubs=[HUB_A, HUB_B, HUB_C], trips=TWO_RIDERS,
                  profiles=[BIKES_ONLY])
    summary = run(sc).summary
    assert summary.completed == 2
    for (phase, event), _ in moves.items():
        assert phase in TRANSITIONS[event][0]
    # both rode from A: walk there, board, ride (one on from a full B), walk home
    assert moves[(Phase.SPAWNED, Event.WALK_TO_HUB)] == 2
    assert moves[(Phase.TO_PICKUP, Event.BOARD)] + moves[(Phase.UNLOCKING, Event.BOARD)] == 2
    assert sum(n for (p, e), n in moves.items() if e is Event.WALK_HOME) == 2

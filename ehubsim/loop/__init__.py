"""The closed loop: :class:`~.plugin.EhubPlugin`, a SUMO step listener, and its parts: the
traveller's state machine (:mod:`.traveller`), rides (:mod:`.rides`), hub exits (:mod:`.exits`),
the un-jamming policies (:mod:`.unjam`) and the bookkeeping (:mod:`.books`)."""

from .plugin import EhubPlugin
from .traveller import TRANSITIONS, Event, Phase, Traveller

__all__ = ["TRANSITIONS", "EhubPlugin", "Event", "Phase", "Traveller"]

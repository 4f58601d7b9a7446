"""Pieces of the model shared by every algorithm."""

from __future__ import annotations

from ..modes import Mode
from ..network import Network


def change_time_s(net: Network, before: Mode, after: Mode) -> float:
    """D(h, before -> after): dock the first mode's vehicle, unlock the second's."""
    return net.params[before].dropoff_s + net.params[after].pickup_s

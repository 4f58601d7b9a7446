"""Pieces of the model shared by every algorithm."""

from __future__ import annotations

import numpy as np

from ..modes import Mode
from ..network import Network


def change_time_s(net: Network, before: Mode, after: Mode) -> float:
    """D(h, before -> after): dock the first mode's vehicle, unlock the second's and get it up
    to speed (``start_s``)."""
    p = net.params[after]
    return net.params[before].dropoff_s + p.pickup_s + (p.start_s or 0.0)


def hub_sides(net: Network, h_edge: np.ndarray, h_pos: np.ndarray, mode: Mode
              ) -> tuple[np.ndarray, np.ndarray]:
    """(k, 2) edges and positions where a ride of ``mode`` may leave or reach each hub: its own
    edge, and on a two-way street the other edge at the same point (-1 where there is none),
    as a rider wheels the vehicle across the street rather than ride to a junction to turn.
    Walking reaches a hub at its own point; crossing to the other edge there is free in the
    plan (the closed loop walks it in SUMO as a 1 s stage)."""
    other, pos = net.far_side(h_edge, h_pos, mode)
    return (np.stack([h_edge, other], axis=1).astype(np.int64),
            np.stack([np.asarray(h_pos, dtype=float), pos], axis=1))


def side_pos(edges: np.ndarray, pos: np.ndarray, hub: int, edge: int) -> float:
    """The position of ``hub`` on ``edge``, one of its sides (:func:`hub_sides`)."""
    return float(pos[hub, 0] if edges[hub, 0] == edge else pos[hub, 1])

"""Leg geometry shared by all algorithms: distances and times of an edge sequence."""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..journey import Leg
from ..modes import Mode
from ..network import Network


def walk_distance_m(net: Network, edges: Sequence[str], from_pos: float, to_pos: float) -> float:
    """Shortest walk along ``edges`` (each walked in either direction, consecutive edges
    sharing a junction) from ``from_pos`` on the first to ``to_pos`` on the last; inf if the
    sequence is not a walk."""
    idx = [net.edge_index[e] for e in edges]
    if len(idx) == 1:
        return abs(to_pos - from_pos)
    first = idx[0]
    # cost of standing at (edge end) after each edge: end junction -> distance
    reach = {int(net.from_node[first]): from_pos,
             int(net.to_node[first]): net.length_m[first] - from_pos}
    for i in idx[1:-1]:
        u, v, length = int(net.from_node[i]), int(net.to_node[i]), net.length_m[i]
        nxt = {}
        if u in reach:
            nxt[v] = min(nxt.get(v, math.inf), reach[u] + length)
        if v in reach:
            nxt[u] = min(nxt.get(u, math.inf), reach[v] + length)
        reach = nxt
    last = idx[-1]
    best = math.inf
    if int(net.from_node[last]) in reach:
        best = min(best, reach[int(net.from_node[last])] + to_pos)
    if int(net.to_node[last]) in reach:
        best = min(best, reach[int(net.to_node[last])] + net.length_m[last] - to_pos)
    return float(best)


def ride_pieces(net: Network, edges: Sequence[str], from_pos: float, to_pos: float):
    """(edge index, metres ridden on it) along a directed ride."""
    idx = [net.edge_index[e] for e in edges]
    if len(idx) == 1:
        return [(idx[0], to_pos - from_pos)]
    pieces = [(idx[0], net.length_m[idx[0]] - from_pos)]
    pieces += [(i, net.length_m[i]) for i in idx[1:-1]]
    pieces.append((idx[-1], to_pos))
    return pieces


def ride_distance_time(net: Network, mode: Mode, edges: Sequence[str], from_pos: float,
                       to_pos: float) -> tuple[float, float]:
    """(distance m, time s) of a ride along ``edges`` at the network's planning speeds."""
    speed = net.ride_speed_mps(mode)
    dist = time = 0.0
    for i, metres in ride_pieces(net, edges, from_pos, to_pos):
        dist += metres
        time += metres / speed[i]
    return float(dist), float(time)


def make_leg(net: Network, mode: Mode, edges: Sequence[str], from_pos: float, to_pos: float,
             from_hub: str | None = None, to_hub: str | None = None) -> Leg:
    """A leg with its distance, time and energy computed from its edges."""
    if mode is Mode.WALK:
        dist = walk_distance_m(net, edges, from_pos, to_pos)
        time = dist / net.params[Mode.WALK].speed_mps
        energy = 0.0
    else:
        dist, time = ride_distance_time(net, mode, edges, from_pos, to_pos)
        energy = net.params[mode].energy_wh(dist)
    return Leg(mode, tuple(edges), float(from_pos), float(to_pos), dist, time, energy,
               from_hub, to_hub)


def change_time_s(net: Network, before: Mode, after: Mode) -> float:
    """D(h, before -> after): dock the first mode's vehicle, unlock the second's."""
    return net.params[before].dropoff_s + net.params[after].pickup_s


def journey_cost(net: Network, legs: Sequence[Leg], factor) -> tuple[float, float]:
    """(cost, travel time s) of legs: sum of factor(mode) * time plus change times."""
    cost = time = 0.0
    for n, leg in enumerate(legs):
        cost += factor(leg.mode) * leg.time_s
        time += leg.time_s
        if n:
            d = change_time_s(net, legs[n - 1].mode, leg.mode)
            cost += d
            time += d
    return cost, time

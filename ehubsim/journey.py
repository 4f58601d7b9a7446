"""Journeys and legs: frozen values, units in the names, with their row and JSON forms."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from .modes import Mode


class Status(str, enum.Enum):
    """Outcome of one routing query; every algorithm maps its own outcomes onto these."""

    OK = "ok"                  #: a journey, optimal for an exact algorithm
    NO_JOURNEY = "no_journey"  #: proven: no journey satisfies the constraints
    INVALID = "invalid"        #: the query itself is bad (unknown edge, origin == destination)
    TIME_LIMIT = "time_limit"  #: the solver stopped before it could answer; no journey given

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class Place:
    """A point of the network: an edge and a position (m) along it."""

    edge: str
    pos_m: float


@dataclass(frozen=True)
class Leg:
    """One leg of a journey: a single mode from one point to another.

    ``edges`` is the SUMO route of the leg (for walks: consecutive pedestrian edges sharing a
    junction); it starts at ``from_pos_m`` on ``edges[0]`` and ends at ``to_pos_m`` on
    ``edges[-1]``. Ride legs start at ``from_hub`` and end at ``to_hub``.
    """

    mode: Mode
    edges: tuple[str, ...]
    from_pos_m: float
    to_pos_m: float
    distance_m: float
    time_s: float
    energy_wh: float = 0.0
    from_hub: str | None = None
    to_hub: str | None = None

    @property
    def from_edge(self) -> str:
        return self.edges[0]

    @property
    def hubs(self) -> tuple[str, str]:
        """(pickup hub, drop-off hub) of a ride leg (a walk has none: a ValueError)."""
        if self.from_hub is None or self.to_hub is None:
            raise ValueError(f"this {self.mode.value} leg has no hubs")
        return self.from_hub, self.to_hub

    @property
    def to_edge(self) -> str:
        return self.edges[-1]

    def as_dict(self) -> dict:
        return {
            "mode": self.mode.value, "from_edge": self.from_edge, "to_edge": self.to_edge,
            "edges": list(self.edges), "from_pos_m": round(self.from_pos_m, 3),
            "to_pos_m": round(self.to_pos_m, 3), "from_hub": self.from_hub,
            "to_hub": self.to_hub, "distance_m": round(self.distance_m, 3),
            "time_s": round(self.time_s, 3), "energy_wh": round(self.energy_wh, 4),
        }


@dataclass(frozen=True)
class Journey:
    """The answer to one query.

    ``cost`` is the objective (sum of alpha * leg time plus change times, seconds);
    ``travel_time_s`` is the same with alpha = 1, i.e. the real time including docking and
    unlocking. ``exact`` is False for heuristic algorithms, whose journeys may not be optimal.
    ``fallback`` is True where a heuristic's own search found no journey and this one is the
    walk-only candidate the model always has.
    """

    status: Status
    legs: tuple[Leg, ...] = ()
    cost: float = float("inf")
    travel_time_s: float = float("inf")
    algorithm: str = "exact"
    exact: bool = True
    solve_ms: float = 0.0
    reason: str = ""
    fallback: bool = False

    @property
    def transitions(self) -> int:
        return max(len(self.legs) - 1, 0)

    @property
    def modes(self) -> tuple[Mode, ...]:
        return tuple(leg.mode for leg in self.legs)

    @property
    def ok(self) -> bool:
        return self.status is Status.OK

    def as_dict(self, query_id: str | None = None) -> dict:
        out: dict[str, object] = {"id": query_id, "status": self.status.value}
        if self.ok:
            out.update(cost=round(self.cost, 4), travel_time_s=round(self.travel_time_s, 3),
                       transitions=self.transitions, modes=[m.value for m in self.modes],
                       legs=[leg.as_dict() for leg in self.legs])
        if self.reason:
            out["reason"] = self.reason
        if self.fallback:
            out["fallback"] = True
        out.update(algorithm=self.algorithm, exact=self.exact, solve_ms=round(self.solve_ms, 4))
        return out

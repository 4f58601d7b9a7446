"""Independent checks for routers: recompute a journey from its legs, and a brute-force optimum.

Nothing here uses the router's matrices: graphs come from sumolib through networkx, and
journeys are enumerated hub by hub.
"""

from __future__ import annotations

import itertools
import math

import networkx as nx
import sumolib

from ehubsim.modes import VEHICLE_MODES, Mode

TOL = 1e-6


class Oracle:
    def __init__(self, net_file, params):
        self.params = params
        walk = params[Mode.WALK]
        # the walking speed planned with: less what a striping walker loses dawdling
        self.ws = (walk.speed_mps - (walk.speed_loss_mps or 0.0)) * walk.speed_factor
        self.o = (walk.edge_s or 0.0) * self.ws  # metres more per edge walked
        self.net = sumolib.net.readNet(str(net_file), withConnections=True, withInternal=True,
                                       withPrograms=True, withPedestrianConnections=True)
        self.edges = {e.getID(): e for e in self.net.getEdges() if e.getFunction() == ""}
        self._signal: dict = {}
        self._ends, across = self._walking_ends()
        self.walk = nx.Graph()  # walking nodes; arcs along edges and across junctions
        for e in self.edges.values():
            if any(ln.allows("pedestrian") for ln in e.getLanes()):
                u, v = self.end(e.getID(), 0), self.end(e.getID(), 1)
                w = e.getLength()
                if not self.walk.has_edge(u, v) or self.walk[u][v]["weight"] > w:
                    self.walk.add_edge(u, v, weight=w, cost=w + self.o)
        self.across = {}  # {node, node} -> the cheapest way across their junction
        for (u, v), w in across.items():
            self.across[frozenset((u, v))] = w
            if not self.walk.has_edge(u, v) or self.walk[u][v]["cost"] > w:
                self.walk.add_edge(u, v, weight=w, cost=w)
        self._walk_cache = {}

    def _walking_ends(self) -> tuple[dict, dict]:
        """(edge, 0 start / 1 end) -> its walking node, and (node, node) -> the cheapest way
        between two of them across one junction. A junction without walking areas (or under
        nonInteracting walkers) is one node. At one with walking areas every sidewalk end is
        a node, and the ways between them run over its walking areas (straight between any
        two lane ends on one) and crossings (their length, and the wait at a light at the
        walking speed), the cheapest by networkx."""
        areas = [e for e in self.net.getEdges(withInternal=True)
                 if e.getFunction() in ("walkingarea", "crossing")]
        with_areas = {e.getFromNode().getID() for e in areas}
        if self.params[Mode.WALK].walking_areas is False:  # nonInteracting: junctions only
            with_areas = set()
        g = nx.Graph()  # lane ends on walking areas, per walking area
        on: dict = {}
        for e in [*areas, *self.edges.values()]:
            for lane in e.getLanes():
                for c in lane.getOutgoing():
                    to, to_lane = c.getToLane().getEdge(), c.getToLane()
                    if to.getFunction() == "walkingarea":  # leaving a sidewalk or a crossing
                        kind = "x" if e.getFunction() else "end"
                        on.setdefault(to.getID(), {})[(kind, e.getID(), 1)] = lane.getShape()[-1]
                    elif e.getFunction() == "walkingarea":  # onto a sidewalk or a crossing
                        kind = "x" if to.getFunction() else "end"
                        on.setdefault(e.getID(), {})[(kind, to.getID(), 0)] = \
                            to_lane.getShape()[0]
        for points in on.values():
            for (a, pa), (b, pb) in itertools.combinations(points.items(), 2):
                w = math.hypot(pa[0] - pb[0], pa[1] - pb[1])
                if not g.has_edge(a, b) or g[a][b]["weight"] > w:
                    g.add_edge(a, b, weight=w)
        for e in areas:
            if e.getFunction() == "crossing":
                into = [c for w in areas for ln in w.getLanes() for c in ln.getOutgoing()
                        if c.getToLane().getEdge() is e]
                wait = self.signal_wait(into[0]) if into else 0.0
                g.add_edge(("x", e.getID(), 0), ("x", e.getID(), 1),
                           weight=e.getLanes()[0].getLength() + wait * self.ws)
        out = {}
        for eid, e in self.edges.items():
            for side, node in ((0, e.getFromNode()), (1, e.getToNode())):
                out[(eid, side)] = node.getID() if node.getID() not in with_areas \
                    else (node.getID(), eid, side)
        across = {}
        ends = [k for k in g.nodes if k[0] == "end" and isinstance(out.get(k[1:]), tuple)]
        for a in ends:
            dist = nx.single_source_dijkstra_path_length(g, a, weight="weight")
            for b in ends:
                if b != a and b in dist:
                    u, v = out[(a[1], a[2])], out[(b[1], b[2])]
                    if isinstance(u, tuple) and isinstance(v, tuple) and u[0] == v[0]:
                        across[(u, v)] = dist[b]
        return out, across

    def end(self, edge: str, side: int):
        return self._ends[(edge, side)]

    # ---------------------------------------------------------------- pieces
    def length(self, e):
        return self.edges[e].getLength()

    def speed(self, mode: Mode, e: str, live=None) -> float:
        vc = self.params[mode].vclass
        lane = max(ln.getSpeed() for ln in self.edges[e].getLanes() if ln.allows(vc))
        p = self.params[mode]
        free = max(min(lane, p.speed_mps) - (p.speed_loss_mps or 0.0), 0.5)
        if live is not None and e in live:  # a measured edge speed caps it, floor 0.5 m/s
            return max(min(free, live[e]), 0.5) * p.speed_factor
        return free * p.speed_factor

    def sides(self, mode: Mode, hub) -> list[tuple[str, float]]:
        """Where a ride of ``mode`` may leave or reach the hub: its point, and on a two-way
        street the same point of the edge back (same junctions reversed, a length within 5 %
        or 2 m, the nearest; the pair mutual; the mode and pedestrians allowed on it; a walker
        able to cross to it at one of its junctions)."""
        out = [(hub.edge, hub.pos_m)]
        e = self.edges[hub.edge]
        other = self._back(e)
        if other is not None and self._back(other) is e and self.allows(mode, other.getID()) \
                and self.allows(Mode.WALK, other.getID()) \
                and (self.end(e.getID(), 1) == self.end(other.getID(), 0)
                     or self.end(e.getID(), 0) == self.end(other.getID(), 1)):
            out.append((other.getID(), min(max(other.getLength() - hub.pos_m, 0.0),
                                           other.getLength())))
        return out

    def _back(self, e):
        near = [f for f in self.edges.values() if f is not e
                and f.getFromNode() is e.getToNode() and f.getToNode() is e.getFromNode()
                and abs(f.getLength() - e.getLength()) <= max(2.0, 0.05 * e.getLength())]
        return min(near, key=lambda f: (abs(f.getLength() - e.getLength()), f.getID()),
                   default=None)

    def allows(self, mode: Mode, e: str) -> bool:
        vc = self.params[mode].vclass
        return any(ln.allows(vc) for ln in self.edges[e].getLanes())

    def connected(self, mode: Mode, a: str, b: str) -> bool:
        vc = self.params[mode].vclass
        conns = self.edges[a].getOutgoing().get(self.edges[b], [])
        return any(c.getFromLane().allows(vc) and c.getToLane().allows(vc) for c in conns)

    def junction(self, mode: Mode, a: str, b: str) -> tuple[float, float]:
        """(metres, seconds) across the junction from a to b: the shortest allowed connection's
        internal lanes, each at min(its speed limit, the mode's top speed)."""
        vc, cap = self.params[mode].vclass, self.params[mode].speed_mps
        best = (math.inf, math.inf)
        for c in self.edges[a].getOutgoing().get(self.edges[b], []):
            if not (c.getFromLane().allows(vc) and c.getToLane().allows(vc)):
                continue
            metres = 0.0
            if c.getDirection() == "t":  # sumo's turnaround and minor-link routing penalties
                secs = 5.0
            elif c.getTLSID() or c.getState().isupper():  # upper case: the link has priority
                secs = 0.0
            else:
                secs = 1.5
            secs += self.signal_wait(c) + self.params[mode].junction_s
            lane_id = c.getViaLaneID()
            while lane_id:  # an internal junction splits the internal lane in two
                lane = self.net.getLane(lane_id)
                metres += lane.getLength()
                secs += lane.getLength() / min(lane.getSpeed(), cap)
                out = lane.getOutgoing()
                lane_id = out[0].getViaLaneID() if out else ""
            best = min(best, (metres, secs))
        return best

    def signal_wait(self, c) -> float:
        """The mean wait at the connection's traffic light of arrivals spread evenly over its
        cycle, each waiting until its link next shows green ('G', 'g', 'o', 'O'): counted on
        a 0.01 s grid from the programme's phases (no formula)."""
        if not c.getTLSID():
            return 0.0
        key = (c.getTLSID(), c.getTLLinkIndex())
        if key not in self._signal:
            programs = self.net.getTLS(c.getTLSID()).getPrograms()
            phases = (programs.get("0") or next(iter(programs.values()))).getPhases()
            ticks = []  # 0.01 s ticks of one cycle: True where the link lets traffic go
            for p in phases:
                ticks += [p.state[key[1]] in "GgoO"] * round(float(p.duration) * 100)
            waits, until = [0.0] * len(ticks), None
            for n in range(2 * len(ticks) - 1, -1, -1):  # backwards over two cycles
                if ticks[n % len(ticks)]:
                    until = n
                elif n < len(ticks):
                    # an arrival in the middle of tick n waits to the start of tick ``until``
                    waits[n] = (until - n - 0.5) / 100 if until is not None else math.inf
            self._signal[key] = sum(waits) / len(waits)
        return self._signal[key]

    def walk_dist(self, a: tuple[str, float], b: tuple[str, float]) -> float:
        key = (a, b)
        if key in self._walk_cache:
            return self._walk_cache[key]
        (ea, pa), (eb, pb) = a, b
        o = self.o  # each edge walked, whole or in part, costs o metres more
        best = abs(pa - pb) + o if ea == eb else math.inf
        A, B = self.edges[ea], self.edges[eb]
        for na, ca in ((self.end(ea, 0), pa), (self.end(ea, 1), A.getLength() - pa)):
            for nb, cb in ((self.end(eb, 0), pb), (self.end(eb, 1), B.getLength() - pb)):
                try:
                    path = nx.shortest_path(self.walk, na, nb, weight="cost")
                except (nx.NetworkXNoPath, nx.NodeNotFound):
                    continue
                d = sum(self.walk[u][v]["cost"] for u, v in itertools.pairwise(path))
                best = min(best, ca + o + d + cb + o)
        self._walk_cache[key] = best
        return best

    def ride(self, mode, a, b, budget_m, live=None):
        """(time, length) of the fastest ride a -> b with length <= budget, or None."""
        (ea, pa), (eb, pb) = a, b
        sp = lambda e: self.speed(mode, e, live)  # noqa: E731
        if ea == eb and pb >= pa:
            d = pb - pa
            return ((d / sp(ea), d) if d <= budget_m + TOL else None)
        g = nx.DiGraph()
        for e in self.edges:
            if not self.allows(mode, e):
                continue
            for f in self.edges[e].getOutgoing():
                f = f.getID()
                if f in self.edges and self.allows(mode, f) and self.connected(mode, e, f):
                    jm, js = self.junction(mode, e, f)
                    arc = {"t": js + self.length(f) / sp(f), "d": jm + self.length(f)}
                    g.add_edge("START" if e == ea else e, f, **arc)
                    if e == ea and e != eb:
                        g.add_edge(e, f, **arc)
        g.add_edge(eb, "END", t=0.0, d=0.0)
        la, lb = self.length(ea), self.length(eb)
        t0, d0 = (la - pa) / sp(ea), la - pa
        t1, d1 = (lb - pb) / sp(eb), lb - pb
        if "START" not in g:
            return None
        try:  # no path fits when even the shortest does not: stop before enumerating
            if d0 + nx.shortest_path_length(g, "START", "END", weight="d") - d1 > budget_m + TOL:
                return None
        except nx.NetworkXNoPath:
            return None
        try:
            for path in nx.shortest_simple_paths(g, "START", "END", weight="t"):
                d = d0 + sum(g[u][v]["d"] for u, v in itertools.pairwise(path)) - d1
                t = t0 + sum(g[u][v]["t"] for u, v in itertools.pairwise(path)) - t1
                if d <= budget_m + TOL:
                    return t, d
        except nx.NetworkXNoPath:
            return None
        return None

    # ------------------------------------------------------------- optimum
    def optimum(self, hubs, stock, o, d, prefs, live=None) -> float:
        """Brute-force optimal cost. ``stock[(hub id, mode)] = (best soc or None, free docks)``."""
        P = self.params
        ws = self.ws
        aw = prefs.factor(Mode.WALK)
        place = {h.id: (h.edge, h.pos_m) for h in hubs}
        by_id = {h.id: h for h in hubs}
        best = aw * self.walk_dist(o, d) / ws
        D = lambda a, b: P[a].dropoff_s + P[b].pickup_s + (P[b].start_s or 0.0)  # noqa: E731
        modes = [m for m in VEHICLE_MODES if prefs.allows(m)]
        rides = {}

        def ride(m, h1, h2):
            key = (m, h1, h2)
            if key not in rides:
                soc, _ = stock[(h1, m)]
                budget = P[m].range_m(soc)
                found = [r for a in self.sides(m, by_id[h1]) for b in self.sides(m, by_id[h2])
                         if budget > 0 and (r := self.ride(m, a, b, budget, live)) is not None]
                rides[key] = min(found, default=None)
            return rides[key]

        def pickups(h, arrived):
            for s in modes:
                if s is arrived or (h, s) not in stock or stock[(h, s)][0] is None:
                    continue
                yield s

        def expand(h, m, t, cost):
            nonlocal best
            if cost >= best:
                return
            # m is a vehicle mode just arrived at h (dock known free)
            if t + 1 <= prefs.max_transitions:
                best = min(best, cost + D(m, Mode.WALK) + aw * self.walk_dist(place[h], d) / ws)
            for s in pickups(h, m):  # direct change
                start(h, s, t + 1, cost + D(m, s))
            if t + 3 <= prefs.max_transitions:  # dock, walk to another hub, unlock there
                for h2 in place:
                    w = aw * self.walk_dist(place[h], place[h2]) / ws
                    for s in pickups(h2, Mode.WALK):
                        start(h2, s, t + 2, cost + D(m, Mode.WALK) + w + D(Mode.WALK, s))

        def start(h, s, t, cost):
            if t + 1 > prefs.max_transitions:
                return
            for h2 in place:
                if h2 == h or (h2, s) not in stock or stock[(h2, s)][1] <= 0:
                    continue
                r = ride(s, h, h2)
                if r is not None:
                    expand(h2, s, t, cost + prefs.factor(s) * r[0])

        for h in place:
            w = aw * self.walk_dist(o, place[h]) / ws
            for s in pickups(h, Mode.WALK):
                start(h, s, 1, w + D(Mode.WALK, s))
        return best

    # ----------------------------------------------------------- recompute
    def recompute(self, journey, prefs, hubs_by_id, live=None, *, off_hub=None):
        """Recompute a journey's cost, travel time, distances and energies from its legs,
        and check its structure. Returns (cost, travel time). ``off_hub``: the destination
        (edge, pos) where a last ride may leave its vehicle (the published Dijkstra's)."""
        P = self.params
        legs = journey.legs
        last_ride_off = off_hub is not None and legs[-1].mode is not Mode.WALK
        assert legs[0].mode is Mode.WALK and (legs[-1].mode is Mode.WALK or last_ride_off)
        assert journey.transitions == len(legs) - 1 <= prefs.max_transitions
        cost = time = 0.0
        for n, leg in enumerate(legs):
            assert leg.mode is Mode.WALK or prefs.allows(leg.mode)
            if leg.mode is Mode.WALK:
                dist = self.walk_edges_dist(leg.edges, leg.from_pos_m, leg.to_pos_m)
                t = (dist + self.o * len(leg.edges)) / self.ws
                assert leg.energy_wh == 0
            else:
                hub_a = hubs_by_id[leg.from_hub]
                assert _at(leg.edges[0], leg.from_pos_m, self.sides(leg.mode, hub_a))
                if last_ride_off and n == len(legs) - 1:
                    assert leg.to_hub is None and _at(leg.edges[-1], leg.to_pos_m, [off_hub])
                else:
                    hub_b = hubs_by_id[leg.to_hub]
                    assert _at(leg.edges[-1], leg.to_pos_m, self.sides(leg.mode, hub_b))
                    assert leg.mode in hub_b.modes
                assert leg.mode in hub_a.modes
                for e, f in itertools.pairwise(leg.edges):
                    assert self.connected(leg.mode, e, f), (e, f)
                dist, t = self.ride_edges(leg.mode, leg.edges, leg.from_pos_m, leg.to_pos_m,
                                          live)
                assert math.isclose(leg.energy_wh, P[leg.mode].energy_wh(dist), rel_tol=1e-6,
                                    abs_tol=1e-6)
            assert math.isclose(leg.distance_m, dist, rel_tol=1e-6, abs_tol=1e-6), (leg, dist)
            assert math.isclose(leg.time_s, t, rel_tol=1e-6, abs_tol=1e-6), (leg, t)
            cost += prefs.factor(leg.mode) * t
            time += t
            if n:
                prev = legs[n - 1]
                assert prev.mode is not leg.mode
                ch = P[prev.mode].dropoff_s + P[leg.mode].pickup_s + (P[leg.mode].start_s or 0.0)
                cost += ch
                time += ch
                hub = prev.to_hub or leg.from_hub
                assert hub is not None, "mode change away from a hub"
        for a, b in itertools.pairwise(legs):  # one place, or a hub's point on either edge
            if a.edges[-1] == b.edges[0]:
                assert math.isclose(a.to_pos_m, b.from_pos_m)
                continue
            hub = hubs_by_id[a.to_hub if a.mode is not Mode.WALK else b.from_hub]
            assert a.to_hub in (None, hub.id) and b.from_hub in (None, hub.id)
            for leg, edge, pos in ((a, a.edges[-1], a.to_pos_m), (b, b.edges[0], b.from_pos_m)):
                places = [(hub.edge, hub.pos_m)] if leg.mode is Mode.WALK else \
                    self.sides(leg.mode, hub)
                assert _at(edge, pos, places), (a, b)
        assert math.isclose(journey.cost, cost, rel_tol=1e-6, abs_tol=1e-6)
        assert math.isclose(journey.travel_time_s, time, rel_tol=1e-6, abs_tol=1e-6)
        return cost, time

    def walk_edges_dist(self, edges, p0, p1) -> float:
        """The planning metres of a walk over ``edges`` (consecutive edges meet at a node, or
        at two nodes of one junction with a way across it between them)."""
        if len(edges) == 1:
            return abs(p1 - p0)
        ends = lambda e: (self.end(e, 0), self.end(e, 1))  # noqa: E731

        def enter(reach: dict, node) -> float:  # the cheapest arrival at node from reach
            return min([d for n, d in reach.items() if n == node]
                       + [d + self.across[frozenset((n, node))] for n, d in reach.items()
                          if frozenset((n, node)) in self.across] or [math.inf])

        f, t = ends(edges[0])
        reach = {f: p0, t: self.length(edges[0]) - p0}
        for e in edges[1:-1]:
            u, v = ends(e)
            reach = {v: enter(reach, u) + self.length(e), u: enter(reach, v) + self.length(e)}
        u, v = ends(edges[-1])
        last = self.length(edges[-1])
        best = min(enter(reach, u) + p1, enter(reach, v) + last - p1)
        assert math.isfinite(best), f"walk edges are not adjacent: {edges}"
        return best

    def ride_edges(self, mode, edges, p0, p1, live=None):
        if len(edges) == 1:
            pieces = [(edges[0], p1 - p0)]
        else:
            pieces = [(edges[0], self.length(edges[0]) - p0)]
            pieces += [(e, self.length(e)) for e in edges[1:-1]] + [(edges[-1], p1)]
        crossings = [self.junction(mode, e, f) for e, f in itertools.pairwise(edges)]
        dist = sum(m for _, m in pieces) + sum(m for m, _ in crossings)
        t = sum(m / self.speed(mode, e, live) for e, m in pieces) + sum(
            s for _, s in crossings)
        return dist, t


def _at(edge, pos, places) -> bool:
    return any(edge == e and math.isclose(pos, p, abs_tol=1e-6) for e, p in places)

"""The operator's vans in SUMO: each interval the moves of :mod:`ehubsim.rebalancing` are planned
on the stock expected at the interval's end, split into van loads, and driven.

A van's job: drive (empty) to the giving hub, load for ``handling_s`` a vehicle, drive to the
receiving hub, unload. The moves are planned on the driving times of the car graph at the live
speeds; each drive is a SUMO vehicle of the delivery type on the route SUMO finds for it
between the hubs' stops (the hub's street, or the nearest a van may stop in), in the traffic.
The hubs' stock changes only when the van is there and its handling is done (vehicles leave
the docks as the loading ends, and dock as the unloading ends). What does not fit at the
receiving hub goes on to the nearest hub of its mode with a free dock. Every drive is a row of
``rebalancing.csv``.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from ..modes import Mode
from ..rebalancing import Move, Rebalancing, imbalance, plan_moves
from ..routing.shortest import shortest_rows
from ..summary import VanTotals
from .outlook import Planned

COLUMNS = ["time_s", "van", "from", "to", "mode", "count", "distance_m", "drive_s", "swapped"]


@dataclass
class Van:
    name: str
    hub: int  #: where it stands, or drives from
    job: Move | None = None
    phase: str = "idle"  #: idle | to_pickup | loading | to_dropoff | unloading | gone
    dest: int = -1  #: the hub it drives to
    sumo_id: str = ""
    drives: int = 0
    depart_s: float = 0.0
    route_m: float = 0.0
    ready_s: float = 0.0  #: its handling ends
    load: list[tuple[str, float]] = field(default_factory=list)  #: (vehicle, charge) aboard
    mode: Mode | None = None  #: of its load
    swapped: int = 0  #: batteries swapped at this stop


class Vans:
    """The vans of one run (``reb``), over the plugin's hub state, counters, outlook, bridge,
    network and ledger."""

    def __init__(self, reb: Rebalancing, plugin):
        self.reb, self.p = reb, plugin
        st = plugin.state
        self.slots = [(h, m) for h, m in st.slots() if m in reb.modes]
        net = plugin.net
        self.xy = [net.point_xy(net.edge_index[h.edge], h.pos_m) for h in st.hubs]
        #: where a van stops for each hub: (edge, pos, metres to the hub's docks), its own
        #: street if cars and vans may drive it, else the nearest car street a van may stop in
        #: (None: none); the moves are planned on the car graph's live driving times
        self.stops: list[tuple[str, float, float] | None] = []
        car, main = net.allows[Mode.ECAR], net.main_component[Mode.ECAR]
        for h, (x, y) in zip(st.hubs, self.xy, strict=True):
            e = net.edge_index[h.edge]
            if car[e] and main[e] and plugin.bridge.edge_allows(h.edge, "delivery"):
                self.stops.append((h.edge, h.pos_m, 0.0))
                continue
            snap = net.snap(x, y, [Mode.ECAR])
            ok = plugin.bridge.edge_allows(snap.edge, "delivery")
            self.stops.append((snap.edge, snap.pos_m, snap.offset_m) if ok else None)
        self._stop_edge = np.array([-1 if s is None else net.edge_index[s[0]]
                                    for s in self.stops])
        depot = st.index[reb.depot] if reb.depot is not None else 0
        if self.stops[depot] is None:  # no street a van may stop in: the nearest hub that has
            x, y = self.xy[depot]
            served = [i for i, stop in enumerate(self.stops) if stop is not None]
            depot = min(served, key=lambda i: (math.dist((x, y), self.xy[i]), i)) \
                if served else depot
        self.vans = [Van(f"van{n}", depot) for n in range(reb.vans)]
        self.queue: list[Move] = []
        self._rows: dict[int, np.ndarray] = {}  # hub -> driving times to every edge, now
        self._next_plan = plugin.now
        self.by_sumo: dict[str, Van] = {}
        self._departed: set[str] = set()  # drives SUMO has inserted and not yet delivered
        self.km = 0.0
        self.moved: Counter = Counter()  # mode -> vehicles unloaded at another hub
        self.swaps = 0
        self.drives = 0
        #: hubs without a street a van may stop in (their stock is never moved)
        self.unserved = {i for i, stop in enumerate(self.stops) if stop is None}

    # ------------------------------------------------------------------ step
    def step(self, now: float, ev) -> None:
        """One step: the vans SUMO delivered, handling that ended, the interval's plan, idle
        vans given jobs (``ev``: the step's :class:`~ehubsim.sumo_bridge.StepEvents`)."""
        self._departed |= ev.departed & self.by_sumo.keys()
        for sid in sorted(ev.arrived_vehicles & self.by_sumo.keys()):
            self._departed.discard(sid)
            self._arrive(self.by_sumo.pop(sid), now)
        for van in self.vans:
            if van.phase in ("loading", "unloading") and van.ready_s <= now:
                self._handled(van, now)
        if now >= self._next_plan:
            self._next_plan = now + self.reb.interval_s
            self._removed(now)
            self._plan(now)
        for van in self.vans:
            if van.phase == "idle":
                self._next_job(van, now)

    def _removed(self, now: float) -> None:
        """Vans SUMO took off the network on the way (they never arrive): their load is lost
        and they drive no more."""
        gone = sorted(self._departed - self.p.bridge.vehicles())
        for sid in gone:
            van = self.by_sumo.pop(sid)
            self._departed.discard(sid)
            for _ in van.load:
                self.p.lost[(van.mode, "aboard a van SUMO removed")] += 1
            van.load, van.phase, van.job = [], "gone", None
            self.p.outlook.forget(van.name)

    def carried(self) -> Counter:
        """Vehicles aboard the vans, per mode."""
        return Counter({m: n for m in self.reb.modes
                        if (n := sum(len(v.load) for v in self.vans if v.mode is m))})

    def summary(self) -> VanTotals:
        return VanTotals(self.reb.vans, self.reb.strategy, round(self.km / 1e3, 3), self.drives,
                         {m.value: self.moved[m] for m in self.reb.modes}, self.swaps,
                         {m.value: n for m, n in self.carried().items()},
                         sorted(self.p.state.hubs[h].id for h in self.unserved))

    # -------------------------------------------------------------- planning
    def drive_s(self, a: int, b: int) -> float:
        """The driving time from hub a's stop to hub b's on the car graph at the live speeds
        (inf: no way); SUMO routes the drive itself with the van's own permissions."""
        if a == b:
            return 0.0
        if self._stop_edge[a] < 0 or self._stop_edge[b] < 0:
            return math.inf
        return float(self._times_from([a])[a][self._stop_edge[b]])

    def _times_from(self, hubs) -> dict[int, np.ndarray]:
        """Driving-time rows from these hubs' stops, one batched search for those not yet
        known at this round's speeds."""
        todo = sorted({h for h in hubs if h not in self._rows and self._stop_edge[h] >= 0})
        if todo:
            graph = self.p.net.ride_graph(Mode.ECAR)
            dist, _ = shortest_rows(graph, self._stop_edge[todo])
            self._rows.update(zip(todo, dist, strict=True))
        return self._rows

    def _plan(self, now: float) -> None:
        """This interval's moves, on the stock expected at its end, as van-sized jobs."""
        self._rows.clear()  # the speeds may have changed since the last round
        st, out, horizon = self.p.state, self.p.outlook, now + self.reb.interval_s
        self.queue = []
        for mode in self.reb.modes:
            give, need = {}, {}
            for h, m in self.slots:
                if m is not mode or h in self.unserved:
                    continue
                # held vehicles will be taken: the stock expected is the free ones' outlook
                expected = out.vehicles((h, m), horizon, now, st.stock(h, m) - st.held(h, m))
                n = imbalance(expected, st.capacity(h, m), self.reb)
                if n > 0:
                    give[h] = min(n, st.available(h, m))
                elif n < 0:
                    need[h] = min(-n, st.free(h, m))
            self._times_from(give)
            moves = plan_moves(self.reb.strategy, mode, give, need, self.drive_s)
            for mv in moves:  # van loads, the largest first
                left = mv.count
                while left > 0:
                    n = min(left, self.reb.capacity)
                    self.queue.append(Move(mv.src, mv.dst, mode, n))
                    left -= n

    def _next_job(self, van: Van, now: float) -> None:
        if van.load:  # vehicles a full hub did not take: to the nearest with a free dock
            self._drop_elsewhere(van, now)
            return
        if not self.queue:
            return
        x, y = self.xy[van.hub]
        job = min(self.queue, key=lambda mv: (math.dist((x, y), self.xy[mv.src]), mv.src,
                                              mv.dst, mv.mode.value))
        self.queue.remove(job)
        van.job, van.mode = job, job.mode
        t_src = now + self.drive_s(van.hub, job.src)
        t_dst = t_src + job.count * self.reb.handling_s + self.drive_s(job.src, job.dst)
        self.p.outlook.plan(van.name, [Planned((job.src, job.mode), t_src, -job.count, False),
                                       Planned((job.dst, job.mode), t_dst, job.count, False)])
        if van.hub == job.src:
            self._start_handling(van, "loading", now)
        else:
            self._drive(van, job.src, "to_pickup", now)

    def _drop_elsewhere(self, van: Van, now: float) -> None:
        st, mode = self.p.state, van.mode
        assert mode is not None  # a van with a load knows its mode
        here = van.hub
        options = [h for h, m in self.slots if m is mode and h != here and h not in
                   self.unserved and st.free(h, m) > 0]
        if not options:
            return  # they wait aboard for a free dock
        x, y = self.xy[here]
        best = min(options, key=lambda h: (math.dist((x, y), self.xy[h]), h))
        van.job = Move(here, best, mode, len(van.load))
        self._drive(van, best, "to_dropoff", now)

    # --------------------------------------------------------------- driving
    def _drive(self, van: Van, dest: int, phase: str, now: float) -> None:
        net = self.p.net
        a, b = self.stops[van.hub], self.stops[dest]
        found = None if a is None or b is None else self.p.bridge.van_route(a[0], b[0])
        if found is None or a is None or b is None:  # no route now: the job is dropped
            van.phase, van.job = "idle", None
            self.p.outlook.forget(van.name)
            return
        if found[0] == [a[0]] and b[1] < a[1]:
            # a point behind on the same street: the van moves along the kerb (SUMO drives
            # no vehicle backwards)
            van.dest, van.phase, van.depart_s, van.route_m = dest, phase, now, a[1] - b[1]
            self._arrive(van, now)
            return
        edges = found[0]
        length = sum(float(net.length_m[net.edge_index[e]]) for e in edges)
        van.route_m = length - a[1] - (float(net.length_m[net.edge_index[edges[-1]]]) - b[1])
        van.drives += 1
        van.sumo_id = f"{self.p.bridge.prefix}_{van.name}_d{van.drives}"
        self.p.bridge.add_van(van.sumo_id, edges, a[1], b[1])
        self.by_sumo[van.sumo_id] = van
        van.dest, van.phase, van.depart_s = dest, phase, now

    def _arrive(self, van: Van, now: float) -> None:
        """The van is at its destination hub: its drive is a row; it starts handling."""
        p = self.p
        hubs = p.state.hubs
        self.km += max(van.route_m, 0.0)
        self.drives += 1
        p.ledger.log("rebalancing.csv", COLUMNS, {
            "time_s": now, "van": van.name, "from": hubs[van.hub].id, "to": hubs[van.dest].id,
            "mode": van.mode.value if van.mode and van.load else "", "count": len(van.load),
            "distance_m": round(max(van.route_m, 0.0), 2), "drive_s": round(now - van.depart_s, 2),
            "swapped": van.swapped})
        van.hub = van.dest
        van.swapped = 0
        self._start_handling(van, "loading" if van.phase == "to_pickup" else "unloading", now)

    # -------------------------------------------------------------- handling
    def _start_handling(self, van: Van, phase: str, now: float) -> None:
        st = self.p.state
        job = van.job
        n = len(van.load) if phase == "unloading" else \
            min(job.count, st.available(van.hub, job.mode)) if job else 0
        swaps = 0
        if self.reb.swap:
            swaps = sum(len(st.swappable(van.hub, m, self.reb.swap_below))
                        for m in self.reb.modes if st.offers(van.hub, m))
        van.phase = phase
        stop = self.stops[van.hub]
        walk = 2 * stop[2] / self.p.net.params[Mode.WALK].speed_mps if stop else 0.0
        # each vehicle handled, and the way to the docks and back where the van stops apart
        van.ready_s = now + (n + swaps) * self.reb.handling_s + (walk if n + swaps else 0.0)

    def _handled(self, van: Van, now: float) -> None:
        """The handling is over: the vehicles leave (or take) the docks now."""
        p, st, reb = self.p, self.p.state, self.reb
        hub = van.hub
        if reb.swap:
            for m in reb.modes:
                if st.offers(hub, m):
                    n = st.swap(hub, m, reb.swap_below)
                    self.swaps += n
                    van.swapped += n
        if van.phase == "loading":
            job = van.job
            assert job is not None  # a van loads for a job
            want = job.count
            while len(van.load) < want and st.available(hub, job.mode) > 0:
                vid = st.take(hub, job.mode)
                van.load.append((vid, st.soc[vid]))
                p.counts.add(hub, job.mode, "van_loads")
            p.outlook.done(van.name, (hub, job.mode), -1)
            if not van.load:  # taken meanwhile: the job is void
                van.phase, van.job = "idle", None
                p.outlook.forget(van.name)
                return
            self._drive(van, job.dst, "to_dropoff", now)
            return
        mode = van.mode
        kept = []
        for vid, soc in van.load:
            if st.can_dock(hub, mode):
                if reb.swap and soc < reb.swap_below:
                    soc, self.swaps, van.swapped = 1.0, self.swaps + 1, van.swapped + 1
                st.dock(hub, mode, vid, soc)
                p.counts.add(hub, mode, "van_unloads")
                self.moved[mode] += 1
            else:
                kept.append((vid, soc))
        van.load = kept
        p.outlook.forget(van.name)
        van.phase, van.job = "idle", None
        if not kept:
            van.mode = None

"""The operator's vans in SUMO: each interval the moves of :mod:`ehubsim.rebalancing` are planned
on the stock expected at the interval's end, split into van loads, and driven.

A van's job: drive (empty) to the giving hub, load for ``handling_s`` a vehicle, drive to the
receiving hub, unload. Each drive is a SUMO vehicle of the delivery type on SUMO's route
between the hubs' edges, in the traffic; the hubs' stock changes only when the van is there and
its handling is done (vehicles leave the docks as the loading ends, and dock as the unloading
ends). What does not fit at the receiving hub goes on to the nearest hub of its mode with a free
dock. Every drive is a row of ``rebalancing.csv``.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

from ..modes import Mode
from ..rebalancing import Move, Rebalancing, imbalance, plan_moves
from .outlook import Planned

COLUMNS = ["time_s", "van", "from", "to", "mode", "count", "distance_m", "drive_s", "swapped"]


@dataclass
class Van:
    name: str
    hub: int  #: where it stands, or drives from
    job: Move | None = None
    phase: str = "idle"  #: idle | to_pickup | loading | to_dropoff | unloading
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
        depot = st.index[reb.depot] if reb.depot is not None else 0
        self.vans = [Van(f"van{n}", depot) for n in range(reb.vans)]
        self.slots = [(h, m) for h, m in st.slots() if m in reb.modes]
        self.xy = [plugin.net.point_xy(plugin.net.edge_index[h.edge], h.pos_m)
                   for h in st.hubs]
        self.queue: list[Move] = []
        self._times: dict[tuple[int, int], float] = {}  # this round's driving times
        self._next_plan = plugin.now
        self.by_sumo: dict[str, Van] = {}
        self.km = 0.0
        self.moved: Counter = Counter()  # mode -> vehicles unloaded at another hub
        self.swaps = 0
        self.drives = 0
        self.unserved: set[int] = set()  # hubs SUMO finds no van route to or from

    # ------------------------------------------------------------------ step
    def step(self, now: float, arrived: set[str]) -> None:
        for sid in sorted(arrived & self.by_sumo.keys()):
            self._arrive(self.by_sumo.pop(sid), now)
        for van in self.vans:
            if van.phase in ("loading", "unloading") and van.ready_s <= now:
                self._handled(van, now)
        if now >= self._next_plan:
            self._next_plan = now + self.reb.interval_s
            self._plan(now)
        for van in self.vans:
            if van.phase == "idle":
                self._next_job(van, now)

    def carried(self) -> Counter:
        """Vehicles aboard the vans, per mode."""
        return Counter({m: n for m in self.reb.modes
                        if (n := sum(len(v.load) for v in self.vans if v.mode is m))})

    def summary(self) -> dict:
        return {"vans": self.reb.vans, "strategy": self.reb.strategy,
                "van_km": round(self.km / 1e3, 3), "drives": self.drives,
                "vehicles_moved": {m.value: self.moved[m] for m in self.reb.modes},
                "batteries_swapped": self.swaps,
                "vehicles_in_vans_at_end": {m.value: n for m, n in self.carried().items()},
                "hubs_vans_cannot_reach": sorted(self.p.state.hubs[h].id
                                                 for h in self.unserved)}

    # -------------------------------------------------------------- planning
    def drive_s(self, a: int, b: int) -> float:
        """SUMO's driving time for a van from hub a to hub b (inf: no route)."""
        if a == b:
            return 0.0
        key = (a, b)
        if key not in self._times:
            hubs = self.p.state.hubs
            found = self.p.bridge.van_route(hubs[a].edge, hubs[b].edge)
            self._times[key] = math.inf if found is None else found[1]
            if found is None:
                self.unserved.add(b)
        return self._times[key]

    def _plan(self, now: float) -> None:
        """This interval's moves, on the stock expected at its end, as van-sized jobs."""
        self._times.clear()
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
        hubs, net = self.p.state.hubs, self.p.net
        a, b = hubs[van.hub], hubs[dest]
        found = self.p.bridge.van_route(a.edge, b.edge)
        if found is None or (found[0] == [a.edge] and b.pos_m < a.pos_m):
            # no route, or a point behind on the same edge (SUMO drives no vehicle backwards)
            if found is None:
                self.unserved.add(dest)
                van.phase, van.job = "idle", None
                self.p.outlook.forget(van.name)
                return
            van.dest, van.phase, van.depart_s, van.route_m = dest, phase, now, a.pos_m - b.pos_m
            self._arrive(van, now)
            return
        edges = found[0]
        length = sum(float(net.length_m[net.edge_index[e]]) for e in edges)
        van.route_m = length - a.pos_m - (float(net.length_m[net.edge_index[edges[-1]]])
                                          - b.pos_m)
        van.drives += 1
        van.sumo_id = f"{self.p.bridge.prefix}_{van.name}_d{van.drives}"
        self.p.bridge.add_van(van.sumo_id, edges, a.pos_m, b.pos_m)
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
            swaps = sum(self.p.state.soc[v] < self.reb.swap_below
                        for m in self.reb.modes if st.offers(van.hub, m)
                        for v in st.docked(van.hub, m)
                        if v not in st.held_vehicles(van.hub, m))
        van.phase = phase
        van.ready_s = now + (n + swaps) * self.reb.handling_s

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

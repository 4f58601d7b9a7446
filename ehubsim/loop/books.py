"""What the loop records: each traveller's one final record, the hub series, the summary and
the ledger invariants."""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import math
from pathlib import Path

import numpy as np

from ..modes import VEHICLE_MODES
from ..summary import (
    HubCounts,
    InvalidOD,
    LeftOut,
    RouterTiming,
    RunSummary,
    Timing,
    summarise,
)
from .state import LoopState
from .traveller import (
    Traveller,
)

log = logging.getLogger(__name__)



class Bookkeeping(LoopState):
    """Part of :class:`~ehubsim.loop.plugin.EhubPlugin` (a mixin: it works on the plugin's
    state)."""

    def _hub_places(self) -> list[dict]:
        rows = []
        for h in self.state.hubs:
            x, y = self.net.point_xy(self.net.edge_index[h.edge], h.pos_m)
            lon: float | str = ""
            lat: float | str = ""
            if self.net.has_geo:
                lon, lat = (round(v, 7) for v in self.net.xy_to_lonlat(x, y))
            rows.append({"hub": h.id, "name": h.name, "edge": h.edge, "pos_m": round(h.pos_m, 2),
                         "x": round(x, 2), "y": round(y, 2), "lon": lon, "lat": lat})
        return rows

    def _close_leg(self, tr: Traveller, now: float, distance_m: float, energy_wh=0.0) -> None:
        if tr.current is not None:
            tr.current.end_s = now
            tr.current.distance_m = float(distance_m)
            tr.current.energy_wh = float(energy_wh)
            tr.record.realised.append(tr.current)
            tr.current = None

    def _finish(self, tr: Traveller, status: str, reason: str, now: float, *,
                ending: bool = False) -> None:
        """The traveller's one final record; a vehicle it still rides is lost, or (``ending``:
        the run closes) in use at the end."""
        self.bridge.forget(self._pid(tr.spec.id))
        pid = self._pid(tr.spec.id)
        self.active.pop(pid, None)
        self._release(tr)
        if tr.rental is not None:
            self.rentals.pop(tr.ride.sumo_id, None)
            if self._inserting.get(tr.ride.exit) == tr.ride.sumo_id:
                del self._inserting[tr.ride.exit]
            if tr.ride.dock_held:
                self.state.release_dock(tr.ride.to_hub, tr.ride.mode)
            if status != "completed":
                self.lost[(tr.ride.mode, "in use at the end" if ending else reason)] += 1
            tr.rental = None
        if tr.current is not None and status != "completed":
            tr.current.end_s = now
            tr.record.realised.append(tr.current)
            tr.current = None
        self.ledger.finish(tr.record, status, reason, now)

    def _series(self, now: float, *, label: bool = True) -> None:
        rows = []
        c = self.counts
        for hub, mode in self.state.slots():
            h = self.state.hubs[hub]
            soc = self.state.mean_soc(hub, mode)
            row = [now, h.id, mode.value, self.state.stock(hub, mode),
                   self.state.held(hub, mode), self.state.dock_holds(hub, mode),
                   self.state.capacity(hub, mode),
                   "" if math.isnan(soc) else round(soc, 4),
                   c.get(hub, mode, "pickups"), c.get(hub, mode, "dropoffs"),
                   c.get(hub, mode, "stockouts"), c.get(hub, mode, "full_docks")]
            if self._chargers:
                row += self.state.charging(hub, mode)
            rows.append(row)
        self.ledger.hub_rows(rows)
        if not (label and self.bridge.drawn):
            return
        for i, h in enumerate(self.state.hubs):
            text = " ".join(f"{m.value[1:4]}:{self.state.stock(i, m)}/{self.state.capacity(i, m)}"
                            for m in VEHICLE_MODES if self.state.offers(i, m))
            self.bridge.label_hub(h.id, f"{h.id} {text}")

    def close(self, reason: str = "simulation ended before arrival", timing=None, *,
              outcome: str = "completed") -> RunSummary | None:
        """Fail every open traveller with ``reason``, write the summary, return it.

        ``outcome`` is ``completed`` (the run reached its end), ``interrupted`` (a signal) or
        ``error``; the summary carries it and, unless completed, ``reason``. Never raises on
        the way: SUMO may be gone and the disk full, and the worker is stopped first."""
        if self.closed:
            return None
        self.closed = True
        try:
            self.router.close()
        except Exception as exc:  # the table worker may already be gone
            log.warning("closing the router: %s", exc)
        now = self.now
        open_at_end = len(self.active)
        for pid in sorted(self.active):
            tr = self.active.get(pid)
            if tr is None:
                continue
            try:
                self._finish(tr, "failed", reason, now, ending=True)
            except Exception:  # an interrupt mid-update, or a write failure: still one record
                if tr.record.traveller not in self.ledger.final:
                    with contextlib.suppress(OSError):  # kept in memory; the ledger says
                        self.ledger.finish(tr.record, "failed", reason, now)  # which file
        try:
            self._series(now, label=False)
            if self.gbfs is not None:
                self.gbfs.snapshot(now)
        except Exception as exc:
            log.warning("the last hub series rows or GBFS snapshot: %s", exc)
        c = self.counts
        lost: dict[str, dict[str, int]] = {}
        for (mode, why), n in sorted(self.lost.items(), key=lambda kv: (kv[0][0].value,
                                                                         kv[0][1])):
            if why != "in use at the end":
                lost.setdefault(mode.value, {})[why] = n
        counters = HubCounts(
            stockouts=c.total("stockouts"),
            stockouts_expected_by_plan=self.expected_stockouts,
            walked_after_stockouts=self.gave_up,
            rerouted_on_the_way=self.rerouted,
            rerouted_from_lane_ends=self.lane_ends,
            got_off_in_standing_queues=self.dismounted,
            low_soc_replans=c.total("low_soc"),
            full_dock_events=c.total("full_docks"),
            hubs_closed_while_rentals_wait=self.exits_closed,
            turned_away_at_closed_hubs=c.total("closed"),
            pickups=c.total("pickups"),
            dropoffs=c.total("dropoffs"),
            vehicles_in_use_at_end={m.value: self.lost[(m, "in use at the end")]
                                    for m in VEHICLE_MODES},
            vehicles_lost=lost,
            router_ms=RouterTiming(round(float(np.median(self.router_ms)), 4)
                                   if self.router_ms else None,
                                   round(sum(self.router_ms) / 1e3, 3), len(self.router_ms)),
        )
        notes = dict(self.notes)
        skipped = dict(notes.get("not_spawned", {}))
        if self.pending:
            skipped["the run ended before their departure"] = len(self.pending)
        summary = RunSummary(
            outcome=outcome,
            reason=reason if outcome != "completed" else
            (f"{reason}: {open_at_end} travellers under way" if open_at_end else ""),
            trips=summarise(self.ledger.final.values(), self.net.params), hubs=counters,
            timing=timing or Timing(),
            mode_params={m.value: dataclasses.asdict(p) for m, p in self.net.params.items()},
            net=str(Path(self.net.path).resolve()),
            spawned=self.spawned, not_spawned=LeftOut(sum(skipped.values()), skipped),
            invalid_od=InvalidOD(**notes.get("invalid_od", {})),
            warnings=list(notes.get("warnings", [])),
            rebalancing=self.vans.summary() if self.vans is not None else None)
        return self.ledger.close(summary)

    def check_invariants(self) -> None:
        """Stock ledger per hub and mode: initial - pickups + returns - loaded into vans +
        unloaded from them = stock, within docks; per mode, every vehicle docked, ridden,
        aboard a van or lost."""
        c = self.counts
        for slot in self.state.slots():
            stock = self.state.stock(*slot)
            if self.initial_stock[slot] - c.get(*slot, "pickups") + c.get(*slot, "dropoffs") \
                    - c.get(*slot, "van_loads") + c.get(*slot, "van_unloads") != stock:
                raise AssertionError(f"stock ledger broken at {slot}")
            if not 0 <= stock <= self.state.capacity(*slot):
                raise AssertionError(f"stock outside [0, docks] at {slot}")
            if self.state.held(*slot) > stock or \
                    stock + self.state.dock_holds(*slot) > self.state.capacity(*slot) or \
                    self.state.shared_free(*slot) < 0:
                raise AssertionError(f"holds exceed stock or docks at {slot}")
        for vid, soc in self.state.soc.items():
            if not 0.0 <= soc <= 1.0:
                raise AssertionError(f"charge of {vid} outside [0, 1]: {soc}")
        vans = self.vans.carried() if self.vans is not None else {}
        for mode in VEHICLE_MODES:
            fleet = sum(n for (h, m), n in self.initial_stock.items() if m is mode)
            docked = sum(self.state.stock(h, m) for h, m in self.state.slots() if m is mode)
            riding = sum(1 for tr in self.active.values()  # ridden, or walked by its rider
                         if tr.rental is not None and tr.rental.mode is mode)
            lost = sum(n for (m, _), n in self.lost.items() if m is mode)
            if docked + riding + vans.get(mode, 0) + lost != fleet:
                raise AssertionError(f"{mode.value}: {docked} docked + {riding} ridden + "
                                     f"{vans.get(mode, 0)} in vans + {lost} lost != fleet "
                                     f"{fleet}")

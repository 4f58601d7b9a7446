"""Growing ride tables ahead of a speed update, in a second thread (see :class:`Prefetch`)."""

from __future__ import annotations

import logging
from concurrent.futures import Future
from typing import TYPE_CHECKING

import numpy as np

from ..modes import Mode

if TYPE_CHECKING:
    from .tables import HubTables

log = logging.getLogger(__name__)


class Prefetch:
    """The speed readings handed to the worker (:class:`_Prefetcher`, made on the first) and
    what it grew for them; the tables take a mode's only if its arc times are exactly the ones
    applied."""

    def __init__(self):
        self._pool: _Prefetcher | None = None
        self._asked: dict[Mode, tuple[np.ndarray, np.ndarray]] = {}  # sent to the worker
        self._awaiting = False  # its answer not yet read
        self._grown: dict | None = None  # its answer: mode -> what HubTables._grow gives

    def ask(self, tables: HubTables, measured: np.ndarray) -> None:
        """Start growing every mode's tables of ``tables`` for speeds the network will be given
        later (:meth:`Network.measured_speeds`)."""
        if not tables.ride:
            return
        if self._pool is None:
            self._pool = _Prefetcher(tables)
        if self._awaiting:  # an answer nobody took: drain it, keep in step
            self._receive()
        net = tables.net
        jobs = [(mode, table.rows, net.arc_times(mode, measured), net.edge_time_s(mode, measured))
                for mode, table in tables.ride.items()]
        if not self._pool.submit(jobs):
            self.close()  # no worker: these grow in the loop, the next reading starts one anew
            return
        self._asked = {mode: (rows, arc_w) for mode, rows, arc_w, _ in jobs}
        self._awaiting = True

    def _receive(self) -> None:
        self._awaiting = False
        self._grown = self._pool.result() if self._pool is not None else None
        if self._grown is None:
            self.close()

    def take(self, mode: Mode, rows: np.ndarray, arc_w: np.ndarray):
        """What the worker grew for ``mode`` if it was asked for these rows and arc times."""
        asked = self._asked.pop(mode, None)
        if asked is None:
            return None
        if self._awaiting:
            self._receive()
        grown = (self._grown or {}).pop(mode, None)
        if grown is None or not np.array_equal(asked[0], rows) \
                or not np.array_equal(asked[1], arc_w):
            return None
        return grown

    def close(self) -> None:
        """Stop the worker, if one was started."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None
        self._asked, self._awaiting, self._grown = {}, False, None


class _Prefetcher:
    """One thread that grows ride tables (:meth:`HubTables._grow`, which reads only what never
    changes) for the arc and edge times it is given, one job at a time. Its work is the
    compiled Dijkstra, which releases the GIL, so it runs on the other core while SUMO steps;
    being a thread, it forks nothing (it is safe in any process, a daemonic Dask worker's
    included) and ends with its process, however that dies. A job that fails or takes more
    than ``timeout_s`` is reported as None, and the tables grow in the caller."""

    def __init__(self, tables: HubTables, timeout_s: float = 120.0):
        from concurrent.futures import ThreadPoolExecutor

        self.tables = tables
        self.timeout_s = timeout_s
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="ehubsim-tables")
        self._job: Future | None = None

    def submit(self, jobs) -> bool:
        self._job = self._pool.submit(self._grow, jobs)
        return True

    def _grow(self, jobs) -> dict:
        return {mode: self.tables._grow(mode, rows, arc_w, cost_e)
                for mode, rows, arc_w, cost_e in jobs}

    def result(self):
        job, self._job = self._job, None
        try:
            return job.result(self.timeout_s) if job is not None else None
        except Exception:  # a timeout, or the job failed: the caller grows them itself
            log.warning("the table prefetch failed; the tables grow in the loop",
                        exc_info=True)
            return None

    def close(self) -> None:
        if self._job is not None:
            self._job.cancel()
        self._pool.shutdown(wait=False, cancel_futures=True)

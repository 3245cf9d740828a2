"""Jobs on a Dask cluster: chunks as Dask tasks with priorities, and how a job settles.

A *job* is one call of :class:`~swarmatlas.workers.dask_pool.DaskPool` (a batch split into
chunks, a render, one task); each chunk is one Dask task. Priorities are Dask's own ``priority=``
(higher runs first, decided by the scheduler for every client of the cluster together): each
:class:`Priority` level owns a band of values, INTERACTIVE above SOON above BACKGROUND, and
within a band chunk ``i`` of every job goes before chunk ``i + 1`` of any job, so the jobs in
flight take turns chunk by chunk (ties go to the older job), whatever their sizes.

:meth:`DaskJobs.promote` cannot change a submitted task's priority (Dask has no such call): it
submits the unfinished chunks once more at the new level; the first copy of a chunk to finish
wins and the others are cancelled, so a chunk already running is never thrown away.

Retrying tasks lost with a worker is the scheduler's job (``allowed-failures``); a task that
kept killing workers fails its job with :class:`WorkerError`, the scheduler going away with
:class:`~swarmatlas.workers.dask_cluster.SchedulerError`.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import functools
import threading
import uuid
from collections.abc import Callable, Hashable
from concurrent.futures import Future, InvalidStateError
from dataclasses import dataclass, field
from typing import Any

from swarmatlas.workers.dask_cluster import (
    CommClosedError,
    DaskLink,
    FutureCancelledError,
    KilledWorker,
)
from swarmatlas.workers.scheduler import Priority, WorkerError

Chunk = tuple[Callable[..., Any], tuple[Any, ...]]
BAND = 1_000_000  # priorities per level; chunks past that many share the band's last value
_CANCELLED = (FutureCancelledError, asyncio.CancelledError, concurrent.futures.CancelledError)
#: Fetching a result over a connection that closed (the scheduler went away mid-gather).
_DISCONNECTED = (CommClosedError, ConnectionError)


def user_priority(level: Priority, index: int) -> int:
    """Dask's ``priority=`` of chunk ``index`` of a job at ``level`` (higher runs first)."""
    return (len(Priority) - 1 - int(level)) * BAND - min(index, BAND - 1)


@dataclass(eq=False)
class _Job:
    kind: str
    calls: list[Chunk]
    combine: Callable[[list[Any]], Any]
    level: Priority
    group: Hashable
    future: Future[Any] = field(default_factory=Future)
    results: list[Any] = field(default_factory=list)
    attempts: dict[int, list[Any]] = field(default_factory=dict)  # unfinished chunk -> copies

    def __post_init__(self) -> None:
        self.results = [None] * len(self.calls)
        self.attempts = {i: [] for i in range(len(self.calls))}


class DaskJobs:
    """The jobs in flight on one :class:`DaskLink`."""

    def __init__(self, link: DaskLink) -> None:
        self.link = link
        self._lock = threading.Lock()
        self._jobs: dict[Hashable, set[_Job]] = {}

    def submit(
        self,
        kind: str,
        calls: list[Chunk],
        combine: Callable[[list[Any]], Any],
        *,
        priority: Priority,
        group: Hashable,
    ) -> Future[Any]:
        """Queue a job; its Future resolves to ``combine(chunk results in call order)``."""
        client = self.link.client()
        job = _Job(kind=kind, calls=calls, combine=combine, level=Priority(priority), group=group)
        with self._lock:
            self._jobs.setdefault(group, set()).add(job)
        for index in range(len(calls)):
            self._launch(client, job, index)
        return job.future

    def promote(self, group: Hashable, to: Priority) -> int:
        """Submit the unfinished chunks of ``group``'s less urgent jobs again at ``to``."""
        to = Priority(to)
        with self._lock:
            jobs = [j for j in self._jobs.get(group, ()) if j.level > to]
            for job in jobs:
                job.level = to
        if not jobs:
            return 0
        try:
            client = self.link.client()
        except WorkerError:
            return 0  # not connected: these jobs fail on their own, a person's action must not
        return sum(self._launch(client, job, i) for job in jobs for i in list(job.attempts))

    def queued(self) -> dict[str, int]:
        """Unfinished chunks at each level (queued or running: the cluster knows which)."""
        out = {p.name.lower(): 0 for p in Priority}
        with self._lock:
            for jobs in self._jobs.values():
                for job in jobs:
                    out[job.level.name.lower()] += len(job.attempts)
        return out

    def fail_all(self, exc: BaseException) -> None:
        with self._lock:
            jobs = [job for group in self._jobs.values() for job in group]
        for job in jobs:
            self._fail(job, exc)

    # --- one chunk ---------------------------------------------------------------------------
    def _launch(self, client: Any, job: _Job, index: int) -> int:
        """Submit (a copy of) chunk ``index`` at the job's level; 1 if it was submitted."""
        fn, args = job.calls[index]
        with self._lock:
            if index not in job.attempts or job.future.done():
                return 0
            dfut = client.submit(
                fn,
                *args,
                key=f"swarmatlas_{job.kind}-{uuid.uuid4().hex}",  # Dask groups by the prefix
                pure=False,
                priority=user_priority(job.level, index),
            )
            job.attempts[index].append(dfut)
        dfut.add_done_callback(functools.partial(self._settle, job, index))
        return 1

    def _settle(self, job: _Job, index: int, dfut: Any) -> None:
        """A copy of a chunk is done (called in Dask's callback thread)."""
        with self._lock:
            if job.future.done() or dfut not in job.attempts.get(index, ()):
                return  # another copy won, or the job is over
        if dfut.status == "lost":  # its result went with a worker before we had it
            with self._lock, contextlib.suppress(ValueError):
                job.attempts[index].remove(dfut)
            with contextlib.suppress(WorkerError):
                self._launch(self.link.client(), job, index)
            return
        try:
            if dfut.status == "cancelled":
                raise FutureCancelledError(dfut.key, "scheduler-connection-lost")
            value = dfut.result()
        except _CANCELLED:
            self._fail(job, self.link.lost_error())
            return
        except _DISCONNECTED:  # a worker or the scheduler went while the result was on its way
            with self._lock, contextlib.suppress(ValueError):
                job.attempts[index].remove(dfut)
            try:  # still connected: fetch it again (run again if it is gone); else say so
                self._launch(self.link.client(), job, index)
            except WorkerError:
                self._fail(job, self.link.lost_error())
            return
        except KilledWorker as exc:
            self._fail(job, WorkerError(f"Dask workers kept dying while running one task: {exc}"))
            return
        except BaseException as exc:  # the task's own error (bad input...): the caller's
            self._fail(job, exc)
            return
        self._finish_chunk(job, index, dfut, value)

    def _finish_chunk(self, job: _Job, index: int, dfut: Any, value: Any) -> None:
        with self._lock:
            copies = job.attempts.pop(index, [])
            job.results[index] = value
            finished = not job.attempts
            if finished:
                self._forget(job)
        for other in copies:
            if other is not dfut:
                other.cancel()
        if finished:
            try:
                result = job.combine(job.results)
            except BaseException as exc:
                self._fail(job, exc)
                return
            with contextlib.suppress(InvalidStateError):
                job.future.set_result(result)

    def _forget(self, job: _Job) -> None:
        """Drop a job from its group (the lock is held)."""
        jobs = self._jobs.get(job.group)
        if jobs is not None:
            jobs.discard(job)
            if not jobs:
                del self._jobs[job.group]

    def _fail(self, job: _Job, exc: BaseException) -> None:
        with self._lock:
            pending = [f for copies in job.attempts.values() for f in copies]
            job.attempts.clear()
            self._forget(job)
        with contextlib.suppress(InvalidStateError):
            job.future.set_exception(exc)
        for dfut in pending:  # nobody wants them now
            with contextlib.suppress(Exception):
                dfut.cancel()

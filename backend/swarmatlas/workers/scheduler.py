"""Feeding a pool's workers: interactive work first, background work shared fairly, one retry layer.

A *job* is one call of a pool (a batch of genomes split into chunks, or one render); each chunk
is a *task*. The :class:`Dispatcher` keeps at most ``slots`` tasks on the executor at once (one
per worker), so a new task never waits behind more than one task per worker. It picks the next
task from the most urgent level that has one:

1. ``INTERACTIVE``: small jobs a person waits for right now (a playground simulation, the
   render of a GIF the browser asked for);
2. ``SOON``: work a person will look at next (a generation they wait for, renders made before
   the browser asks for them); a GET for such a render promotes it to interactive;
3. ``BACKGROUND``: searches running ahead of the person.

Within a level the tasks are taken round-robin over their *groups* (one group per session, or
per render), so one large batch never starves the others, whatever its size.

A worker that dies takes its task with it: the executor is replaced and every task it lost is
queued again (at the front), so a killed worker costs time, not results. A job whose tasks were
lost in more than ``max_restarts`` executors fails with :class:`WorkerError`. This is the only
place SwarmAtlas retries work.
"""

from __future__ import annotations

import contextlib
import functools
import threading
from collections import OrderedDict, deque
from collections.abc import Callable, Hashable, Sequence
from concurrent.futures import CancelledError, Executor, Future, InvalidStateError
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any


class Priority(IntEnum):
    """How soon a job's tasks run: every task of a level goes before any of the next."""

    INTERACTIVE = 0
    SOON = 1
    BACKGROUND = 2


class WorkerError(RuntimeError):
    """The pool could not finish a job (workers kept dying, or the pool is closed)."""


Call = tuple[Callable[..., Any], tuple[Any, ...], dict[str, Any]]


@dataclass(eq=False)
class _Job:
    calls: Sequence[Call]
    combine: Callable[[list[Any]], Any]
    priority: Priority
    group: Hashable
    future: Future[Any] = field(default_factory=Future)
    results: list[Any] = field(default_factory=list)
    remaining: int = 0
    lost_in: set[int] = field(default_factory=set)  # executor epochs that lost a task

    def __post_init__(self) -> None:
        self.results = [None] * len(self.calls)
        self.remaining = len(self.calls)


_Task = tuple[_Job, int]


class Dispatcher:
    """Runs jobs' tasks on an executor, at most ``slots`` at once, interactive first.

    Args:
        make_executor: builds a fresh executor (called again after a worker died).
        slots: tasks on the executor at once (its number of workers).
        max_restarts: executors one job may lose tasks in before it fails.
    """

    def __init__(
        self, make_executor: Callable[[], Executor], slots: int, *, max_restarts: int = 3
    ) -> None:
        if slots < 1:
            raise ValueError(f"slots must be >= 1, got {slots}")
        self._make = make_executor
        self.slots = slots
        self.max_restarts = max_restarts
        self.restarts = 0
        self._cond = threading.Condition()
        self._queues: dict[Priority, OrderedDict[Hashable, deque[_Task]]] = {
            p: OrderedDict() for p in Priority
        }
        self._inflight = 0
        self._epoch = 0
        self._broken_epoch: int | None = None
        self._closed = False
        self._executor = make_executor()
        self._thread = threading.Thread(target=self._loop, name="swarmatlas-dispatch", daemon=True)
        self._thread.start()

    # --- the public side ---------------------------------------------------------------------
    def submit(
        self,
        calls: Sequence[Call],
        *,
        combine: Callable[[list[Any]], Any] = lambda results: results,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
    ) -> Future[Any]:
        """Queue a job; its Future resolves to ``combine(results in call order)``."""
        job = _Job(calls=calls, combine=combine, priority=Priority(priority), group=group)
        if not calls:
            job.future.set_result(combine([]))
            return job.future
        with self._cond:
            if self._closed:
                raise WorkerError("the worker pool is closed")
            for i in range(len(calls)):
                self._queue(job, i)
            self._cond.notify_all()
        return job.future

    def promote(self, group: Hashable, to: Priority = Priority.INTERACTIVE) -> int:
        """Move the queued tasks of ``group`` from less urgent levels to ``to``; how many."""
        moved = 0
        with self._cond:
            for level in Priority:
                if level <= to:
                    continue
                tasks = self._queues[level].pop(group, deque())
                for job, index in tasks:
                    job.priority = to
                    self._queue(job, index)
                moved += len(tasks)
            self._cond.notify_all()
        return moved

    def queued(self) -> dict[str, int]:
        """Tasks waiting at each level and running: ``{"interactive": n, "soon": m,
        "background": b, "running": r}``."""
        with self._cond:
            out = {p.name.lower(): sum(map(len, self._queues[p].values())) for p in Priority}
            return {**out, "running": self._inflight}

    def worker_executor(self) -> Executor:
        """The current executor (tests look at its processes)."""
        with self._cond:
            return self._executor

    def close(self) -> None:
        """Stop: queued jobs fail with WorkerError, the executor shuts down. Idempotent."""
        with self._cond:
            if self._closed:
                return
            self._closed = True
            pending = [task for p in Priority for q in self._queues[p].values() for task in q]
            for queues in self._queues.values():
                queues.clear()
            self._cond.notify_all()
            executor = self._executor
        for job in {job for job, _ in pending}:
            _fail(job, WorkerError("the worker pool is closed"))
        executor.shutdown(wait=True, cancel_futures=True)
        self._thread.join(timeout=5)

    # --- the dispatch thread -----------------------------------------------------------------
    def _queue(self, job: _Job, index: int, *, front: bool = False) -> None:
        queues = self._queues[job.priority]
        q = queues.get(job.group)
        if q is None:
            q = queues[job.group] = deque()
            if front:
                queues.move_to_end(job.group, last=False)
        (q.appendleft if front else q.append)((job, index))

    def _pick(self) -> _Task | None:
        for level in Priority:
            queues = self._queues[level]
            while queues:
                group, q = next(iter(queues.items()))
                task = q.popleft()
                if q:
                    queues.move_to_end(group)  # round-robin: the group goes last
                else:
                    del queues[group]
                if not task[0].future.done():
                    return task
        return None

    def _loop(self) -> None:
        while True:
            with self._cond:
                task: _Task | None = None
                while not self._closed:
                    if self._broken_epoch is not None:
                        self._replace_executor()
                    if self._inflight < self.slots:
                        task = self._pick()
                        if task is not None:
                            break
                    self._cond.wait()
                if self._closed:
                    return
                assert task is not None
                self._inflight += 1
                executor, epoch = self._executor, self._epoch
            job, index = task
            fn, args, kwargs = job.calls[index]
            try:
                fut = executor.submit(fn, *args, **kwargs)
            except (BrokenProcessPool, RuntimeError):  # broken, or shut down by a replacement
                self._lost(task, epoch)
                continue
            fut.add_done_callback(functools.partial(self._done, task, epoch))

    def _replace_executor(self) -> None:
        """Swap in a fresh executor (called with the lock held, by the dispatch thread)."""
        old = self._executor
        self._executor = self._make()
        self._epoch += 1
        self._broken_epoch = None
        self.restarts += 1
        old.shutdown(wait=False, cancel_futures=True)

    def _lost(self, task: _Task, epoch: int) -> None:
        job, index = task
        with self._cond:
            self._inflight -= 1
            if epoch == self._epoch:
                self._broken_epoch = epoch
            job.lost_in.add(epoch)
            if len(job.lost_in) > self.max_restarts:
                failed = True
            else:
                failed = False
                if not self._closed:
                    self._queue(job, index, front=True)
            self._cond.notify_all()
        if failed:
            n = len(job.lost_in)
            _fail(job, WorkerError(f"workers died {n} times while running one job; giving up"))
        elif self._closed:
            _fail(job, WorkerError("the worker pool is closed"))

    def _done(self, task: _Task, epoch: int, fut: Future[Any]) -> None:
        job, index = task
        try:
            result = fut.result()
        except (BrokenProcessPool, CancelledError):
            self._lost(task, epoch)  # a worker died, or the executor was replaced
            return
        except BaseException as exc:
            with self._cond:
                self._inflight -= 1
                self._cond.notify_all()
            _fail(job, exc)
            return
        with self._cond:
            self._inflight -= 1
            job.results[index] = result
            job.remaining -= 1
            finished = job.remaining == 0
            self._cond.notify_all()
        if finished:
            try:
                value = job.combine(job.results)
            except BaseException as exc:
                _fail(job, exc)
                return
            with contextlib.suppress(InvalidStateError):
                job.future.set_result(value)


def _fail(job: _Job, exc: BaseException) -> None:
    with contextlib.suppress(InvalidStateError):  # another task of the job settled it first
        job.future.set_exception(exc)

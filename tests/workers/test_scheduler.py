"""The dispatcher: interactive work first, background round-robin by group, one retry layer."""

from __future__ import annotations

import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

import pytest

from swarmatlas.workers.scheduler import Dispatcher, Priority, WorkerError


class Recorder:
    """Task functions that log their name when they run; ``gate`` holds the first one, which
    sets ``started`` once it occupies its slot."""

    def __init__(self) -> None:
        self.order: list[str] = []
        self.lock = threading.Lock()
        self.gate = threading.Event()
        self.started = threading.Event()

    def blocker(self) -> str:
        self.started.set()
        self.gate.wait(10)
        return "blocker"

    def occupying(self) -> None:
        """Wait until the blocker occupies the only slot."""
        assert self.started.wait(10), "the blocker never started"

    def work(self, name: str) -> str:
        with self.lock:
            self.order.append(name)
        return name


def one_worker() -> Dispatcher:
    return Dispatcher(lambda: ThreadPoolExecutor(max_workers=1), 1)


def _calls(rec: Recorder, *names: str) -> list[tuple[Any, tuple[Any, ...], dict[str, Any]]]:
    return [(rec.work, (n,), {}) for n in names]


def test_interactive_tasks_overtake_queued_background_tasks() -> None:
    rec, d = Recorder(), one_worker()
    try:
        first = d.submit([(rec.blocker, (), {})], priority=Priority.BACKGROUND, group="a")
        rec.occupying()
        back = d.submit(_calls(rec, "b1", "b2", "b3"), priority=Priority.BACKGROUND, group="a")
        now = d.submit(_calls(rec, "i1"), priority=Priority.INTERACTIVE)
        rec.gate.set()
        assert now.result(5) == ["i1"] and back.result(5) == ["b1", "b2", "b3"]
        assert first.result(5) == ["blocker"]
        assert rec.order == ["i1", "b1", "b2", "b3"]
    finally:
        d.close()


def test_background_groups_take_turns() -> None:
    rec, d = Recorder(), one_worker()
    try:
        d.submit([(rec.blocker, (), {})], group="x")
        rec.occupying()
        a = d.submit(_calls(rec, "a1", "a2", "a3"), group="a")
        b = d.submit(_calls(rec, "b1"), group="b")
        c = d.submit(_calls(rec, "c1", "c2"), group="c")
        rec.gate.set()
        for fut in (a, b, c):
            fut.result(5)
        assert rec.order == ["a1", "b1", "c1", "a2", "c2", "a3"]
    finally:
        d.close()


def test_promote_moves_a_group_ahead_of_other_background_work() -> None:
    rec, d = Recorder(), one_worker()
    try:
        d.submit([(rec.blocker, (), {})], group="x")
        rec.occupying()
        a = d.submit(_calls(rec, "a1", "a2"), group="a")
        b = d.submit(_calls(rec, "b1", "b2"), group="b")
        assert d.promote("b") == 2
        assert d.queued() == {"interactive": 2, "soon": 0, "background": 2, "running": 1}
        rec.gate.set()
        a.result(5), b.result(5)
        assert rec.order == ["b1", "b2", "a1", "a2"]
    finally:
        d.close()


def test_results_come_back_in_call_order_and_combined() -> None:
    d = Dispatcher(lambda: ThreadPoolExecutor(max_workers=3), 3)
    try:
        calls = [(time.sleep, (0.03 * (5 - i),), {}) for i in range(5)]
        fut = d.submit(calls, combine=lambda rs: len(rs), priority=Priority.INTERACTIVE)
        assert fut.result(5) == 5
        assert d.submit([(lambda x: x * 2, (i,), {}) for i in range(7)]).result(5) == [
            0,
            2,
            4,
            6,
            8,
            10,
            12,
        ]
    finally:
        d.close()


def test_a_task_error_fails_its_job_only() -> None:
    d = one_worker()
    try:
        bad = d.submit([(int, ("x",), {})])
        with pytest.raises(ValueError, match="invalid literal"):
            bad.result(5)
        assert d.submit([(int, ("7",), {})]).result(5) == [7]
    finally:
        d.close()


class FlakyExecutor(ThreadPoolExecutor):
    """An executor whose first ``fail`` submissions come back as a dead worker."""

    failures = 0

    def __init__(self, fail: int) -> None:
        super().__init__(max_workers=1)
        self.fail = fail

    def submit(self, fn: Any, /, *args: Any, **kwargs: Any) -> Future[Any]:
        if FlakyExecutor.failures < self.fail:
            FlakyExecutor.failures += 1
            fut: Future[Any] = Future()
            fut.set_exception(BrokenProcessPool("a worker died"))
            return fut
        return super().submit(fn, *args, **kwargs)


def test_work_lost_to_a_dead_worker_is_rerun_on_a_new_executor() -> None:
    FlakyExecutor.failures = 0
    d = Dispatcher(lambda: FlakyExecutor(fail=2), 1, max_restarts=3)
    try:
        assert d.submit([(abs, (-3,), {})]).result(5) == [3]
        assert d.restarts == 2
    finally:
        d.close()


def test_a_job_that_keeps_losing_workers_fails_with_a_clear_error() -> None:
    FlakyExecutor.failures = 0
    d = Dispatcher(lambda: FlakyExecutor(fail=100), 1, max_restarts=2)
    try:
        with pytest.raises(WorkerError, match="workers died 3 times"):
            d.submit([(abs, (-3,), {})]).result(5)
    finally:
        d.close()


def test_closing_fails_queued_jobs() -> None:
    rec, d = Recorder(), one_worker()
    d.submit([(rec.blocker, (), {})])
    rec.occupying()
    queued = d.submit(_calls(rec, "late"))
    closer = threading.Thread(target=d.close)
    closer.start()  # close waits for the running blocker, but fails the queued job at once
    with pytest.raises(WorkerError, match="closed"):
        queued.result(5)
    rec.gate.set()
    closer.join(5)
    assert rec.order == []
    with pytest.raises(WorkerError, match="closed"):
        d.submit(_calls(rec, "after"))


def test_three_levels_each_before_the_next_and_round_robin_within() -> None:
    rec, d = Recorder(), one_worker()
    try:
        d.submit([(rec.blocker, (), {})], group="x")
        rec.occupying()
        futs = [
            d.submit(_calls(rec, "b1", "b2"), priority=Priority.BACKGROUND, group="b"),
            d.submit(_calls(rec, "s1", "s2"), priority=Priority.SOON, group="s"),
            d.submit(_calls(rec, "t1"), priority=Priority.SOON, group="t"),
            d.submit(_calls(rec, "i1"), priority=Priority.INTERACTIVE),
        ]
        assert d.promote("b", Priority.SOON) == 2  # a person now waits for b
        rec.gate.set()
        for fut in futs:
            fut.result(5)
        assert rec.order == ["i1", "s1", "t1", "b1", "s2", "b2"]
    finally:
        d.close()

"""The one way a test waits: on a condition, with a deadline (never a bare sleep).

``wait_for`` polls a condition from a test's thread; ``eventually`` does the same inside an
event loop, giving every other task a turn between looks. Both fail with ``what`` in the
message, so a timeout says which condition never came true.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
import signal
import time
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

T = TypeVar("T")

#: Seconds between two looks at a condition polled from a thread.
EVERY = 0.05


def wait_for(
    condition: Callable[[], T],
    timeout: float = 60.0,
    what: str = "the condition",
    *,
    every: float = EVERY,
) -> T:
    """Poll until ``condition()`` is truthy (looking every ``every`` s) and return that value.

    Raises:
        AssertionError: still falsy after ``timeout`` seconds (the message names ``what``).
    """
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}: not met within {timeout:g} s")
        time.sleep(every)


async def eventually(
    condition: Callable[[], T], timeout: float = 10.0, what: str = "the condition"
) -> T:
    """:func:`wait_for` inside an event loop: every other task runs between two looks."""
    deadline, looks = time.monotonic() + timeout, 0
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}: not met within {timeout:g} s")
        looks += 1
        # a turn for the loop's other tasks; past the first looks, also for threads' work
        await asyncio.sleep(0 if looks < 100 else 0.001)


def process_state(pid: int) -> str | None:
    """The state letter of process ``pid`` in ``/proc`` (``R`` running or runnable, ``S``
    sleeping, ``T`` stopped, ``Z`` zombie...), None when there is no such process."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[0]


def computing(pid: int) -> bool:
    """Whether process ``pid`` is computing now: a worker waiting for its next task sleeps
    (``S``) on its queue, one running a simulation is ``R``."""
    return process_state(pid) == "R"


def children(parent: int) -> list[int]:
    """Process ids whose parent is ``parent``."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == parent:
            out.append(int(entry.name))
    return out


def hold(pids: list[int]) -> None:
    """Stop (SIGSTOP) the processes ``pids``: what they run stays unfinished until
    :func:`release`, however fast the machine is."""
    for pid in pids:
        os.kill(pid, signal.SIGSTOP)


def release(pids: list[int]) -> None:
    """Let held processes run on (SIGCONT); those gone meanwhile are skipped."""
    for pid in pids:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGCONT)

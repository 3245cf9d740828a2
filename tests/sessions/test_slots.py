"""SearchSlots: at most `limit` background turns, in arrival order, urgent turns never wait."""

from __future__ import annotations

import asyncio

import pytest

from swarmatlas.sessions.slots import SearchSlots
from tests.support import eventually


async def _hold(
    slots: SearchSlots,
    key: int,
    log: list[str],
    gate: asyncio.Event,
    urgent: list[bool] | None = None,
) -> None:
    flag = urgent or [False]
    async with slots.turn(key, urgent=lambda: flag[0]):
        log.append(f"start {key}")
        await gate.wait()
    log.append(f"end {key}")


def test_turns_are_bounded_and_fifo_and_say_where_they_wait() -> None:
    async def go() -> None:
        slots, log, gate = SearchSlots(2), [], asyncio.Event()
        tasks = [asyncio.create_task(_hold(slots, k, log, gate)) for k in range(5)]
        await eventually(lambda: slots.position(4) is not None, what="the last turn queues")
        assert log == ["start 0", "start 1"] and slots.running == 2
        assert [slots.position(k) for k in range(5)] == [None, None, 0, 1, 2]
        gate.set()
        await asyncio.gather(*tasks)
        starts = [e for e in log if e.startswith("start")]
        assert starts == [f"start {k}" for k in range(5)]  # first come, first served
        assert slots.running == 0 and slots.position(4) is None

    asyncio.run(go())


def test_an_urgent_turn_skips_the_queue_and_the_limit() -> None:
    async def go() -> None:
        slots, log, gate = SearchSlots(1), [], asyncio.Event()
        busy = asyncio.create_task(_hold(slots, 0, log, gate))
        await eventually(lambda: "start 0" in log, what="the first turn starts")
        waiting = asyncio.create_task(_hold(slots, 1, log, asyncio.Event()))
        urgent_now = asyncio.create_task(_hold(slots, 2, log, asyncio.Event(), [True]))
        await eventually(
            lambda: slots.position(1) is not None and "start 2" in log,
            what="one turn waits, the urgent one runs",
        )
        assert log == ["start 0", "start 2"]  # the person's turn runs at once
        assert slots.running == 1 and slots.position(1) == 0  # and is not counted
        for t in (waiting, urgent_now):
            t.cancel()
        gate.set()
        await asyncio.gather(busy, waiting, urgent_now, return_exceptions=True)
        assert slots.running == 0

    asyncio.run(go())


def test_nudge_lets_a_turn_through_when_it_becomes_urgent() -> None:
    async def go() -> None:
        slots, log, gate = SearchSlots(1), [], asyncio.Event()
        busy = asyncio.create_task(_hold(slots, 0, log, gate))
        await eventually(lambda: "start 0" in log, what="the first turn starts")
        flag = [False]
        later = asyncio.create_task(_hold(slots, 1, log, gate, flag))
        await eventually(lambda: slots.position(1) is not None, what="the second turn waits")
        assert log == ["start 0"] and slots.position(1) == 0
        flag[0] = True  # the person pressed Next: they now wait for this generation
        slots.nudge()
        await eventually(lambda: "start 1" in log, what="the nudged turn starts")
        assert log == ["start 0", "start 1"] and slots.position(1) is None
        gate.set()
        await asyncio.gather(busy, later)

    asyncio.run(go())


def test_a_cancelled_waiter_gives_its_place_back() -> None:
    async def go() -> None:
        slots, log, gate = SearchSlots(1), [], asyncio.Event()
        busy = asyncio.create_task(_hold(slots, 0, log, gate))
        await eventually(lambda: "start 0" in log, what="the first turn starts")
        gone = asyncio.create_task(_hold(slots, 1, log, gate))
        after = asyncio.create_task(_hold(slots, 2, log, gate))
        await eventually(lambda: slots.position(2) == 1, what="two turns wait")
        gone.cancel()
        await eventually(lambda: gone.done(), what="the cancelled turn ends")
        assert slots.position(2) == 0
        gate.set()
        await asyncio.gather(busy, after)
        with pytest.raises(asyncio.CancelledError):
            await gone
        assert "start 1" not in log and slots.running == 0

    asyncio.run(go())


def test_limit_must_be_positive() -> None:
    with pytest.raises(ValueError, match="limit must be >= 1"):
        SearchSlots(0)

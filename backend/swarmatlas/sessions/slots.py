"""How many background searches run at once: a bounded, fair, visible set of turns.

A search (a HIL-NS session running ahead, an Automated archive) takes a turn for each
generation it computes: ``async with slots.turn(session_id, urgent=...)``. At most ``limit``
background turns run at once; the others wait in arrival order, so every search gets its turn
and each can say where it is in the queue (:meth:`SearchSlots.position`). A turn whose person
is waiting for it (``urgent()`` is true: the shown HIL-NS generation is the one being computed)
never waits and does not count against the limit; :meth:`SearchSlots.nudge` re-checks the
waiting turns when something a person did may have made one urgent.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator, Callable, Hashable
from contextlib import asynccontextmanager
from dataclasses import dataclass, field


@dataclass(eq=False)
class _Turn:
    key: Hashable
    urgent: Callable[[], bool]
    admitted: bool = False
    counted: bool = False  # against the limit (a background turn)
    ready: asyncio.Event = field(default_factory=asyncio.Event)


class SearchSlots:
    """At most ``limit`` background turns at once; urgent turns go straight through."""

    def __init__(self, limit: int) -> None:
        if limit < 1:
            raise ValueError(f"limit must be >= 1, got {limit}")
        self.limit = limit
        self.running = 0  #: background turns running now
        self._waiting: list[_Turn] = []

    def position(self, key: Hashable) -> int | None:
        """How many waiting turns are ahead of ``key``'s (None: ``key`` is not waiting)."""
        for i, turn in enumerate(self._waiting):
            if turn.key == key:
                return i
        return None

    def nudge(self) -> None:
        """Let through every waiting turn that became urgent, and fill free places."""
        for turn in list(self._waiting):
            if turn.urgent():
                self._waiting.remove(turn)
                self._admit(turn, counted=False)
        self._fill()

    def _admit(self, turn: _Turn, *, counted: bool) -> None:
        turn.admitted, turn.counted = True, counted
        if counted:
            self.running += 1
        turn.ready.set()

    def _fill(self) -> None:
        while self._waiting and self.running < self.limit:
            self._admit(self._waiting.pop(0), counted=True)

    def _release(self, turn: _Turn) -> None:
        if turn.counted:
            self.running -= 1
        turn.admitted = turn.counted = False
        self._fill()

    @asynccontextmanager
    async def turn(
        self, key: Hashable, *, urgent: Callable[[], bool] = lambda: False
    ) -> AsyncIterator[None]:
        """Hold a turn for one generation of ``key``'s search (waits while all are taken)."""
        turn = _Turn(key, urgent)
        if urgent():
            self._admit(turn, counted=False)
        elif self.running < self.limit and not self._waiting:
            self._admit(turn, counted=True)
        else:
            self._waiting.append(turn)
            try:
                await turn.ready.wait()
            except asyncio.CancelledError:
                if turn.admitted:  # let through just as it was cancelled: give it back
                    self._release(turn)
                else:
                    self._waiting.remove(turn)
                raise
        try:
            yield
        finally:
            self._release(turn)

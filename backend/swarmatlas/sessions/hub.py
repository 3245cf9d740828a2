"""A publish/subscribe hub: sessions publish events, WebSocket clients subscribe by session id.

Each subscriber gets its own bounded queue; a subscriber too slow to keep up loses its oldest
events rather than slowing the sessions down. The hub lives in the API's event loop.
"""

from __future__ import annotations

import asyncio
import contextlib
from typing import Any

QUEUE_SIZE = 256


class EventHub:
    """Fan-out of JSON-ready event dicts to the subscribers of each session."""

    def __init__(self) -> None:
        self._subs: dict[int, set[asyncio.Queue[dict[str, Any]]]] = {}

    def subscribe(self, session_id: int) -> asyncio.Queue[dict[str, Any]]:
        queue: asyncio.Queue[dict[str, Any]] = asyncio.Queue(maxsize=QUEUE_SIZE)
        self._subs.setdefault(session_id, set()).add(queue)
        return queue

    def unsubscribe(self, session_id: int, queue: asyncio.Queue[dict[str, Any]]) -> None:
        subs = self._subs.get(session_id)
        if subs is not None:
            subs.discard(queue)
            if not subs:
                del self._subs[session_id]

    def subscribers(self, session_id: int) -> int:
        return len(self._subs.get(session_id, ()))

    def publish(self, session_id: int, event: dict[str, Any]) -> None:
        """Send ``event`` (gets ``session_id`` added) to every subscriber of the session."""
        message = {"session_id": session_id, **event}
        for queue in list(self._subs.get(session_id, ())):
            if queue.full():
                with contextlib.suppress(asyncio.QueueEmpty):
                    queue.get_nowait()
            queue.put_nowait(message)

"""A publish/subscribe hub: sessions publish events, WebSocket clients subscribe by session id.

Each subscriber gets its own bounded queue of JSON-ready dicts; a subscriber too slow to keep up
loses its oldest events rather than slowing the sessions down. The hub lives in the API's event
loop. Events are the typed models of :mod:`swarmatlas.sessions.vocabulary`, serialised once.
"""

from __future__ import annotations

import asyncio
import contextlib
from typing import Any

from pydantic import BaseModel

QUEUE_SIZE = 256


class EventHub:
    """Fan-out of session events to the subscribers of each session."""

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

    def publish(self, event: BaseModel) -> None:
        """Send ``event`` (a session event: it names its ``session_id``) to its subscribers."""
        session_id = int(getattr(event, "session_id"))  # noqa: B009 (every event model has it)
        subs = self._subs.get(session_id)
        if not subs:
            return
        message = event.model_dump(mode="json")
        for queue in list(subs):
            if queue.full():
                with contextlib.suppress(asyncio.QueueEmpty):
                    queue.get_nowait()
            queue.put_nowait(message)

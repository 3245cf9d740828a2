"""The WebSocket ``/api/sessions/{id}/events``: generation-ready, render-ready, progress pushes.

On connect the client gets a ``hello`` with the session's progress, then every event the
session publishes. Messages are JSON objects with a ``type`` field.
"""

from __future__ import annotations

import asyncio
from typing import Any

from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from swarmatlas.store.repo import NotFoundError

router = APIRouter(tags=["sessions"])


@router.websocket("/sessions/{session_id}/events")
async def session_events(websocket: WebSocket, session_id: int) -> None:
    services = websocket.app.state.services
    try:
        runner = await services.sessions.get(session_id)
    except NotFoundError as exc:
        await websocket.close(code=4404, reason=str(exc))
        return
    await websocket.accept()
    queue = services.hub.subscribe(session_id)
    receiver: asyncio.Task[str] | None = None
    getter: asyncio.Task[dict[str, Any]] | None = None
    try:
        await websocket.send_json(
            {
                "type": "hello",
                "session_id": session_id,
                "generation": runner.shown_index(),
                "progress": runner.progress(),
            }
        )
        receiver = asyncio.create_task(websocket.receive_text())
        while True:
            getter = asyncio.create_task(queue.get())
            done, _ = await asyncio.wait({getter, receiver}, return_when=asyncio.FIRST_COMPLETED)
            if getter in done:
                await websocket.send_json(getter.result())
            else:
                getter.cancel()
            if receiver in done:  # the client closed (raises) or sent text (ignored)
                receiver.result()
                receiver = asyncio.create_task(websocket.receive_text())
    except (WebSocketDisconnect, RuntimeError):
        pass
    finally:
        services.hub.unsubscribe(session_id, queue)
        for task in (receiver, getter):
            if task is not None:
                task.cancel()

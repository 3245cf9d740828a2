"""The WebSocket ``/api/sessions/{id}/events``: the session's events, pushed as they happen.

On connect the client gets a ``hello`` (where the session is), then every event the session
publishes: the models of :mod:`swarmatlas.sessions.vocabulary` (``SessionEvent`` in the
OpenAPI schema), as JSON objects with a ``type`` field. Connecting starts nothing. The
handshake passes the guard (a page of another site is refused) and the token check first; a
participant's socket on a session that is not theirs is closed exactly as for one that does
not exist (accepted, then closed with code 4404).
"""

from __future__ import annotations

import asyncio
from typing import Any

from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from swarmatlas.api.access import participant_may_read_session
from swarmatlas.api.auth import optional_caller
from swarmatlas.api.deps import MAX_ID, AppState
from swarmatlas.errors import NotFoundError
from swarmatlas.sessions.vocabulary import HelloEvent

router = APIRouter(tags=["sessions"])


@router.websocket("/sessions/{session_id:int}/events")
async def session_events(websocket: WebSocket, session_id: int) -> None:
    state: AppState = websocket.app.state.swarmatlas
    try:
        if not 1 <= session_id <= MAX_ID:
            raise NotFoundError(session_id)
        if not participant_may_read_session(state, optional_caller(websocket), session_id):
            raise NotFoundError(session_id)
        runner = await state.sessions.get(session_id)
    except NotFoundError:
        # accepted, then closed with 4404 (the WebSocket's "not found"): a close before the
        # accept reaches a browser as an HTTP 403 and code 1006, which it would retry forever
        await websocket.accept()
        await websocket.close(code=4404, reason=f"session {session_id} does not exist")
        return
    await websocket.accept()
    hub = state.services.hub
    queue = hub.subscribe(session_id)
    receiver: asyncio.Task[str] | None = None
    getter: asyncio.Task[dict[str, Any]] | None = None
    try:
        hello = HelloEvent(
            session_id=session_id,
            generation=runner.shown_index(),
            status=runner.status,
            progress=runner.progress(),
        )
        await websocket.send_json(hello.model_dump(mode="json"))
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
        hub.unsubscribe(session_id, queue)
        for task in (receiver, getter):
            if task is not None:
                task.cancel()

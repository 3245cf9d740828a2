"""The WebSocket pushes generation-ready (HIL-NS), render-ready and suggestions-ready (Swarm
Chemistry)."""

from __future__ import annotations

from typing import Any

import pytest
from fastapi.testclient import TestClient
from pydantic import BaseModel

from tests.support import wait_for


def _until(ws: Any, kind: str, limit: int = 200) -> dict:
    for _ in range(limit):
        msg = ws.receive_json()
        if msg["type"] == kind:
            return msg
    raise AssertionError(f"no {kind} event in {limit} messages")


def test_hil_ns_pushes_generation_ready_with_render_urls(client: TestClient) -> None:
    sid = client.post(
        "/api/sessions",
        json={"mode": "hil-ns", "seed": 1, "steps": 80, "population": 10, "generations": 2},
    ).json()["id"]
    with client.websocket_connect(f"/api/sessions/{sid}/events") as ws:
        assert ws.receive_json()["type"] == "hello"
        msg = _until(ws, "generation-ready")
        assert msg["session_id"] == sid
        assert len(msg["tiles"]) == 3 and msg["tiles"][0]["gif_url"].endswith(".gif")
        assert client.get(msg["tiles"][0]["gif_url"]).status_code == 200


def test_chemistry_pushes_a_render_ready_per_tile(client: TestClient) -> None:
    sid = client.post(
        "/api/sessions", json={"mode": "swarm-chemistry", "seed": 1, "steps": 50}
    ).json()["id"]
    with client.websocket_connect(f"/api/sessions/{sid}/events") as ws:
        ws.receive_json()
        client.post(f"/api/sessions/{sid}/advance", json={"selected": [0]})
        assert _until(ws, "generation-ready")["generation"] == 1
        tiles: set[int] = set()
        while len(tiles) < 8:
            msg = _until(ws, "render-ready")
            if msg["generation"] == 1:  # the first generation's renders may still arrive
                tiles.add(msg["tile"]["tile"])
                assert client.get(msg["tile"]["gif_url"]).status_code == 200
        assert tiles == set(range(8))


@pytest.mark.timeout(60)  # a missing event would block the socket read
def test_chemistry_answers_an_advance_first_and_pushes_its_suggestions_after(
    client: TestClient,
) -> None:
    sid = client.post(
        "/api/sessions", json={"mode": "swarm-chemistry", "seed": 2, "steps": 50}
    ).json()["id"]
    # the gallery prior is computed once, in the background: wait until the first tiles have it
    wait_for(
        lambda: all(
            t["suggestions"] for t in client.get(f"/api/sessions/{sid}").json()["current"]["tiles"]
        )
    )
    with client.websocket_connect(f"/api/sessions/{sid}/events") as ws:
        ws.receive_json()
        answer = client.post(f"/api/sessions/{sid}/advance", json={"selected": [1]}).json()
        keys = [t["key"] for t in answer["current"]["tiles"]]
        msg = _until(ws, "suggestions-ready")
        assert msg["generation"] == 1 and [t["key"] for t in msg["tiles"]] == keys
        assert all(1 <= len(t["suggestions"]) <= 3 for t in msg["tiles"])
    # kept with the generation: a read sees them
    state = client.get(f"/api/sessions/{sid}").json()
    assert [t["suggestions"] for t in state["current"]["tiles"]] == [
        t["suggestions"] for t in msg["tiles"]
    ]


class Marker(BaseModel):
    """An event the test publishes itself: everything published before it arrives before it."""

    type: str = "test-marker"
    session_id: int


def _events_until_quiet(client: TestClient, ws: Any, sid: int) -> list[dict]:
    """Every event of ``sid`` up to the moment its session has no background work left (a
    suggestions push is the last step of such work): a marker published then ends the list."""
    app_state = client.app.state.swarmatlas  # type: ignore[attr-defined]

    async def quiet() -> bool:
        runner = await app_state.sessions.get(sid)
        if runner.running:
            return False
        app_state.services.hub.publish(Marker(session_id=sid))
        return True

    wait_for(lambda: client.portal.call(quiet), what="the session's background work ends")
    events = []
    while (msg := ws.receive_json())["type"] != "test-marker":
        events.append(msg)
    return events


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("mode", "pushes"), [("off", 0), ("prior", 1)])
def test_chemistry_pushes_suggestions_only_when_they_are_on(
    client: TestClient, mode: str, pushes: int
) -> None:
    sid = client.post(
        "/api/sessions",
        json={"mode": "swarm-chemistry", "seed": 2, "steps": 50, "suggestions": mode},
    ).json()["id"]
    with client.websocket_connect(f"/api/sessions/{sid}/events") as ws:
        ws.receive_json()
        client.post(f"/api/sessions/{sid}/advance", json={"selected": [1]})
        seen, events = set(), []
        while len(seen) < 8:  # every render of the new generation
            events.append(msg := ws.receive_json())
            if msg["type"] == "render-ready" and msg["generation"] == 1:
                seen.add(msg["tile"]["tile"])
                if mode == "off":
                    assert msg["tile"]["suggestions"] == []
        # and on, until everything that could push one has happened
        events += _events_until_quiet(client, ws, sid)
    kinds = [m["type"] for m in events]
    assert kinds.count("suggestions-ready") == pushes, kinds


def test_unknown_session_socket_is_closed(client: TestClient) -> None:
    from starlette.websockets import WebSocketDisconnect

    with (
        pytest.raises(WebSocketDisconnect) as info,
        client.websocket_connect("/api/sessions/999/events") as ws,
    ):
        ws.receive_json()
    assert info.value.code == 4404

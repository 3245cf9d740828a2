"""The WebSocket pushes generation-ready (HIL-NS) and render-ready (Swarm Chemistry)."""

from __future__ import annotations

from typing import Any

from fastapi.testclient import TestClient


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


def test_unknown_session_socket_is_closed(client: TestClient) -> None:
    import pytest
    from starlette.websockets import WebSocketDisconnect

    with (
        pytest.raises(WebSocketDisconnect) as info,
        client.websocket_connect("/api/sessions/999/events") as ws,
    ):
        ws.receive_json()
    assert info.value.code == 4404

"""Access control and the browser-attack defences against real ``swarmatlas serve`` processes:
participants isolated (404), tokens required (401), revocation, the refusal to listen beyond
loopback without a token, DNS rebinding, cross-site requests and WebSockets, request sizes,
paths outside the data folder."""

from __future__ import annotations

import json
import os
import socket
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect

from tests.e2e_server.support import Server, serve_refuses

pytestmark = pytest.mark.slow

ADMIN = "real-server-admin-token-0123456789"
STUDY = {
    "name": "Security",
    "order": "fixed",
    "conditions": [
        {"mode": "swarm-chemistry", "options": {"steps": 60}, "vary_seed": True},
        {"mode": "hil-rand", "options": {"steps": 60}},
    ],
}


def auth(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Server, list[dict[str, Any]]]]:
    """A server with an admin token; participants A and B working, each having saved a tile."""
    tmp = tmp_path_factory.mktemp("lab")
    server = Server(tmp / "data", env={"SWARMATLAS_ADMIN_TOKEN": ADMIN}, token=ADMIN).start()
    try:
        study = server.post("/api/studies", STUDY)
        people = server.post(f"/api/studies/{study['id']}/participants", {"count": 2})
        for person in people:
            h = auth(person["token"])
            me = httpx.post(f"{server.url}/api/me/begin", headers=h, timeout=60).json()
            sid = me["current"]["session_id"]
            state = httpx.get(f"{server.url}/api/sessions/{sid}", headers=h, timeout=60).json()
            disc = httpx.post(
                f"{server.url}/api/taxonomies/{me['taxonomy_id']}/discoveries",
                json={"session_id": sid, "generation": 0, "tile": 0, "label": "Mine"},
                headers=h,
                timeout=60,
            ).json()
            person.update(
                session=sid,
                taxonomy=me["taxonomy_id"],
                discovery=disc["id"],
                gif=state["current"]["tiles"][0]["gif_url"],
                study=study["id"],
            )
        yield server, people
    finally:
        server.stop()


def test_a_participant_reaches_only_their_own_things(lab: Any) -> None:
    server, (a, b) = lab
    assert a["gif"] != b["gif"]
    mine = auth(a["token"])
    own = [
        f"/api/sessions/{a['session']}",
        f"/api/sessions/{a['session']}/events/export",
        f"/api/taxonomies/{a['taxonomy']}/export",
        f"/api/discoveries/{a['discovery']}",
        a["gif"],
    ]
    for path in own:
        assert httpx.get(server.url + path, headers=mine, timeout=60).status_code == 200, path
    theirs = [
        f"/api/sessions/{b['session']}",
        f"/api/sessions/{b['session']}/events/export?format=csv",
        f"/api/taxonomies/{b['taxonomy']}",
        f"/api/taxonomies/{b['taxonomy']}/export?format=csv",
        f"/api/discoveries/{b['discovery']}",
        b["gif"],
        f"/api/studies/{a['study']}/export?format=json",
        f"/api/studies/{a['study']}/results",
    ]
    for path in theirs:
        r = httpx.get(server.url + path, headers=mine, timeout=60)
        assert r.status_code == 404, (path, r.text)
    changes = [
        ("POST", f"/api/sessions/{b['session']}/advance", {"selected": [0]}),
        ("POST", f"/api/taxonomies/{b['taxonomy']}/labels", {"label": "Theirs"}),
        ("PATCH", f"/api/discoveries/{b['discovery']}", {"label": "Changed"}),
        ("DELETE", f"/api/discoveries/{b['discovery']}", None),
        ("POST", "/api/studies", STUDY),
        ("POST", f"/api/studies/{a['study']}/participants", {"count": 1}),
        ("POST", f"/api/studies/{a['study']}/participants/{b['participant_id']}/revoke", None),
    ]
    for method, path, body in changes:
        r = httpx.request(method, server.url + path, json=body, headers=mine, timeout=60)
        assert r.status_code == 404, (method, path, r.text)
    theirs_now = httpx.get(
        f"{server.url}/api/taxonomies/{b['taxonomy']}", headers=auth(b["token"]), timeout=60
    ).json()
    assert [d["label"] for d in theirs_now["discoveries"]] == ["Mine"]
    assert server.get(f"/api/studies/{a['study']}")["participants"] == 2


def test_a_participants_event_stream_of_another_session_is_not_found(lab: Any) -> None:
    server, (a, b) = lab
    with (
        connect(
            f"{server.ws_url}/api/sessions/{b['session']}/events",
            additional_headers=auth(a["token"]),
        ) as ws,
        pytest.raises(ConnectionClosed) as info,
    ):
        ws.recv(timeout=30)
    assert info.value.rcvd is not None and info.value.rcvd.code == 4404
    with connect(
        f"{server.ws_url}/api/sessions/{a['session']}/events", additional_headers=auth(a["token"])
    ) as ws:
        assert json.loads(ws.recv(timeout=30))["type"] == "hello"


def test_researcher_routes_need_the_token_and_a_revoked_link_stops(lab: Any) -> None:
    server, (a, b) = lab
    for headers in ({}, auth("wrong-token-0123456789abcdef"), auth(a["token"] + "x")):
        for path in ("/api/sessions", "/api/studies", f"/api/sessions/{a['session']}", "/api/me"):
            r = httpx.get(server.url + path, headers=headers, timeout=60)
            assert r.status_code == 401, (path, headers, r.text)
            assert r.headers["www-authenticate"] == "Bearer"
        r = httpx.post(
            f"{server.url}/api/taxonomies", json={"name": "x"}, headers=headers, timeout=60
        )
        assert r.status_code == 401
        with pytest.raises(InvalidStatus) as info:
            connect(
                f"{server.ws_url}/api/sessions/{a['session']}/events", additional_headers=headers
            )
        assert info.value.response.status_code == 401
    assert httpx.get(f"{server.url}/api/health", timeout=60).status_code == 200
    assert httpx.get(f"{server.url}/", timeout=60).status_code == 200  # the app's page, no data
    server.post(f"/api/studies/{b['study']}/participants/{b['participant_id']}/revoke")
    for path in ("/api/me", f"/api/sessions/{b['session']}", b["gif"]):
        r = httpx.get(server.url + path, headers=auth(b["token"]), timeout=60)
        assert r.status_code == 401 and "revoked" in r.json()["detail"], path
    assert (
        httpx.get(f"{server.url}/api/me", headers=auth(a["token"]), timeout=60).status_code == 200
    )


@pytest.fixture(scope="module")
def single_user(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    server = Server(tmp_path_factory.mktemp("single") / "data").start()
    yield server
    server.stop()


def test_dns_rebinding_and_other_sites_pages_are_refused_in_single_user_mode(
    single_user: Server,
) -> None:
    url = single_user.url
    sid = single_user.post("/api/sessions", {"mode": "hil-rand", "steps": 40})["id"]
    for host in ("evil.example", f"evil.example:{single_user.port}"):
        assert (
            httpx.get(f"{url}/api/taxonomies", headers={"Host": host}, timeout=30).status_code
            == 400
        )
        assert (
            httpx.delete(f"{url}/api/discoveries/1", headers={"Host": host}, timeout=30).status_code
            == 400
        )
    evil = {"Origin": "https://evil.example"}
    r = httpx.post(f"{url}/api/taxonomies", json={"name": "evil"}, headers=evil, timeout=30)
    assert r.status_code == 403
    r = httpx.post(f"{url}/api/sessions/{sid}/next", headers=evil, timeout=30)
    assert r.status_code == 403
    assert "access-control-allow-origin" not in httpx.get(f"{url}/api/health", headers=evil).headers
    with pytest.raises(InvalidStatus) as info:
        connect(f"{single_user.ws_url}/api/sessions/{sid}/events", origin="https://evil.example")
    assert info.value.response.status_code == 403
    same = f"http://127.0.0.1:{single_user.port}"
    with connect(f"{single_user.ws_url}/api/sessions/{sid}/events", origin=same) as ws:  # type: ignore[arg-type]
        assert json.loads(ws.recv(timeout=30))["type"] == "hello"
    assert "evil" not in [t["name"] for t in single_user.get("/api/taxonomies")]


def raw_get(server: Server, path: str) -> tuple[int, bytes]:
    """A GET sent byte for byte (HTTP clients normalise ``..`` away)."""
    with socket.create_connection(("127.0.0.1", server.port), timeout=30) as sock:
        sock.sendall(
            f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".encode()
        )
        data = b""
        while chunk := sock.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split()[1]), body


def test_no_path_reaches_a_file_outside_the_data_folder(single_user: Server) -> None:
    secrets = [b"SQLite format", b"root:x:"]
    for path in (
        "/api/renders/../../swarmatlas.db",
        "/api/renders/..%2F..%2Fswarmatlas.db",
        "/../../../../etc/passwd",
        "/..%2F..%2F..%2F..%2Fetc%2Fpasswd",
        "/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
        "/assets/../../../../../etc/passwd",
    ):
        status, body = raw_get(single_user, path)
        assert not any(s in body for s in secrets), path
        assert status in {200, 400, 404, 405, 422}, (path, status)


def test_a_request_body_over_the_limit_is_refused(single_user: Server) -> None:
    big = b'{"name": "' + b"x" * (17 * 2**20) + b'"}'
    r = httpx.post(
        f"{single_user.url}/api/taxonomies",
        content=big,
        headers={"content-type": "application/json"},
        timeout=120,
    )
    assert r.status_code == 413


def test_serve_refuses_a_public_address_without_a_token(tmp_path: Path) -> None:
    out = serve_refuses(tmp_path / "d", "--host", "0.0.0.0")
    assert "refusing to listen on 0.0.0.0 without an admin token" in out
    assert "SWARMATLAS_ADMIN_TOKEN" in out and "--admin-token-file" in out
    loose = tmp_path / "token"
    loose.write_text(ADMIN)
    loose.chmod(0o644)
    out = serve_refuses(tmp_path / "d", "--host", "0.0.0.0", "--admin-token-file", str(loose))
    assert "chmod 600" in out
    out = serve_refuses(tmp_path / "d", env={"SWARMATLAS_ADMIN_TOKEN": "short"})
    assert "at least 16 characters" in out


def test_with_an_owner_only_token_file_serve_listens_and_asks_for_the_token(tmp_path: Path) -> None:
    path = tmp_path / "token"
    path.write_text(ADMIN + "\n")
    os.chmod(path, 0o600)
    server = Server(
        tmp_path / "d", args=["--host", "0.0.0.0", "--admin-token-file", str(path)]
    ).start()
    try:
        assert httpx.get(f"{server.url}/api/sessions", timeout=30).status_code == 401
        assert (
            httpx.get(f"{server.url}/api/sessions", headers=auth(ADMIN), timeout=30).status_code
            == 200
        )
    finally:
        server.stop()


def test_the_container_opt_out_lets_serve_listen_on_every_interface(tmp_path: Path) -> None:
    """What docker-compose.yml sets (the port is published on 127.0.0.1 only)."""
    server = Server(
        tmp_path / "d", args=["--host", "0.0.0.0"], env={"SWARMATLAS_PUBLISHED_ON_LOOPBACK": "1"}
    ).start()
    try:
        assert httpx.get(f"{server.url}/api/sessions", timeout=30).status_code == 200
    finally:
        server.stop()


def test_participants_added_at_once_get_distinct_numbers_and_links(lab: Any) -> None:
    server, (a, _) = lab

    def add(_: int) -> list[dict[str, Any]]:
        r = httpx.post(
            f"{server.url}/api/studies/{a['study']}/participants",
            json={"count": 5},
            headers=auth(ADMIN),
            timeout=60,
        )
        assert r.status_code == 201, r.text
        return list(r.json())

    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=4) as ex:
        links = [link for batch in ex.map(add, range(4)) for link in batch]
    assert len({link["code"] for link in links}) == len({link["token"] for link in links}) == 20
    people = server.get(f"/api/studies/{a['study']}/participants")
    numbers = [p["number"] for p in people]
    assert sorted(numbers) == list(range(len(people)))

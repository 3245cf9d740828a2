"""Attacks through the person's own browser, also in single-user mode: DNS rebinding (Host),
cross-site requests and WebSockets (Origin), CORS, request sizes, files outside the data
folder."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from starlette.testclient import WebSocketDenialResponse

from swarmatlas.api.guard import host_name
from swarmatlas.config import Settings
from tests.api.support import running_client


@pytest.fixture
def client(tmp_path: Path) -> Iterator[TestClient]:
    static = tmp_path / "data" / "static"  # inside the data folder, next to swarmatlas.db
    static.mkdir(parents=True)
    (static / "index.html").write_text("<!doctype html><title>app</title>")
    (static / "app.js").write_text("console.log(1)")
    with running_client(tmp_path / "data", max_request_bytes=4096, static_dir=static) as c:
        yield c


@pytest.mark.parametrize(
    ("header", "name"),
    [
        ("127.0.0.1:8000", "127.0.0.1"),
        ("[::1]:8000", "::1"),
        ("LocalHost", "localhost"),
        ("evil.example:80", "evil.example"),
        ("a:b", None),
    ],
)
def test_host_names_are_read_without_their_port(header: str, name: str | None) -> None:
    assert host_name(header) == name


def test_a_host_the_server_does_not_serve_is_refused(client: TestClient) -> None:
    for host in ("evil.example", "evil.example:8000", "127.0.0.1.evil.example", "a:b"):
        r = client.get("/api/sessions", headers={"host": host})
        assert r.status_code == 400, host
        assert "does not serve the host" in r.json()["detail"]
        assert client.delete("/api/discoveries/1", headers={"host": host}).status_code == 400
        assert client.get("/", headers={"host": host}).status_code == 400  # the app's pages too
    for host in ("localhost:8000", "127.0.0.1", "[::1]:8000", "testserver"):
        assert client.get("/api/health", headers={"host": host}).status_code == 200, host


def test_the_served_hosts_follow_the_settings(tmp_path: Path) -> None:
    base = {"data_dir": tmp_path}
    assert Settings(**base).served_hosts() == {"localhost", "127.0.0.1", "::1"}
    lab = Settings(**base, host="192.168.1.20", public_url="http://lab-pc.local:8000")
    assert {"192.168.1.20", "lab-pc.local"} <= (lab.served_hosts() or set())
    assert Settings(**base, allowed_hosts="a.example, b.example").served_hosts() >= {
        "a.example",
        "b.example",
    }
    assert Settings(**base, allowed_hosts="*").served_hosts() is None


def test_a_state_changing_request_from_another_sites_page_is_refused(client: TestClient) -> None:
    body = {"name": "from elsewhere"}
    for origin in ("https://evil.example", "http://127.0.0.1:9999", "null"):
        r = client.post("/api/taxonomies", json=body, headers={"origin": origin})
        assert r.status_code == 403, origin
        assert "refused" in r.json()["detail"]
    r = client.post("/api/taxonomies", json=body, headers={"sec-fetch-site": "cross-site"})
    assert r.status_code == 403
    names = [t["name"] for t in client.get("/api/taxonomies").json()]
    assert "from elsewhere" not in names
    # the server's own pages, and clients that are not pages (no Origin), are answered
    assert (
        client.post(
            "/api/taxonomies", json=body, headers={"origin": "http://testserver"}
        ).status_code
        == 201
    )
    assert client.post("/api/taxonomies", json={"name": "script"}).status_code == 201
    # reading from another page is harmless without CORS: the browser hides the answer
    assert (
        client.get("/api/taxonomies", headers={"origin": "https://evil.example"}).status_code == 200
    )


def test_cors_is_off_unless_configured(tmp_path: Path) -> None:
    evil = {"origin": "https://evil.example"}
    with running_client(tmp_path / "off") as client:
        r = client.get("/api/health", headers=evil)
        assert "access-control-allow-origin" not in r.headers
        pre = client.options(
            "/api/taxonomies",
            headers={**evil, "access-control-request-method": "POST"},
        )
        assert "access-control-allow-origin" not in pre.headers
    friend = "https://tools.example"
    with running_client(tmp_path / "on", cors_origins=friend) as client:
        r = client.get("/api/health", headers={"origin": friend})
        assert r.headers["access-control-allow-origin"] == friend
        assert (
            client.post(
                "/api/taxonomies", json={"name": "x"}, headers={"origin": friend}
            ).status_code
            == 201
        )
        r = client.get("/api/health", headers=evil)
        assert "access-control-allow-origin" not in r.headers


def test_a_websocket_from_another_sites_page_is_refused(client: TestClient) -> None:
    sid = client.post("/api/sessions", json={"mode": "hil-rand", "steps": 40}).json()["id"]
    for origin in ("https://evil.example", "http://localhost:1234"):
        with (
            pytest.raises(WebSocketDenialResponse) as info,
            client.websocket_connect(f"/api/sessions/{sid}/events", headers={"origin": origin}),
        ):
            pass
        assert info.value.status_code == 403
    with client.websocket_connect(
        f"/api/sessions/{sid}/events", headers={"origin": "http://testserver"}
    ) as ws:
        assert ws.receive_json()["type"] == "hello"


def test_a_body_over_the_limit_is_refused(client: TestClient) -> None:
    big = {"name": "x" * 100, "labels": ["y" * 70] * 80}  # about 6 KB > 4096
    r = client.post("/api/taxonomies", json=big)
    assert r.status_code == 413 and "4096 bytes" in r.json()["detail"]

    def chunks() -> Iterator[bytes]:  # no Content-Length: counted as it streams in
        yield b'{"name": "'
        for _ in range(10):
            yield b"z" * 500
        yield b'"}'

    r = client.post(
        "/api/taxonomies", content=chunks(), headers={"content-type": "application/json"}
    )
    assert r.status_code == 413
    assert client.post("/api/taxonomies", json={"name": "small"}).status_code == 201


@pytest.mark.parametrize(
    "path",
    [
        "/api/renders/..%2F..%2Fswarmatlas.db.gif",
        "/api/renders/../swarmatlas.db",
        "/api/renders/%2e%2e/%2e%2e/etc/passwd",
        "/..%2Fswarmatlas.db",
        "/..%2F..%2Fdata%2Fswarmatlas.db",
        "/%2e%2e/%2e%2e/etc/passwd",
        "/static/../../../etc/passwd",
        "/api/renders/" + "0" * 31 + "/.gif",
    ],
)
def test_no_route_serves_a_file_outside_its_folders(client: TestClient, path: str) -> None:
    assert client.get("/app.js").text == "console.log(1)"  # the folder's own files are served
    r = client.get(path)
    assert b"SQLite format" not in r.content and b"root:" not in r.content
    assert r.status_code in {200, 404, 405, 422}
    if r.status_code == 200:  # the app's index page (client-side routing), nothing else
        assert r.text == "<!doctype html><title>app</title>"

"""App factory, health, OpenAPI, frontend fallback."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from tests.api.support import running_client


def test_health_reports_ok_and_worker_count(client: TestClient) -> None:
    body = client.get("/api/health").json()
    assert body["status"] == "ok"
    assert body["workers"] == 0


def test_openapi_has_stable_operation_ids(client: TestClient) -> None:
    spec = client.get("/openapi.json").json()
    ops = {op["operationId"] for path in spec["paths"].values() for op in path.values()}
    for expected in (
        "read_health",
        "create_session",
        "advance_session",
        "next_session",
        "export_taxonomy",
        "import_taxonomy",
        "read_render",
        "create_simulation",
        "list_gallery",
        "export_session_events",
    ):
        assert expected in ops
    assert all(p.startswith("/api/") for p in spec["paths"])
    assert client.get("/docs").status_code == 200


def test_frontend_missing_serves_build_instructions(client: TestClient) -> None:
    r = client.get("/")
    assert r.status_code == 200
    assert "npm run build" in r.text
    assert client.get("/api/nope").status_code == 404


def test_frontend_spa_fallback_serves_index(tmp_path: Path) -> None:
    static = tmp_path / "static"
    (static / "assets").mkdir(parents=True)
    (static / "index.html").write_text("<html>app</html>")
    (static / "assets" / "main.js").write_text("console.log(1)")
    with running_client(tmp_path / "data", static_dir=static) as c:
        assert c.get("/").text == "<html>app</html>"
        assert c.get("/sessions/3").text == "<html>app</html>"
        assert c.get("/assets/main.js").text == "console.log(1)"
        assert c.get("/../../etc/passwd").text == "<html>app</html>"


def test_default_taxonomy_is_seeded_with_paper_labels(client: TestClient) -> None:
    taxes = client.get("/api/taxonomies").json()
    assert len(taxes) == 1
    labels = taxes[0]["labels"]
    assert len(labels) == 24
    assert labels[-1] == "Random"
    assert "Nested Cycles" in labels and "Wall-Following" in labels

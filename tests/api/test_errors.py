"""Every malformed request is a 4xx whose detail names the field and what is allowed."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from tests.api.support import GOOD_GENOME


def _detail(client: TestClient, method: str, url: str, **kw: object) -> tuple[int, str]:
    r = client.request(method, url, **kw)  # type: ignore[arg-type]
    body = r.json()
    assert isinstance(body["detail"], str)
    return r.status_code, body["detail"]


@pytest.mark.parametrize(
    ("genome", "words"),
    [
        (GOOD_GENOME[:8], ["genome", "9"]),
        (GOOD_GENOME + [0.1], ["genome", "9"]),
        ([*GOOD_GENOME[:3], 1.5, *GOOD_GENOME[4:]], ["vA_r1", "[-1, 1]"]),
        ([*GOOD_GENOME[:8], 1.2], ["eta", "(0, 1)"]),
        ([*GOOD_GENOME[:8], 0.0], ["eta", "(0, 1)"]),
    ],
)
def test_bad_genomes_name_the_gene(
    client: TestClient, genome: list[float], words: list[str]
) -> None:
    status, detail = _detail(
        client, "POST", "/api/simulations", json={"genome": genome, "seed": 1, "steps": 10}
    )
    assert status == 422
    for w in words:
        assert w in detail


def test_nan_gene_is_refused(client: TestClient) -> None:
    raw = '{"genome": [NaN, 0, 0, 0, 0, 0, 0, 0, 0.5], "seed": 1, "steps": 10}'
    status, detail = _detail(
        client,
        "POST",
        "/api/simulations",
        content=raw,
        headers={"content-type": "application/json"},
    )
    assert status == 422
    assert "finite" in detail and "vA_l0" in detail


@pytest.mark.parametrize(
    ("body", "words"),
    [
        ({"mode": "telepathy"}, ["mode", "hil-ns", "swarm-chemistry"]),
        ({}, ["mode", "required"]),
        ({"mode": "hil-ns", "representation": "vibes"}, ["representation", "handcrafted"]),
        ({"mode": "automated", "clustering": "astrology"}, ["clustering", "kmedoids"]),
        ({"mode": "hil-ns", "population": 1}, ["population", "2"]),
        ({"mode": "hil-ns", "population": 5000}, ["population", "1000"]),
        ({"mode": "hil-ns", "generations": 0}, ["generations", "1"]),
        ({"mode": "hil-ns", "generations": 501}, ["generations", "500"]),
        ({"mode": "swarm-chemistry", "steps": 0}, ["steps", "1"]),
        ({"mode": "swarm-chemistry", "steps": 10**6}, ["steps", "20000"]),
        ({"mode": "hil-rand", "n_agents": 1}, ["n_agents", "2"]),
        ({"mode": "hil-rand", "n_agents": 201}, ["n_agents", "200"]),
        ({"mode": "automated", "k": 1}, ["k", "2"]),
        ({"mode": "automated", "samples": 10**7}, ["samples", "100000"]),
        ({"mode": "automated", "samples": 10, "k": 20}, ["k", "samples"]),
        ({"mode": "hil-ns", "seed": -1}, ["seed", "0"]),
        ({"mode": "hil-ns", "popul": 10}, ["popul", "not a known field"]),
    ],
)
def test_bad_session_requests(
    client: TestClient, body: dict[str, object], words: list[str]
) -> None:
    status, detail = _detail(client, "POST", "/api/sessions", json=body)
    assert status == 422, detail
    for w in words:
        assert w in detail


def test_simulation_agents_and_steps_limits(client: TestClient) -> None:
    status, detail = _detail(
        client, "POST", "/api/simulations", json={"genome": GOOD_GENOME, "n_agents": 500}
    )
    assert status == 422 and "n_agents" in detail and "200" in detail
    status, detail = _detail(
        client, "POST", "/api/simulations", json={"genome": GOOD_GENOME, "steps": 30000}
    )
    assert status == 422 and "steps" in detail and "20000" in detail


@pytest.mark.parametrize(
    ("method", "url", "words"),
    [
        ("GET", "/api/sessions/999", ["session 999"]),
        ("POST", "/api/sessions/999/next", ["session 999"]),
        ("GET", "/api/sessions/999/events/export", ["session 999"]),
        ("GET", "/api/taxonomies/999", ["taxonomy 999"]),
        ("GET", "/api/taxonomies/999/export", ["taxonomy 999"]),
        ("PATCH", "/api/discoveries/999", ["discovery 999"]),
        ("DELETE", "/api/discoveries/999", ["discovery 999"]),
        ("GET", "/api/renders/" + "a" * 32 + ".gif", ["render", "a" * 32]),
    ],
)
def test_unknown_ids_are_404_naming_the_id(
    client: TestClient, method: str, url: str, words: list[str]
) -> None:
    kw = {"json": {}} if method == "PATCH" else {}
    status, detail = _detail(client, method, url, **kw)
    assert status == 404, detail
    for w in words:
        assert w in detail


@pytest.mark.parametrize(
    "url",
    [
        "/api/renders/..%2F..%2Fetc%2Fpasswd.gif",
        "/api/renders/ABC.gif",
        "/api/renders/" + "a" * 31 + "g.png",
    ],
)
def test_malformed_render_keys_are_refused_naming_the_key(client: TestClient, url: str) -> None:
    status, detail = _detail(client, "GET", url)
    assert status in (404, 422), detail
    if status == 422:
        assert "key" in detail and "0-9a-f" in detail


@pytest.mark.parametrize(
    "url",
    [
        "/api/sessions/-7621665861706541657227264",
        "/api/sessions/9223372036854775808",
        "/api/sessions/0",
        "/api/taxonomies/99999999999999999999999",
        "/api/discoveries/-1",
        "/api/sessions/18446744073709551616/tree",
    ],
)
def test_ids_outside_sqlite_integers_are_refused_not_a_server_error(
    client: TestClient, url: str
) -> None:
    status, detail = _detail(client, "GET", url)
    assert status in (404, 422), detail  # not a number the route takes (404), or out of range
    if status == 422:
        assert "_id" in detail and ("9007199254740991" in detail or "greater than or" in detail)


def test_bad_export_format(client: TestClient) -> None:
    status, detail = _detail(client, "GET", "/api/taxonomies/1/export?format=xml")
    assert status == 422 and "format" in detail and "json" in detail and "csv" in detail


def test_save_without_genome_or_session_tile(client: TestClient) -> None:
    status, detail = _detail(
        client, "POST", "/api/taxonomies/1/discoveries", json={"label": "Milling"}
    )
    assert status == 422 and "genome" in detail and "seed" in detail


def test_session_with_unknown_taxonomy_is_404(client: TestClient) -> None:
    status, detail = _detail(
        client, "POST", "/api/sessions", json={"mode": "hil-rand", "taxonomy_id": 42}
    )
    assert status == 404 and "taxonomy 42" in detail


@pytest.mark.parametrize(
    ("method", "url", "allow"),
    [
        ("PUT", "/api/discoveries/1", "DELETE, GET, PATCH"),
        ("GET", "/api/simulations", "POST"),
        ("DELETE", "/api/sessions", "GET, POST"),
        ("TRACE", "/api/health", "GET"),
        ("GET", "/api/sessions/1/next", "POST"),
    ],
)
def test_a_method_a_path_lacks_is_405_allowing_every_method_it_has(
    client: TestClient, method: str, url: str, allow: str
) -> None:
    r = client.request(method, url)
    assert r.status_code == 405 and r.headers["allow"] == allow
    assert method in r.json()["detail"] and allow in r.json()["detail"]


def test_an_api_path_no_route_has_is_404(client: TestClient) -> None:
    for method in ("GET", "POST"):
        r = client.request(method, "/api/nothing/here")
        assert r.status_code == 404 and "no route" in r.json()["detail"]


def test_true_and_false_are_not_numbers(client: TestClient) -> None:
    body = {"genome": GOOD_GENOME, "seed": True}
    status, detail = _detail(client, "POST", "/api/simulations", json=body)
    assert status == 422 and "seed" in detail and "number" in detail
    status, detail = _detail(
        client, "POST", "/api/simulations", json={"genome": GOOD_GENOME, "steps": "50"}
    )
    assert status == 422 and "steps" in detail


def test_a_label_name_that_collides_is_a_409(client: TestClient) -> None:
    tid = client.post("/api/taxonomies", json={"name": "t", "labels": ["a", "b"]}).json()["id"]
    r = client.patch(f"/api/taxonomies/{tid}/labels/a", json={"name": "b"})
    assert r.status_code == 409 and "already exists" in r.json()["detail"]

"""Renders (content-addressed, re-rendered on demand), gallery, simulations."""

from __future__ import annotations

import numpy as np
from fastapi.testclient import TestClient

from swarmatlas.sim.simulate import simulate
from tests.api.support import GOOD_GENOME
from tests.support import wait_for


def test_simulation_returns_the_simulators_vectors(client: TestClient) -> None:
    r = client.post("/api/simulations", json={"genome": GOOD_GENOME, "seed": 5, "steps": 150})
    assert r.status_code == 200
    body = r.json()
    ref = simulate(GOOD_GENOME, 5, steps=150)
    np.testing.assert_array_equal(body["aware"], ref.aware)
    np.testing.assert_array_equal(body["agnostic"], ref.agnostic)
    assert body["counts"] == [12, 12]


def test_same_run_same_key_and_gif_bytes(client: TestClient) -> None:
    a = client.post("/api/simulations", json={"genome": GOOD_GENOME, "seed": 5, "steps": 50})
    b = client.post("/api/simulations", json={"genome": GOOD_GENOME, "seed": 5, "steps": 50})
    c = client.post("/api/simulations", json={"genome": GOOD_GENOME, "seed": 6, "steps": 50})
    assert a.json()["key"] == b.json()["key"] != c.json()["key"]
    gif = client.get(a.json()["gif_url"])
    assert gif.status_code == 200 and gif.content[:6] in (b"GIF89a", b"GIF87a")
    png = client.get(a.json()["png_url"])
    assert png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"


def test_missing_render_file_is_rendered_again(client: TestClient) -> None:
    body = client.post(
        "/api/simulations", json={"genome": GOOD_GENOME, "seed": 2, "steps": 40}
    ).json()
    first = client.get(body["gif_url"]).content
    renders = client.app.state.swarmatlas.services.renders  # type: ignore[attr-defined]
    path = renders.path(body["key"], "gif")
    wait_for(path.is_file)
    path.unlink()
    again = client.get(body["gif_url"])
    assert again.status_code == 200
    assert again.content == first
    assert path.is_file()


def test_gallery_lists_the_23_behaviours_with_render_urls(client: TestClient) -> None:
    items = client.get("/api/gallery").json()
    assert len(items) == 23
    assert items[0]["name"] == "Nested Cycles"
    assert len({i["key"] for i in items}) == 23
    assert all(i["gif_url"].endswith(".gif") for i in items)

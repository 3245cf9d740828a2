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


def test_gallery_of_a_model_lists_its_behaviours_and_serves_their_gifs(client: TestClient) -> None:
    body = client.get("/api/gallery", params={"model": "three-types"}).json()
    assert body["model"]["name"] == "three-types" and body["model"]["n_types"] == 3
    assert body["note"] is None and body["models"] == ["paper", "three-types", "two-sensor"]
    assert [e["slug"] for e in body["entries"]][:2] == ["enclosure", "sorted-train"]
    entry = body["entries"][0]
    assert len(entry["genome"]) == 14 and entry["other_seeds"]
    gif = client.get(entry["gif_url"])
    assert gif.status_code == 200 and gif.headers["content-type"] == "image/gif"
    assert gif.content[:6] in (b"GIF89a", b"GIF87a")
    assert client.get("/api/gallery/three-types/flocks.gif").status_code == 404
    paper = client.get("/api/gallery", params={"model": "paper"}).json()
    assert len(paper["entries"]) == 23 and paper["model"]["name"] == "paper"
    assert paper["entries"][0]["gif_url"] == client.get("/api/gallery").json()[0]["gif_url"]


def test_gallery_of_a_model_without_one_says_so_and_an_unknown_model_is_422(
    client: TestClient,
) -> None:
    body = client.get("/api/gallery", params={"model": "four-types"}).json()
    assert body["entries"] == [] and "no behaviours" in body["note"]
    bad = client.get("/api/gallery", params={"model": "five-types"})
    assert bad.status_code == 422 and bad.json()["field"] == "model"
    assert "three-types" in bad.json()["detail"]

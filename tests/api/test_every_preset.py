"""Every preset runs through the API: listed by ``GET /api/models`` with its layout, simulated by
``POST /api/simulations`` (features 5 (M + 1), counts adding up to its N, a GIF that loads), and
a HIL-Rand session under it shows tiles of its genome length."""

from __future__ import annotations

import io

import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image

from swarmatlas.capability import PRESETS, get_model
from tests.api.support import session_ready
from tests.support import wait_for


def test_the_model_list_is_the_presets_with_their_layouts(client: TestClient) -> None:
    body = client.get("/api/models").json()
    assert body["default"] == "paper"
    listed = {m["name"]: m for m in body["models"]}
    assert list(listed) == list(PRESETS)
    for name, model in PRESETS.items():
        assert listed[name]["genome_length"] == model.genome_length
        assert listed[name]["gene_names"] == list(model.gene_names)
        assert len(listed[name]["type_colours"]) == model.n_types


@pytest.mark.parametrize("name", list(PRESETS))
def test_each_preset_simulates_and_renders(client: TestClient, name: str) -> None:
    model = get_model(name)
    genome = model.random_genomes(np.random.default_rng(4), 1)[0].tolist()
    body = {"model": name, "genome": genome, "seed": 2, "steps": 80}
    if model.is_paper:
        body.pop("model")
    r = client.post("/api/simulations", json=body)
    assert r.status_code == 200, r.text
    run = r.json()
    assert len(run["features"]) == 5 * (model.n_types + 1)
    assert sum(run["counts"]) == model.n_agents and len(run["counts"]) == model.n_types
    gif = client.get(run["gif_url"])
    assert gif.status_code == 200 and Image.open(io.BytesIO(gif.content)).format == "GIF"


@pytest.mark.parametrize("name", ["homogeneous", "four-types", "two-sensor", "fov-noisy"])
def test_a_hil_rand_session_runs_under_the_preset(client: TestClient, name: str) -> None:
    made = client.post(
        "/api/sessions", json={"mode": "hil-rand", "model": name, "seed": 1, "steps": 60}
    )
    assert made.status_code == 201, made.text
    state = wait_for(session_ready(client, made.json()["id"]), timeout=240)
    assert state["model"]["name"] == name
    tiles = state["current"]["tiles"]
    assert tiles and all(len(t["genome"]) == get_model(name).genome_length for t in tiles)

"""Every mode runs under a capability model other than the paper's: its tiles are the model's
genomes (drawn from the model's domain, as the search layer draws them) and its renders are
keyed with the model."""

from __future__ import annotations

from typing import Any

import pytest
from fastapi.testclient import TestClient

from swarmatlas.capability import get_model
from swarmatlas.search.random_archive import hil_rand_sequence
from tests.api.support import session_ready
from tests.support import wait_for


def _start(client: TestClient, body: dict[str, Any]) -> dict[str, Any]:
    r = client.post("/api/sessions", json=body)
    assert r.status_code == 201, r.text
    state = wait_for(session_ready(client, r.json()["id"]), timeout=240)
    assert state["status"] != "failed", state["error"]
    return dict(state)


def test_hil_rand_pages_are_the_models_samples(client: TestClient) -> None:
    model = get_model("two-sensor")
    state = _start(client, {"mode": "hil-rand", "model": "two-sensor", "seed": 4, "steps": 60})
    genomes, seeds = hil_rand_sequence(4, 150, model=model)
    shown = [(t["genome"], t["seed"]) for t in state["current"]["tiles"]]
    assert shown == [(g.tolist(), int(s)) for g, s in zip(genomes[:8], seeds[:8], strict=True)]
    assert state["model"]["name"] == "two-sensor" and state["model"]["n_sensors"] == 2


@pytest.mark.parametrize(
    "body",
    [
        {"mode": "swarm-chemistry", "model": "four-types", "steps": 60},
        {
            "mode": "automated",
            "model": "three-types",
            "source": "random",
            "samples": 40,
            "k": 4,
            "steps": 60,
            "clustering": "hierarchical",
            "representation": "handcrafted-aware",
        },
        {
            "mode": "guided",
            "model": "three-types",
            "pool_size": 200,
            "block": 100,
            "rounds": 2,
            "steps": 60,
            "representation": "handcrafted-aware",  # its default, ssl-aware, reads 2 types
        },
    ],
    ids=["chemistry", "automated", "guided"],
)
def test_a_mode_shows_genomes_of_its_model(client: TestClient, body: dict[str, Any]) -> None:
    model = get_model(body["model"])
    state = _start(client, {"seed": 3, **body})
    tiles = state["current"]["tiles"]
    assert tiles and state["model"]["name"] == model.name
    for tile in tiles:
        model.validate_genome(tile["genome"])  # a genome of the model (raises otherwise)
        assert len(tile["genome"]) == model.genome_length
    saved = client.post(
        f"/api/taxonomies/{state['taxonomy_id']}/discoveries",
        json={"session_id": state["id"], "generation": state["generation"], "tile": 0},
    )
    assert saved.status_code == 201, saved.text
    assert saved.json()["model"]["name"] == model.name
    assert saved.json()["gif_url"] == tiles[0]["gif_url"]

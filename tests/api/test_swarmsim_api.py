"""Open in swarmsim over HTTP: a saved discovery's world file, any genome's, and bad input."""

from __future__ import annotations

import json

from fastapi.testclient import TestClient

from swarmatlas.sim.simulate import initial_poses
from swarmatlas.swarmsim_export import dump_world, world_config
from tests.api.support import GOOD_GENOME


def _discovery(client: TestClient) -> dict:
    tax = client.post("/api/taxonomies", json={"name": "t", "labels": ["x"]}).json()
    r = client.post(
        f"/api/taxonomies/{tax['id']}/discoveries",
        json={"genome": GOOD_GENOME, "seed": 4, "n_agents": 18, "steps": 300, "label": "x"},
    )
    assert r.status_code == 201, r.text
    return r.json()


def test_a_saved_discovery_downloads_as_its_swarmsim_world(client: TestClient) -> None:
    d = _discovery(client)
    r = client.get(f"/api/discoveries/{d['id']}/swarmsim")
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("application/yaml")
    name = f"discovery-{d['id']}-seed4-swarmsim.yaml"
    assert r.headers["content-disposition"] == f'attachment; filename="{name}"'
    assert r.text == dump_world(world_config(GOOD_GENOME, 4, n_agents=18, steps=300))
    j = client.get(f"/api/discoveries/{d['id']}/swarmsim", params={"format": "json"})
    world = json.loads(j.text)
    assert world["stop_at"] == 299 and len(world["agents"]) == 18
    x, _, _ = initial_poses(4, 18)
    assert [a["position"][0] for a in world["agents"]] == list(x)


def test_any_genome_downloads_as_a_swarmsim_world_and_nothing_is_saved(
    client: TestClient,
) -> None:
    r = client.post(
        "/api/swarmsim/worlds", json={"genome": GOOD_GENOME, "seed": 2, "format": "json"}
    )
    assert r.status_code == 200, r.text
    assert json.loads(r.text) == world_config(GOOD_GENOME, 2, n_agents=24, steps=1200)
    assert client.get("/api/taxonomies").json()[0]["discovery_count"] == 0


def test_bad_requests_are_422_naming_the_field(client: TestClient) -> None:
    d = _discovery(client)
    r = client.get(f"/api/discoveries/{d['id']}/swarmsim", params={"format": "xml"})
    assert r.status_code == 422 and r.json()["field"] == "format", r.text
    cases = [
        ({"genome": GOOD_GENOME[:8]}, "genome"),
        ({"genome": [*GOOD_GENOME[:8], 1.5]}, "genome"),
        ({"genome": GOOD_GENOME, "seed": -1}, "seed"),
        ({"genome": GOOD_GENOME, "n_agents": 1}, "n_agents"),
        ({"genome": GOOD_GENOME, "steps": 0}, "steps"),
        ({"genome": GOOD_GENOME, "format": "xml"}, "format"),
        ({"genome": GOOD_GENOME, "agents": 24}, "agents"),
    ]
    for body, field in cases:
        r = client.post("/api/swarmsim/worlds", json=body)
        assert r.status_code == 422, (body, r.text)
        assert r.json()["field"] == field, (body, r.json())
    assert client.get("/api/discoveries/999/swarmsim").status_code == 404
    assert client.get(f"/api/discoveries/{d['id']}").status_code == 200  # nothing lost

"""Taxonomies, labels, discoveries, export (JSON, CSV) and import round trip."""

from __future__ import annotations

import csv
import io

from fastapi.testclient import TestClient

from swarmatlas.genome import GENE_NAMES
from tests.api.support import GOOD_GENOME


def _save(client: TestClient, tax: int, label: str, seed: int = 1, **kw: object) -> dict:
    r = client.post(
        f"/api/taxonomies/{tax}/discoveries",
        json={"genome": GOOD_GENOME, "seed": seed, "steps": 100, "label": label, **kw},
    )
    assert r.status_code == 201, r.text
    return r.json()


def test_create_with_own_labels_keeps_order(client: TestClient) -> None:
    r = client.post("/api/taxonomies", json={"name": "mine", "labels": ["b", "a", "b"]})
    assert r.status_code == 201
    assert r.json()["labels"] == ["b", "a"]


def test_rename_and_merge_labels_update_discoveries(client: TestClient) -> None:
    tax = client.post("/api/taxonomies", json={"name": "t", "labels": ["x", "y", "z"]}).json()
    tid = tax["id"]
    d1 = _save(client, tid, "x")
    d2 = _save(client, tid, "y", seed=2)
    r = client.patch(f"/api/taxonomies/{tid}/labels/x", json={"name": "X"})
    assert r.json()["labels"] == ["X", "y", "z"]
    assert client.get(f"/api/discoveries/{d1['id']}").json()["label"] == "X"
    r = client.post(
        f"/api/taxonomies/{tid}/labels/merge", json={"sources": ["X", "y"], "into": "xy"}
    )
    assert r.json()["labels"] == ["xy", "z"]
    assert client.get(f"/api/discoveries/{d2['id']}").json()["label"] == "xy"
    r = client.patch(f"/api/taxonomies/{tid}/labels/nope", json={"name": "q"})
    assert r.status_code == 404 and "nope" in r.json()["detail"]
    r = client.delete(f"/api/taxonomies/{tid}/labels/xy")
    assert r.status_code == 409 and "merge" in r.json()["detail"]
    r = client.post(f"/api/taxonomies/{tid}/labels/merge", json={"sources": ["nah"], "into": "z"})
    assert r.status_code == 409 and "nah" in r.json()["detail"]  # the body names what it lacks
    assert client.delete(f"/api/taxonomies/{tid}/labels/z").json()["labels"] == ["xy"]
    assert client.post(f"/api/taxonomies/{tid}/labels", json={"label": "w"}).json()["labels"] == [
        "xy",
        "w",
    ]


def test_saving_a_new_label_adds_it_to_the_taxonomy(client: TestClient) -> None:
    _save(client, 1, "Brand New Behaviour")
    assert client.get("/api/taxonomies/1").json()["labels"][-1] == "Brand New Behaviour"


def test_patch_and_delete_discovery(client: TestClient) -> None:
    d = _save(client, 1, "Milling", note="first")
    r = client.patch(f"/api/discoveries/{d['id']}", json={"label": "Dispersal", "note": "n"})
    assert r.json()["label"] == "Dispersal" and r.json()["note"] == "n"
    assert client.delete(f"/api/discoveries/{d['id']}").status_code == 204
    assert client.get(f"/api/discoveries/{d['id']}").status_code == 404
    assert client.get("/api/taxonomies/1").json()["discovery_count"] == 0


def test_export_json_and_csv_carry_every_field(client: TestClient) -> None:
    _save(client, 1, "Milling", seed=7)
    _save(client, 1, "Spiral", seed=8)
    data = client.get("/api/taxonomies/1/export?format=json").json()
    assert [d["label"] for d in data["discoveries"]] == ["Milling", "Spiral"]
    first = data["discoveries"][0]
    assert first["genome"] == GOOD_GENOME and first["seed"] == 7
    assert (first["n_agents"], first["n_a"], first["n_b"], first["steps"]) == (24, 12, 12, 100)
    r = client.get("/api/taxonomies/1/export?format=csv")
    assert r.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 2
    assert [float(rows[0][g]) for g in GENE_NAMES] == GOOD_GENOME
    assert rows[1]["label"] == "Spiral" and rows[1]["seed"] == "8"


def test_import_round_trips_the_json_export(client: TestClient) -> None:
    _save(client, 1, "Milling", seed=7, note="a note")
    _save(client, 1, "", seed=9)
    exported = client.get("/api/taxonomies/1/export?format=json").json()
    r = client.post("/api/taxonomies/import", json={**exported, "name": "copy"})
    assert r.status_code == 201, r.text
    new_id = r.json()["id"]
    again = client.get(f"/api/taxonomies/{new_id}/export?format=json").json()

    def strip(doc: dict) -> tuple:
        return (
            doc["taxonomy"]["labels"],
            [
                {k: v for k, v in d.items() if k not in ("id", "lineage")}
                for d in doc["discoveries"]
            ],
        )

    assert strip(again) == strip(exported)
    assert again["taxonomy"]["name"] == "copy"
    # each discovery now says where it came from (test_sharing.py checks the lineage itself)
    assert [d["lineage"][0]["original_id"] for d in again["discoveries"]] == [
        d["id"] for d in exported["discoveries"]
    ]


def test_import_refuses_bad_payloads_before_writing(client: TestClient) -> None:
    exported = client.get("/api/taxonomies/1/export?format=json").json()
    exported["discoveries"] = [{"genome": [0.0] * 8, "seed": 1, "n_agents": 24, "steps": 10}]
    r = client.post("/api/taxonomies/import", json=exported)
    assert r.status_code == 422 and "discoveries[0].genome" in r.json()["detail"]
    r = client.post("/api/taxonomies/import", json={**exported, "format": "other"})
    assert r.status_code == 422 and "format" in r.json()["detail"]
    assert len(client.get("/api/taxonomies").json()) == 1

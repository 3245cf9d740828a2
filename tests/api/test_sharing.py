"""Sharing through the API: imports keep their lineage, newer formats are refused naming both
versions, a failed import leaves nothing behind, one discovery's file, the report zip."""

from __future__ import annotations

import io
import json
import zipfile
from typing import Any

from fastapi.testclient import TestClient

from swarmatlas.config import LIMITS
from swarmatlas.share.sources import render_gif_bytes
from swarmatlas.store.exchange import EXPORT_VERSION
from tests.api.support import GOOD_GENOME

#: the test server's picture settings (tests/api/support.py)
PICTURE = {"size": 64, "frame_every": 20}


def _save(client: TestClient, label: str, seed: int, tax: int = 1) -> dict[str, Any]:
    body = {"genome": GOOD_GENOME, "seed": seed, "n_agents": 24, "steps": 100, "label": label}
    r = client.post(f"/api/taxonomies/{tax}/discoveries", json=body)
    assert r.status_code == 201, r.text
    return r.json()


def _counts(client: TestClient) -> list[tuple[int, int]]:
    return [(t["id"], t["discovery_count"]) for t in client.get("/api/taxonomies").json()]


def test_an_import_records_where_the_taxonomy_and_each_discovery_came_from(
    client: TestClient,
) -> None:
    first = _save(client, "Milling", 7)
    second = _save(client, "Spiral", 8)
    exported = client.get("/api/taxonomies/1/export").json()
    assert exported["version"] == EXPORT_VERSION
    prov = exported["provenance"]
    assert (prov["taxonomy_id"], prov["taxonomy_name"], prov["app"]) == (
        1,
        "Paper behaviours",
        "swarmatlas",
    )
    assert prov["host"] and prov["app_version"] and prov["exported_at"]
    r = client.post("/api/taxonomies/import", json={**exported, "file": "shared.json"})
    assert r.status_code == 201, r.text
    new = r.json()
    (step,) = new["lineage"]
    assert step["source"] == prov and step["format_version"] == EXPORT_VERSION
    assert step["file"] == "shared.json" and step["original_id"] is None
    detail = client.get(f"/api/taxonomies/{new['id']}").json()
    assert [d["lineage"][0]["original_id"] for d in detail["discoveries"]] == [
        first["id"],
        second["id"],
    ]
    one = client.get(f"/api/discoveries/{detail['discoveries'][0]['id']}").json()
    assert one["lineage"][0]["source"]["taxonomy_name"] == "Paper behaviours"
    # the originals were made here: no lineage
    assert client.get(f"/api/discoveries/{first['id']}").json()["lineage"] == []
    # shared again: both hops are kept, the newest first
    again = client.get(f"/api/taxonomies/{new['id']}/export").json()
    r = client.post("/api/taxonomies/import", json=again)
    hops = client.get(f"/api/taxonomies/{r.json()['id']}").json()["discoveries"][0]["lineage"]
    assert [h["source"]["taxonomy_id"] for h in hops] == [new["id"], 1]
    assert [h["original_id"] for h in hops] == [detail["discoveries"][0]["id"], first["id"]]


def test_an_old_export_without_a_version_still_imports(client: TestClient) -> None:
    old = {
        "format": "swarmatlas-taxonomy",
        "taxonomy": {"id": 4, "name": "Old lab", "labels": ["Snake"]},
        "discoveries": [
            {"id": 11, "label": "Snake", "genome": GOOD_GENOME, "seed": 2, "n_agents": 24,
             "steps": 100, "n_a": 12, "n_b": 12, "created_at": "2026-01-02T03:04:05+00:00"}
        ],
    }  # fmt: skip
    for version in (None, 1):
        body = old if version is None else {**old, "version": version}
        r = client.post("/api/taxonomies/import", json=body)
        assert r.status_code == 201, r.text
        (step,) = r.json()["lineage"]
        assert step["format_version"] == 1
        assert step["source"]["taxonomy_id"] == 4 and step["source"]["taxonomy_name"] == "Old lab"
        disc = client.get(f"/api/taxonomies/{r.json()['id']}").json()["discoveries"][0]
        assert disc["lineage"][0]["original_id"] == 11 and disc["seed"] == 2


def test_a_file_of_a_newer_format_is_refused_naming_both_versions(client: TestClient) -> None:
    _save(client, "Milling", 7)
    exported = client.get("/api/taxonomies/1/export").json()
    newer = EXPORT_VERSION + 1
    # a newer file may change any field: the version is what is reported
    future = {**exported, "version": newer, "discoveries": "elsewhere", "shiny": True}
    r = client.post("/api/taxonomies/import", json=future)
    assert r.status_code == 422
    detail = r.json()["detail"]
    assert f"version {newer}" in detail and f"reads 1 to {EXPORT_VERSION}" in detail, detail
    assert r.json()["field"] == "version"
    disc_file = client.get("/api/discoveries/1/export").json()
    r = client.post("/api/taxonomies/1/import", json={**disc_file, "version": newer})
    assert r.status_code == 422 and f"version {newer}" in r.json()["detail"]
    assert _counts(client) == [(1, 1)]


def test_a_failed_import_leaves_nothing_behind(client: TestClient) -> None:
    _save(client, "Milling", 7)
    exported = client.get("/api/taxonomies/1/export").json()
    # the file fills the label set; its second discovery brings a label beyond the limit
    labels = [f"L{i}" for i in range(LIMITS.labels_per_taxonomy - 1)]
    rec = exported["discoveries"][0]
    full = {
        **exported,
        "taxonomy": {**exported["taxonomy"], "labels": labels},
        "discoveries": [{**rec, "label": "one more"}, {**rec, "label": "too many"}],
    }
    r = client.post("/api/taxonomies/import", json=full)
    assert r.status_code == 409, r.text
    assert _counts(client) == [(1, 1)]
    # into an existing taxonomy: its labels and discoveries stay as they were
    tax = client.post("/api/taxonomies", json={"name": "Full", "labels": labels + ["x"]}).json()
    disc_file = client.get("/api/discoveries/1/export").json()
    r = client.post(f"/api/taxonomies/{tax['id']}/import", json=disc_file)
    assert r.status_code == 409, r.text
    after = client.get(f"/api/taxonomies/{tax['id']}").json()
    assert after["labels"] == labels + ["x"] and after["discoveries"] == []


def test_one_discovery_file_imports_into_an_existing_taxonomy(client: TestClient) -> None:
    saved = _save(client, "Milling", 7)
    r = client.get(f"/api/discoveries/{saved['id']}/export")
    assert "attachment" in r.headers["content-disposition"]
    disc_file = r.json()
    assert disc_file["format"] == "swarmatlas-discovery" and disc_file["discovery"]["seed"] == 7
    other = client.post("/api/taxonomies", json={"name": "Mine", "labels": ["Spiral"]}).json()
    r = client.post(f"/api/taxonomies/{other['id']}/import", json=disc_file)
    assert r.status_code == 201, r.text
    got = r.json()
    assert got["taxonomy_id"] == other["id"] and got["genome"] == GOOD_GENOME
    assert got["lineage"][0]["original_id"] == saved["id"]
    assert got["lineage"][0]["source"]["taxonomy_id"] == 1
    assert client.get(f"/api/taxonomies/{other['id']}").json()["labels"] == ["Spiral", "Milling"]
    r = client.post(f"/api/taxonomies/{other['id']}/import", json={**disc_file, "format": "x"})
    assert r.status_code == 422 and "format" in r.json()["detail"]
    assert client.post("/api/taxonomies/99/import", json=disc_file).status_code == 404


def test_the_report_is_a_zip_of_the_static_folder(client: TestClient) -> None:
    a = _save(client, "Milling", 7)
    b = _save(client, "", 9)
    base = "https://atlas.example.org"
    r = client.get("/api/taxonomies/1/report", params={"link_base": base})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "application/zip"
    zf = zipfile.ZipFile(io.BytesIO(r.content))
    names = set(zf.namelist())
    root = "Paper-behaviours-report"
    for d in (a, b):
        assert f"{root}/gifs/discovery-{d['id']}.gif" in names
        gif = zf.read(f"{root}/gifs/discovery-{d['id']}.gif")
        # the server's render (its cache), the very picture `swarmatlas report` renders
        assert gif == render_gif_bytes(GOOD_GENOME, d["seed"], 24, 100, PICTURE)
        run = json.loads(zf.read(f"{root}/genomes/discovery-{d['id']}.json"))
        assert run["genome"] == GOOD_GENOME and run["seed"] == d["seed"]
        assert run["link"].startswith(f"{base}/playground?model=paper&genome=")
    page = zf.read(f"{root}/index.html").decode()
    assert "Milling" in page and f"{base}/playground?model=paper" in page
    assert json.loads(zf.read(f"{root}/taxonomy.json"))["taxonomy"]["name"] == "Paper behaviours"
    r = client.get("/api/taxonomies/1/report", params={"link_base": "ftp://x"})
    assert r.status_code == 422 and "link_base" in r.json()["detail"]
    assert client.get("/api/taxonomies/77/report").status_code == 404


def test_a_files_provenance_and_lineage_are_checked_like_every_field(client: TestClient) -> None:
    _save(client, "Milling", 7)
    exported = client.get("/api/taxonomies/1/export").json()
    step = {"imported_at": "2026-01-01T00:00:00Z", "format_version": 2, "source": {}}
    rec = exported["discoveries"][0]
    cases = {
        "discoveries[0].lineage[0].original_id": [{**step, "original_id": "5"}],
        "discoveries[0].lineage[0].imported_at": [{**step, "imported_at": 1700000000}],
        "discoveries[0].lineage[0].format_version": [{**step, "format_version": 0}],
    }
    for field, steps in cases.items():
        body = {**exported, "discoveries": [{**rec, "lineage": steps}]}
        r = client.post("/api/taxonomies/import", json=body)
        assert r.status_code == 422 and r.json()["field"] == field, r.text
    bad_host = {**exported, "provenance": {**exported["provenance"], "host": "\ud800"}}
    headers = {"Content-Type": "application/json"}  # json.dumps writes the lone surrogate as \ud800
    r = client.post("/api/taxonomies/import", content=json.dumps(bad_host), headers=headers)
    assert r.status_code == 422 and r.json()["field"] == "provenance.host", r.text
    assert _counts(client) == [(1, 1)]


def test_a_time_without_a_zone_is_read_as_utc_and_a_bad_time_is_a_422(client: TestClient) -> None:
    def body(created_at: object) -> dict[str, Any]:
        return {
            "format": "swarmatlas-taxonomy",
            "taxonomy": {"name": "Zoneless", "labels": ["Snake"]},
            "discoveries": [
                {"label": "Snake", "genome": GOOD_GENOME, "seed": 2, "n_agents": 24,
                 "steps": 100, "created_at": created_at}
            ],
        }  # fmt: skip

    before = _counts(client)
    r = client.post("/api/taxonomies/import", json=body("2026-12-01T10:00:00"))
    assert r.status_code == 201, r.text
    disc = client.get(f"/api/taxonomies/{r.json()['id']}").json()["discoveries"][0]
    assert disc["created_at"].startswith("2026-12-01T10:00:00") and disc["created_at"].endswith(
        ("Z", "+00:00")
    )
    after = _counts(client)
    r = client.post("/api/taxonomies/import", json=body("yesterday"))
    assert r.status_code == 422 and "created_at" in r.json()["detail"], r.text
    assert _counts(client) == after and len(after) == len(before) + 1

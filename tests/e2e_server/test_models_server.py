"""Capability models through a real server (``swarmatlas serve``: a real SQLite file, real worker
processes, real GIFs): a three-types HIL-NS session runs, its tile is saved, exported (the export
names the model) and imported again; it survives a restart under its model; bad models, genomes,
N and representations are 422s naming the field; a data folder made before models opens as the
paper's, and a paper session gives the very records it gave then.
"""

from __future__ import annotations

import io
import json
import shutil
import sqlite3
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from PIL import Image

from tests.e2e_server.support import Server
from tests.support import wait_for

pytestmark = pytest.mark.slow

#: A data folder's database made by the code before capability models (a paper HIL-NS
#: session, seed 7, population 10, 3 generations of 300 steps, and a saved discovery).
PRE_MODELS_DB = Path(__file__).parent / "data" / "pre_models.db"
PRE_MODELS_SESSION = {
    "mode": "hil-ns",
    "seed": 7,
    "population": 10,
    "generations": 3,
    "steps": 300,
}
THREE = {
    "mode": "hil-ns",
    "model": "three-types",
    "seed": 5,
    "population": 8,
    "generations": 3,
    "steps": 200,
}


@pytest.fixture
def servers() -> Iterator[list[Server]]:
    started: list[Server] = []
    yield started
    for s in started:
        s.stop()


def _post(server: Server, path: str, body: Any) -> httpx.Response:
    return httpx.post(server.url + path, json=body, timeout=60)


def _shown(server: Server, sid: int, generation: int = 0) -> dict[str, Any]:
    def ready() -> dict[str, Any] | None:
        body = server.get(f"/api/sessions/{sid}")
        assert body["status"] != "failed", body["error"]
        cur = body["current"]
        return body if cur is not None and cur["index"] == generation else None

    return wait_for(ready, timeout=240, what=f"session {sid} shows generation {generation}")


def _refused(server: Server, path: str, body: Any, field: str) -> str:
    r = _post(server, path, body)
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field, r.json()
    return str(r.json()["detail"])


def test_models_are_listed_with_what_a_form_needs(servers: list[Server], tmp_path: Path) -> None:
    server = Server(tmp_path / "data").start()
    servers.append(server)
    listed = server.get("/api/models")
    assert listed["default"] == "paper"
    by_name = {m["name"]: m for m in listed["models"]}
    assert list(by_name)[0] == "paper" and {"three-types", "two-sensor", "large"} <= set(by_name)
    three = by_name["three-types"]
    assert (three["n_types"], three["genome_length"], len(three["gene_names"])) == (3, 14, 14)
    assert three["type_letters"] == ["A", "B", "C"] and len(three["type_colours"]) == 3
    assert three["definition"]["n_types"] == 3 and three["wheel_range"] == [-1.0, 1.0]
    assert all(sum(split) == 24 for split in three["splits"])
    reps = {r["name"]: r for r in three["representations"]}
    assert reps["handcrafted-aware"]["available"] and not reps["learned-aware"]["available"]
    assert by_name["paper"]["type_colours"] == ["#e22828", "#1eaa46"]
    options = server.get("/api/options")
    assert options["default_model"] == "paper" and "three-types" in options["models"]


def test_bad_model_input_is_a_422_naming_the_field(servers: list[Server], tmp_path: Path) -> None:
    server = Server(tmp_path / "data").start()
    servers.append(server)
    detail = _refused(server, "/api/sessions", {**THREE, "model": "five-types"}, "model")
    assert "three-types" in detail  # the message lists the presets
    definition = server.get("/api/models")["models"][2]["definition"]
    bad_json = {**THREE, "model": {**definition, "n_types": 9}}
    assert "n_types" in _refused(server, "/api/sessions", bad_json, "model")
    _refused(server, "/api/sessions", {**THREE, "n_agents": 30}, "n_agents")
    learned = {**THREE, "representation": "learned-aware"}
    assert "handcrafted-aware" in _refused(server, "/api/sessions", learned, "representation")
    sim = {"model": "three-types", "genome": [0.5] * 9, "seed": 1, "steps": 50}
    assert "14" in _refused(server, "/api/simulations", sim, "genome")
    ratio = {**sim, "genome": [0.5] * 12 + [0.5, 7.0]}
    assert "gene 13" in _refused(server, "/api/simulations", ratio, "genome")
    assert server.get("/api/sessions") == []  # nothing was made of any of them


def test_a_three_types_session_runs_saves_exports_imports_and_restarts(
    servers: list[Server], tmp_path: Path
) -> None:
    data = tmp_path / "data"
    server = Server(data).start()
    servers.append(server)
    made = server.post("/api/sessions", THREE, status=201)
    sid = made["id"]
    assert made["model"]["name"] == "three-types" and made["model"]["n_types"] == 3
    assert made["params"]["model"] == "three-types" and made["params"]["n_agents"] == 24
    state = _shown(server, sid)
    tiles = state["current"]["tiles"]
    assert tiles and all(len(t["genome"]) == 14 for t in tiles)
    gif = server.fetch(tiles[0]["gif_url"])
    assert Image.open(io.BytesIO(gif)).format == "GIF"

    saved = server.post(
        f"/api/taxonomies/{state['taxonomy_id']}/discoveries",
        {"session_id": sid, "generation": 0, "tile": 0, "label": "Triad"},
        status=201,
    )
    assert saved["model"]["name"] == "three-types"
    assert saved["model_definition"]["n_types"] == 3 and saved["genome"] == tiles[0]["genome"]
    assert saved["gif_url"] == tiles[0]["gif_url"]  # one render: the tile's, under its model

    export = server.get(f"/api/taxonomies/{state['taxonomy_id']}/export?format=json")
    assert export["models"] == ["three-types"]
    assert [d["model"] for d in export["discoveries"]] == ["three-types"]
    assert len(export["discoveries"][0]["counts"]) == 3
    imported = server.post("/api/taxonomies/import", {**export, "name": "Again"}, status=201)
    again = server.get(f"/api/taxonomies/{imported['id']}")["discoveries"][0]
    assert again["model"]["name"] == "three-types" and again["genome"] == saved["genome"]

    wrong = json.loads(json.dumps(export))
    wrong["discoveries"][0]["model"] = "paper"  # a 14-gene genome read as the paper's: refused
    _refused(server, "/api/taxonomies/import", wrong, "discoveries[0].genome")
    wrong["discoveries"][0]["model"] = "no-such-model"
    _refused(server, "/api/taxonomies/import", wrong, "discoveries[0].model")
    sim = {"model": "three-types", "genome": saved["genome"], "seed": 3, "steps": 100}
    run = server.post("/api/simulations", sim)
    assert len(run["features"]) == 20 and run["feature_names"][:1] == ["A.speed"]
    assert run["feature_names"][-5] == "all.speed" and len(run["counts"]) == 3

    server.stop()  # the session lives on under its model after a restart
    server = Server(data).start()
    servers.append(server)
    back = server.get(f"/api/sessions/{sid}")
    assert back["model"]["name"] == "three-types"
    assert back["current"]["tiles"][0]["genome"] == tiles[0]["genome"]
    server.post(f"/api/sessions/{sid}/next")
    later = _shown(server, sid, generation=1)
    assert all(len(t["genome"]) == 14 for t in later["current"]["tiles"])


def _records(db: Path, sid: int) -> list[tuple[str, int, str]]:
    with sqlite3.connect(db) as conn:
        rows = conn.execute(
            "SELECT kind, number, payload FROM session_record WHERE session_id = ? "
            "ORDER BY kind, number",
            (sid,),
        )
        return [(k, n, p) for k, n, p in rows]  # the stored text, byte for byte


def test_a_folder_from_before_models_opens_as_paper_with_the_same_outputs(
    servers: list[Server], tmp_path: Path
) -> None:
    data = tmp_path / "data"
    data.mkdir()
    shutil.copy(PRE_MODELS_DB, data / "swarmatlas.db")
    db = data / "swarmatlas.db"
    with sqlite3.connect(db) as conn:
        (old_params,) = conn.execute("SELECT params FROM discovery_session WHERE id = 1").fetchone()
    old_records = _records(db, 1)
    assert len(old_records) == 3
    server = Server(data).start()
    servers.append(server)
    old = server.get("/api/sessions/1")
    assert old["model"]["name"] == "paper" and "model" not in old["params"]
    (disc,) = server.get(f"/api/taxonomies/{old['taxonomy_id']}")["discoveries"]
    assert disc["model"]["name"] == "paper" and disc["model_definition"]["n_types"] == 2
    export = server.get(f"/api/taxonomies/{old['taxonomy_id']}/export?format=json")
    assert export["discoveries"][0]["model"] == "paper" and export["models"] == ["paper"]

    # the same session made now: the same params text and the very same records
    new = server.post("/api/sessions", PRE_MODELS_SESSION, status=201)
    wait_for(
        lambda: server.get(f"/api/sessions/{new['id']}")["progress"]["generations_done"] >= 3,
        timeout=300,
        what="the new paper session's generations",
    )
    with sqlite3.connect(db) as conn:
        (new_params,) = conn.execute(
            "SELECT params FROM discovery_session WHERE id = ?", (new["id"],)
        ).fetchone()
        models = conn.execute("SELECT model FROM discovery_session").fetchall()
    assert new_params == old_params
    assert models == [(None,), (None,)]  # NULL: the paper's, the old row and the new one
    assert _records(db, new["id"]) == old_records
    assert (
        server.get(f"/api/sessions/{new['id']}")["current"]["tiles"][0]["key"]
        == (old["current"]["tiles"][0]["key"])
    )

"""Capability models in the store, the session options, render keys, exports, links and studies
(in process; the end-to-end run through a real server is tests/e2e_server/test_models_server.py).
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from swarmatlas.capability import PAPER_MODEL, get_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.sessions.mode_options import ChemistryOptions, HilNsOptions
from swarmatlas.sessions.model_checks import check_model_options
from swarmatlas.sessions.renders import RenderJob, render_key
from swarmatlas.share.links import playground_link
from swarmatlas.store import exchange
from swarmatlas.store.db import init_db, make_engine
from swarmatlas.store.migrations import add_model_columns
from swarmatlas.store.model_column import decode_model, encode_model
from tests.api.study_support import ADMIN_H, add_people, admin_client, bearer, begin

THREE = get_model("three-types")
LARGE = get_model("large")
PAPER_GENOME = [0.5, -0.5, 1.0, 0.2, -0.3, 0.4, 0.9, -1.0, 0.5]
GENOME3 = [0.5] * 12 + [0.5, 0.25]  # 12 wheel genes, types A and B's fractions


def test_the_model_column_stores_null_for_the_paper_and_a_reference_otherwise() -> None:
    assert encode_model(None) is None and encode_model(PAPER_MODEL) is None
    assert encode_model(THREE) == '"three-types"'
    own = THREE.to_json() | {"name": "mine"}
    text = encode_model(decode_model(json.dumps(own)))
    assert text is not None and json.loads(text)["name"] == "mine"
    assert decode_model(None) == PAPER_MODEL and decode_model('"three-types"') == THREE


def test_an_older_database_gains_the_model_columns_once(tmp_path: Path) -> None:
    path = tmp_path / "old.db"
    with sqlite3.connect(path) as conn:  # a discovery table as it was before models
        conn.execute(
            "CREATE TABLE discovery (id INTEGER PRIMARY KEY, taxonomy_id INTEGER, genome JSON,"
            " seed INTEGER, n_agents INTEGER, steps INTEGER, label VARCHAR, note VARCHAR,"
            " session_id INTEGER, mode VARCHAR, generation INTEGER, tile INTEGER,"
            " created_at DATETIME)"
        )
        conn.execute("INSERT INTO discovery (id, genome) VALUES (1, '[0.5]')")
    engine = make_engine(f"sqlite:///{path}")
    assert add_model_columns(engine) == ["discovery"]
    assert add_model_columns(engine) == []  # nothing twice
    init_db(engine)
    engine.dispose()
    with sqlite3.connect(path) as conn:
        assert conn.execute("SELECT model FROM discovery").fetchall() == [(None,)]


def test_options_take_a_model_and_the_paper_params_keep_their_keys() -> None:
    paper = HilNsOptions()
    assert paper.capability == PAPER_MODEL and "model" not in paper.stored()
    assert list(paper.stored()) == list(HilNsOptions.model_fields)[1:]  # model was first
    three = HilNsOptions(model="three-types")
    assert three.stored()["model"] == "three-types" and three.capability == THREE
    assert ChemistryOptions(model="large").n_agents == 96  # the model's N when not given
    own = HilNsOptions(model=THREE.to_json() | {"name": "mine"})
    assert isinstance(own.stored()["model"], dict)
    with pytest.raises(ValidationError) as err:
        HilNsOptions(model="nope")
    assert err.value.errors()[0]["loc"] == ("model",)
    with pytest.raises(InvalidInputError) as bad:
        check_model_options(ChemistryOptions(model="large", n_agents=24))
    assert bad.value.field == "n_agents"
    with pytest.raises(InvalidInputError) as rep:
        check_model_options(HilNsOptions(model="three-types", representation="learned-aware"))
    assert rep.value.field == "representation"


def test_render_keys_of_the_paper_are_unchanged_and_other_models_hash_their_digest() -> None:
    settings = {"size": 64, "frame_every": 20}
    paper = RenderJob(tuple(PAPER_GENOME), 3, 24, 100, tuple(sorted(settings.items())))
    # the key main computed for this run before models existed
    assert paper.key == render_key(PAPER_GENOME, 3, 24, 100, settings)
    assert "model" not in paper.spec()
    fov = get_model("fov-noisy")  # the paper's genome layout, another sensor
    other = RenderJob(paper.genome, 3, 24, 100, paper.settings, fov)
    assert other.key != paper.key and other.spec()["model"] == '"fov-noisy"'
    assert RenderJob.from_spec(type("Spec", (), other.spec())()).model == fov


def test_playground_links_name_the_model() -> None:
    link = playground_link("http://x", genome=PAPER_GENOME, seed=1, n_agents=24, steps=10)
    assert "model=paper&genome=0.5,-0.5,1,0.2,-0.3,0.4,0.9,-1,12/24&" in link
    three = playground_link(
        "http://x", genome=GENOME3, seed=1, n_agents=24, steps=10, model="three-types"
    )
    assert "model=three-types&genome=" + ",".join(["0.5"] * 13) + ",0.25&" in three


def _record(**over: object) -> dict[str, object]:
    rec = {"label": "x", "genome": PAPER_GENOME, "seed": 1, "n_agents": 24, "steps": 100}
    return rec | over


def test_an_import_reads_each_discovery_under_its_own_model() -> None:
    assert exchange._check_discovery(_record(), 0)["model"] == PAPER_MODEL  # no model: paper
    three = exchange._check_discovery(_record(model="three-types", genome=GENOME3), 0)
    assert three["model"] == THREE
    cases = [
        (_record(model="three-types"), "discoveries[0].genome", "14 genes"),
        (_record(model="seven-types"), "discoveries[0].model", "three-types"),
        (_record(model={"name": "x"}), "discoveries[0].model.n_types", "n_types"),
        (_record(model="large", genome=PAPER_GENOME), "discoveries[0].n_agents", "96"),
    ]
    for rec, field, said in cases:
        with pytest.raises(InvalidInputError) as err:
            exchange._check_discovery(rec, 0)
        assert err.value.field == field and said in str(err.value), (field, str(err.value))


def _study(model: str) -> dict[str, object]:
    options = {"steps": 60, "model": model}
    return {
        "name": "Models",
        "conditions": [{"mode": "hil-rand", "options": options, "budget": {"pages": 1}}],
    }


def test_a_study_condition_names_its_model_and_its_sessions_run_under_it(
    tmp_path: Path,
) -> None:
    with admin_client(tmp_path / "data") as client:
        r = client.post("/api/studies", json=_study("large"), headers=ADMIN_H)
        assert r.status_code == 201, r.text
        options = r.json()["conditions"][0]["options"]
        assert options["model"] == "large" and options["n_agents"] == 96  # the model's N
        bad = client.post("/api/studies", json=_study("nope"), headers=ADMIN_H)
        assert bad.status_code == 422 and bad.json()["field"].endswith("model"), bad.json()
        token = add_people(client, r.json()["id"], 1)[0]["token"]
        me = begin(client, token)
        session = client.get(
            f"/api/sessions/{me['current']['session_id']}", headers=bearer(token)
        ).json()
        assert session["model"]["name"] == "large" and session["params"]["n_agents"] == 96
        assert len(session["current"]["tiles"][0]["genome"]) == LARGE.genome_length


def test_saving_a_run_checks_its_genome_under_its_model(tmp_path: Path) -> None:
    with admin_client(tmp_path / "data") as client:
        tax = client.get("/api/taxonomies", headers=ADMIN_H).json()
        tax_id = (
            tax[0]["id"]
            if tax
            else client.post("/api/taxonomies", json={"name": "T"}, headers=ADMIN_H).json()["id"]
        )
        path = f"/api/taxonomies/{tax_id}/discoveries"
        body = {"model": "three-types", "genome": PAPER_GENOME, "seed": 1, "steps": 50}
        r = client.post(path, json=body, headers=ADMIN_H)
        assert r.status_code == 422 and r.json()["field"] == "genome", r.json()
        r = client.post(path, json={**body, "genome": GENOME3}, headers=ADMIN_H)
        assert r.status_code == 201, r.text
        assert r.json()["model"]["name"] == "three-types" and r.json()["n_agents"] == 24
        paper = client.post(path, json={**body, "model": "paper"}, headers=ADMIN_H).json()
        assert paper["model"]["name"] == "paper"
        assert paper["key"] == render_key(PAPER_GENOME, 1, 24, 50, _settings(client))


def _settings(client: TestClient) -> dict[str, object]:
    return dict(client.app.state.swarmatlas.services.renders.settings)  # type: ignore[attr-defined]


def test_a_study_csv_names_the_genes_of_paper_conditions_only() -> None:
    from swarmatlas.studies.export import decisions_csv

    conditions = [{"options": {"model": "three-types"}}, {"options": {"model": "paper"}}]
    rows = [
        {"condition": 0, "genome": GENOME3, "kind": "saved"},
        {"condition": 1, "genome": PAPER_GENOME, "kind": "saved"},
    ]
    text = decisions_csv({"study": {"conditions": conditions}, "decisions": rows})
    header, three, paper = text.splitlines()
    at = header.split(",").index("vA_l0")
    assert three.split(",")[at] == "" and paper.split(",")[at] == "0.5"

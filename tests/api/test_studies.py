"""Studies through the API: define, add participants, a participant's way through, budgets,
resuming, revoking, results and the export."""

from __future__ import annotations

import csv
import hashlib
import io
import math
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlmodel import Session, select

from swarmatlas.store import studies as study_rows
from swarmatlas.store.db import make_engine
from swarmatlas.store.models import Participant
from tests.api.study_support import (
    ADMIN_H,
    QUICK,
    add_people,
    admin_client,
    bearer,
    begin,
    make_study,
    two_conditions,
)
from tests.api.support import running_client, without_suggestions
from tests.support import wait_for


@pytest.fixture
def admin(tmp_path: Path) -> Any:
    with admin_client(tmp_path / "data") as c:
        yield c


def save(
    client: TestClient, token: str, me: dict[str, Any], generation: int, tile: int, label: str
):
    body = {"session_id": me["current"]["session_id"], "generation": generation, "tile": tile}
    return client.post(
        f"/api/taxonomies/{me['taxonomy_id']}/discoveries",
        json={**body, "label": label},
        headers=bearer(token),
    )


def test_creating_a_study_needs_an_admin_token_and_says_which(tmp_path: Path) -> None:
    with running_client(tmp_path / "data") as client:
        r = client.post("/api/studies", json=two_conditions())
        assert r.status_code == 409
        assert "SWARMATLAS_ADMIN_TOKEN" in r.json()["detail"]
        assert "--admin-token-file" in r.json()["detail"]
        assert client.get("/api/studies").json() == []


def test_a_study_keeps_its_definition_with_every_default_filled_in(admin: TestClient) -> None:
    study = make_study(admin)
    assert study == admin.get(f"/api/studies/{study['id']}", headers=ADMIN_H).json()
    chem, rand = study["conditions"]
    assert chem["title"] == "Breeding" and rand["title"] == "HIL-Rand"
    # each condition names its capability model (the paper's when the request named none)
    assert chem["options"] == {"seed": 0, "model": "paper", "n_agents": 24, "steps": 60}
    assert rand["options"] == {
        "seed": 0,
        "model": "paper",
        "n_agents": 24,
        "steps": 60,
        "samples": 150,
        "page_size": 8,
    }
    assert chem["budget"] == {"generations": 2, "pages": None, "minutes": None}
    ids = [item["id"] for item in chem["questionnaire"]["items"]]
    assert ids == ["ease", "q2"]  # unnamed items are named by their position
    assert rand["questionnaire"] is None
    assert study["labels"] == [] and not study["show_gallery"] and not study["own_suggestions"]
    assert (study["participants"], study["finished"]) == (0, 0)


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"conditions": []}, "conditions"),
        ({"order": "random"}, "order"),
        ({"show_gallery": "yes"}, "show_gallery"),
        ({"conditions": [{"mode": "automated"}]}, None),
        (
            {"conditions": [{"mode": "swarm-chemistry", "budget": {"pages": 2}}]},
            "conditions[0].budget.pages",
        ),
        (
            {"conditions": [{"mode": "hil-ns", "options": {"samples": 5}}]},
            "conditions[0].options.samples",
        ),
        (
            {"conditions": [{"mode": "hil-rand", "budget": {"minutes": 0}}]},
            "conditions[0].budget.minutes",
        ),
        (
            {
                "conditions": [
                    {
                        "mode": "hil-rand",
                        "questionnaire": {
                            "items": [
                                {"kind": "likert", "id": "a", "text": "One?"},
                                {"kind": "free-text", "id": "a", "text": "Two?"},
                            ]
                        },
                    }
                ]
            },
            "conditions[0].questionnaire.items[1].id",
        ),
    ],
)
def test_a_bad_definition_is_a_422_naming_the_field(
    admin: TestClient, change: dict[str, Any], field: str | None
) -> None:
    r = admin.post("/api/studies", json={**two_conditions(), **change}, headers=ADMIN_H)
    assert r.status_code == 422, r.text
    if field is not None:
        assert r.json()["field"] == field, r.json()
    assert admin.get("/api/studies", headers=ADMIN_H).json() == []


def test_links_carry_a_code_and_a_long_token_of_which_only_the_hash_is_kept(
    admin: TestClient, tmp_path: Path
) -> None:
    study = make_study(admin)
    links = add_people(admin, study["id"], 5)
    assert len({link["code"] for link in links}) == 5
    for link in links:
        assert len(link["token"]) >= 43  # 32 random bytes, URL-safe
        assert link["url"] == f"http://testserver/join/{link['code']}#{link['token']}"
    with Session(make_engine(f"sqlite:///{tmp_path / 'data' / 'swarmatlas.db'}")) as db:
        rows = db.exec(select(Participant)).all()
        hashes = {r.token_hash for r in rows}
        assert hashes == {hashlib.sha256(x["token"].encode()).hexdigest() for x in links}
        for row in rows:
            assert all(
                link["token"] not in str(v) for v in row.model_dump().values() for link in links
            )


def test_counterbalanced_participants_take_turns_through_the_latin_square(
    admin: TestClient,
) -> None:
    study = make_study(admin)
    add_people(admin, study["id"], 4)
    people = admin.get(f"/api/studies/{study['id']}/participants", headers=ADMIN_H).json()
    assert [p["order"] for p in people] == [[0, 1], [1, 0], [0, 1], [1, 0]]
    fixed = make_study(admin, two_conditions(order="fixed"))
    add_people(admin, fixed["id"], 2)
    people = admin.get(f"/api/studies/{fixed['id']}/participants", headers=ADMIN_H).json()
    assert [p["order"] for p in people] == [[0, 1], [0, 1]]


def test_a_participant_goes_through_both_conditions_within_their_budgets(admin: TestClient) -> None:
    study = make_study(admin)
    token = add_people(admin, study["id"], 1)[0]["token"]
    me = admin.get("/api/me", headers=bearer(token)).json()
    assert (me["stage"], me["position"], me["current"]["session_id"]) == ("instructions", 0, None)
    assert me["instructions"].startswith("# Welcome") and me["taxonomy_id"] > 1
    assert [c["mode"] for c in me["conditions"]] == ["swarm-chemistry", "hil-rand"]

    me = begin(admin, token)
    sid = me["current"]["session_id"]
    assert me["stage"] == "working" and me["use"]["generations_used"] == 1
    assert save(admin, token, me, 0, 3, "Snake").status_code == 201
    assert (
        admin.post(
            f"/api/sessions/{sid}/advance", json={"selected": [3]}, headers=bearer(token)
        ).status_code
        == 200
    )
    me = admin.get("/api/me", headers=bearer(token)).json()
    assert me["use"]["reached"] and me["use"]["generations_used"] == 2
    again = admin.post(
        f"/api/sessions/{sid}/advance", json={"selected": [0]}, headers=bearer(token)
    )
    assert again.status_code == 409 and "2 generations" in again.json()["detail"]
    assert admin.post(f"/api/sessions/{sid}/skip", headers=bearer(token)).status_code == 409
    # what is on screen can still be saved, and the earlier generation looked at again
    assert save(admin, token, me, 1, 0, "Flail").status_code == 201
    assert admin.post(f"/api/sessions/{sid}/back", headers=bearer(token)).status_code == 200

    me = admin.post("/api/me/finish", headers=bearer(token)).json()
    assert me["stage"] == "questionnaire" and me["conditions"][0]["end_reason"] == "budget"
    assert [i["id"] for i in me["questionnaire"]["items"]] == ["ease", "q2"]
    for bad, field in (
        ({}, "answers.ease"),
        ({"ease": 8}, "answers.ease"),
        ({"ease": 2, "x": 1}, "answers.x"),
    ):
        r = admin.post("/api/me/answers", json={"answers": bad}, headers=bearer(token))
        assert r.status_code == 422 and r.json()["field"] == field, r.text
    # a part that is over cannot be changed any more
    assert admin.post(f"/api/sessions/{sid}/back", headers=bearer(token)).status_code == 409
    me = admin.post(
        "/api/me/answers", json={"answers": {"ease": 6, "q2": "fun"}}, headers=bearer(token)
    ).json()
    assert (me["stage"], me["position"]) == ("instructions", 1)

    me = begin(admin, token)
    rand = me["current"]["session_id"]
    assert me["use"]["pages_limit"] == 2 and me["use"]["pages_used"] == 1
    assert admin.post(f"/api/sessions/{rand}/next", headers=bearer(token)).status_code == 200
    assert admin.post(f"/api/sessions/{rand}/next", headers=bearer(token)).status_code == 409
    me = admin.post("/api/me/finish", headers=bearer(token)).json()
    assert me["stage"] == "done" and me["current"] is None
    assert [c["status"] for c in me["conditions"]] == ["done", "done"]
    assert admin.post("/api/me/finish", headers=bearer(token)).status_code == 409
    assert admin.get(f"/api/studies/{study['id']}", headers=ADMIN_H).json()["finished"] == 1


def test_the_study_resumes_exactly_after_the_browser_and_the_server_stop(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with admin_client(data) as client:
        study = make_study(client)
        token = add_people(client, study["id"], 1)[0]["token"]
        me = begin(client, token)
        sid = me["current"]["session_id"]
        client.post(
            f"/api/sessions/{sid}/advance", json={"selected": [1, 2]}, headers=bearer(token)
        )
        before = client.get(f"/api/sessions/{sid}", headers=bearer(token)).json()
    with admin_client(data) as client:  # a new server process on the same data folder
        again = client.get("/api/me", headers=bearer(token)).json()
        assert (again["stage"], again["current"]["session_id"]) == ("working", sid)
        after = client.get(f"/api/sessions/{sid}", headers=bearer(token)).json()
        assert after["generation"] == before["generation"]
        assert without_suggestions(after["current"]["tiles"]) == without_suggestions(
            before["current"]["tiles"]
        )
        assert (
            client.post("/api/me/begin", headers=bearer(token)).json()["current"]["session_id"]
            == sid
        )


def test_minutes_end_a_condition(admin: TestClient, monkeypatch: pytest.MonkeyPatch) -> None:
    body = two_conditions(order="fixed")
    body["conditions"][0]["budget"] = {"minutes": 5}
    study = make_study(admin, body)
    token = add_people(admin, study["id"], 1)[0]["token"]
    me = begin(admin, token)
    sid = me["current"]["session_id"]
    assert me["use"]["deadline"] is not None and 0 < me["use"]["remaining_s"] <= 300
    assert not me["use"]["time_up"]
    # the studies' clock (every route reads it) moves past the budget: no waiting for it
    later = study_rows.now() + timedelta(minutes=5, seconds=1)
    monkeypatch.setattr(study_rows, "now", lambda: later)
    me = admin.get("/api/me", headers=bearer(token)).json()
    assert me["use"]["time_up"] and me["use"]["remaining_s"] == 0
    r = admin.post(f"/api/sessions/{sid}/advance", json={"selected": [0]}, headers=bearer(token))
    assert r.status_code == 409 and "minutes" in r.json()["detail"]
    assert save(admin, token, me, 0, 0, "Late").status_code == 409
    me = admin.post("/api/me/finish", headers=bearer(token)).json()
    assert me["conditions"][0]["end_reason"] == "time"


def test_budgets_the_session_can_keep_are_its_options(admin: TestClient) -> None:
    body = {
        "name": "Caps",
        "conditions": [
            {
                "mode": "hil-ns",
                "options": {**QUICK, "population": 6, "generations": 50},
                "budget": {"generations": 2},
            },
            {"mode": "hil-rand", "options": QUICK, "budget": {"pages": 3}, "vary_seed": True},
        ],
    }
    study = make_study(admin, body)
    first, second = add_people(admin, study["id"], 2)
    sid = begin(admin, first["token"])["current"]["session_id"]
    params = admin.get(f"/api/sessions/{sid}", headers=ADMIN_H).json()["params"]
    assert params["generations"] == 2 and params["population"] == 6
    for token, seed in ((first["token"], 0), (second["token"], 1)):
        if token == second["token"]:
            begin(admin, token)
        admin.post("/api/me/finish", headers=bearer(token))
        rand = begin(admin, token)["current"]["session_id"]
        state = admin.get(f"/api/sessions/{rand}", headers=ADMIN_H).json()
        assert (state["params"]["samples"], state["seed"]) == (24, seed)  # 3 pages of 8


def test_beginning_twice_makes_one_session(admin: TestClient) -> None:
    study = make_study(admin)
    token = add_people(admin, study["id"], 1)[0]["token"]
    a = admin.post("/api/me/begin", headers=bearer(token)).json()["current"]["session_id"]
    b = admin.post("/api/me/begin", headers=bearer(token)).json()["current"]["session_id"]
    assert a == b and len(admin.get("/api/sessions", headers=ADMIN_H).json()) == 1


def test_results_count_distinct_behaviours_and_agreement(admin: TestClient) -> None:
    body = {"name": "Agree", "conditions": [{"mode": "swarm-chemistry", "options": QUICK}]}
    study = make_study(admin, body)
    people = add_people(admin, study["id"], 4)
    found = [["Snake", "Random"], ["snake ", "Flail", "Flail"], [], ["Eye"]]
    for person, labels in zip(people, found, strict=True):
        me = begin(admin, person["token"])
        for i, label in enumerate(labels):
            assert save(admin, person["token"], me, 0, i, label).status_code == 201
        if person is not people[3]:  # the fourth is still working
            admin.post("/api/me/finish", headers=bearer(person["token"]))
    results = admin.get(f"/api/studies/{study['id']}/results", headers=ADMIN_H).json()
    assert (results["participants"], results["finished"]) == (4, 3)
    cond = results["conditions"][0]
    assert (cond["started"], cond["finished"]) == (4, 3)
    assert [p["distinct_behaviours"] for p in cond["participants"]] == [1, 2, 0, 1]
    stat = cond["distinct_behaviours"]
    assert stat["n"] == 3 and stat["mean"] == pytest.approx(1.0)
    assert stat["se"] == pytest.approx(1 / math.sqrt(3))
    a, b, c = (p["code"] for p in people[:3])
    assert [(x["label"], x["participants"]) for x in cond["labels"]] == [
        ("Snake", [a, b]),
        ("Flail", [b]),
    ]
    pairs = {(p["a"], p["b"]) if p["a"] < p["b"] else (p["b"], p["a"]): p for p in cond["overlap"]}
    ab = pairs[tuple(sorted((a, b)))]
    assert (ab["shared"], ab["union"], ab["jaccard"]) == (1, 2, 0.5)
    assert pairs[tuple(sorted((a, c)))]["jaccard"] == 0.0
    assert cond["mean_jaccard"] == pytest.approx(0.5 / 3)
    assert all(p["decisions"] == len(f) for p, f in zip(cond["participants"], found, strict=True))
    assert cond["time_on_task_s"]["n"] == 3


def test_the_export_has_one_row_per_decision_with_everything_an_analysis_needs(
    admin: TestClient,
) -> None:
    study = make_study(admin)
    people = add_people(admin, study["id"], 2)
    for person in people:
        me = begin(admin, person["token"])
        assert save(admin, person["token"], me, 0, 1, "Dipole").status_code == 201
        admin.post("/api/me/finish", headers=bearer(person["token"]))
        if me["current"]["mode"] == "swarm-chemistry":
            admin.post(
                "/api/me/answers", json={"answers": {"ease": 3}}, headers=bearer(person["token"])
            )
    data = admin.get(f"/api/studies/{study['id']}/export?format=json", headers=ADMIN_H).json()
    assert data["format"] == "swarmatlas-study" and len(data["participants"]) == 2
    events = sum(
        len(
            admin.get(f"/api/sessions/{c['session_id']}/events/export", headers=ADMIN_H).json()[
                "events"
            ]
        )
        for p in data["participants"]
        for c in p["conditions"]
    )
    assert len(data["decisions"]) == events == 2 * 3  # shown, saved, labelled each
    text = admin.get(f"/api/studies/{study['id']}/export?format=csv", headers=ADMIN_H).text
    rows = list(csv.DictReader(io.StringIO(text)))
    assert len(rows) == events
    saved = [r for r in rows if r["kind"] == "saved"]
    assert {r["participant"] for r in saved} == {p["code"] for p in people}
    for r in saved:
        assert r["label"] == "Dipole" and r["position"] == "0" and r["tile"] == "1"
        assert r["seed"] and r["eta"] and r["steps"] == "60" and float(r["since_shown_s"]) >= 0
        assert r["order"] in {"0-1", "1-0"}
        assert r["q.ease"] == ("3" if r["mode"] == "swarm-chemistry" else "")
    chem = next(r for r in saved if r["mode"] == "swarm-chemistry")
    session = admin.get(f"/api/sessions/{chem['session_id']}", headers=ADMIN_H).json()
    tile = session["current"]["tiles"][1]
    assert float(chem["vA_l0"]) == tile["genome"][0] and int(chem["seed"]) == tile["seed"]
    answers = admin.get(
        f"/api/studies/{study['id']}/export?format=answers-csv", headers=ADMIN_H
    ).text
    assert list(csv.DictReader(io.StringIO(answers)))[0]["answer"] == "3"


def test_a_revoked_link_stops_and_a_new_link_continues_the_work(admin: TestClient) -> None:
    study = make_study(admin)
    person = add_people(admin, study["id"], 1)[0]
    sid = begin(admin, person["token"])["current"]["session_id"]
    pid = person["participant_id"]
    r = admin.post(f"/api/studies/{study['id']}/participants/{pid}/revoke", headers=ADMIN_H)
    assert r.json()["revoked"] and r.json()["session_id"] == sid
    gone = admin.get("/api/me", headers=bearer(person["token"]))
    assert gone.status_code == 401 and "revoked" in gone.json()["detail"]
    assert admin.get(f"/api/sessions/{sid}", headers=bearer(person["token"])).status_code == 401
    new = admin.post(f"/api/studies/{study['id']}/participants/{pid}/link", headers=ADMIN_H).json()
    assert new["code"] == person["code"] and new["token"] != person["token"]
    assert admin.get("/api/me", headers=bearer(person["token"])).status_code == 401
    assert admin.get("/api/me", headers=bearer(new["token"])).json()["current"]["session_id"] == sid


def test_without_an_admin_token_no_links_are_made_but_revoking_works(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with admin_client(data) as client:
        study = make_study(client)
        person = add_people(client, study["id"], 1)[0]
    with running_client(data) as client:  # restarted without the token
        r = client.post(f"/api/studies/{study['id']}/participants", json={"count": 1})
        assert r.status_code == 409 and "SWARMATLAS_ADMIN_TOKEN" in r.json()["detail"]
        pid = person["participant_id"]
        assert client.post(f"/api/studies/{study['id']}/participants/{pid}/revoke").json()[
            "revoked"
        ]


def test_reading_a_study_writes_nothing(tmp_path: Path) -> None:
    import sqlite3

    data = tmp_path / "data"
    with admin_client(data) as client:
        study = make_study(client)
        person = add_people(client, study["id"], 1)[0]
        begin(client, person["token"])

        def dump() -> list[str]:
            # behaviour_vector is a content-addressed cache that the session's own background
            # work (its first generation's suggestions) may fill at any time: not a read's doing
            with sqlite3.connect(data / "swarmatlas.db") as db:
                return [x for x in db.iterdump() if 'INTO "behaviour_vector"' not in x]

        before = dump()
        sid = study["id"]
        for path in (
            "/api/studies",
            f"/api/studies/{sid}",
            f"/api/studies/{sid}/participants",
            f"/api/studies/{sid}/results",
            f"/api/studies/{sid}/export?format=json",
            f"/api/studies/{sid}/export?format=csv",
            f"/api/studies/{sid}/export?format=answers-csv",
            "/api/auth",
        ):
            assert client.get(path, headers=ADMIN_H).status_code == 200, path
        for _ in range(3):
            me = client.get("/api/me", headers=bearer(person["token"])).json()
            assert me["stage"] == "working"
            client.get("/api/auth", headers=bearer(person["token"]))
        assert dump() == before


@pytest.mark.parametrize(
    ("own", "gallery", "mode"), [(False, False, "off"), (True, False, "own"), (True, True, "prior")]
)
def test_the_study_decides_the_label_suggestions_of_every_participant_session(
    admin: TestClient, own: bool, gallery: bool, mode: str
) -> None:
    body = two_conditions(own_suggestions=own, show_gallery=gallery, order="fixed")
    study = make_study(admin, body)
    token = add_people(admin, study["id"], 1)[0]["token"]
    me = begin(admin, token)
    sid = me["current"]["session_id"]
    state = admin.get(f"/api/sessions/{sid}", headers=bearer(token)).json()
    assert state["params"]["suggestions"] == mode
    tiles = state["current"]["tiles"]
    if mode != "prior":  # nothing from the paper's gallery, and nothing at all when off
        assert all(x["source"] == "taxonomy" for t in tiles for x in t["suggestions"])
    if mode == "off":
        assert all(t["suggestions"] == [] for t in tiles)
        sim = admin.post(
            "/api/simulations",
            json={"genome": tiles[0]["genome"], "seed": 1, "steps": 60},
            headers=bearer(token),
        )
        assert sim.status_code == 200, sim.text
        assert sim.json()["suggestions"] == []
    if own:  # the participant's own labels come back as suggestions
        assert save(admin, token, me, 0, 0, "Spiral").status_code == 201
        assert save(admin, token, me, 0, 1, "Spiral").status_code == 201

        def spiral() -> Any:
            s = admin.get(f"/api/sessions/{sid}", headers=bearer(token)).json()
            rows = [t["suggestions"] for t in s["current"]["tiles"][:2]]
            return rows if all(r and r[0]["label"] == "Spiral" for r in rows) else None

        rows = wait_for(spiral)
        assert rows[0][0]["source"] == "taxonomy"


def test_a_condition_cannot_set_suggestions_the_study_does(admin: TestClient) -> None:
    body = two_conditions()
    body["conditions"][1]["options"] = {**QUICK, "suggestions": "prior"}
    r = admin.post("/api/studies", json=body, headers=ADMIN_H)
    assert r.status_code == 422
    assert "suggestions" in r.text

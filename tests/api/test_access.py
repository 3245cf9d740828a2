"""Who reaches what: the researcher everything; a participant only their own things (404 for
anything else, exactly as for what does not exist); without a valid token, 401."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from starlette.websockets import WebSocketDisconnect

from swarmatlas.api.access import PARTICIPANT_RULES
from swarmatlas.api.auth import PUBLIC_PATHS
from tests.api.study_support import (
    ADMIN,
    ADMIN_H,
    QUICK,
    add_people,
    admin_client,
    bearer,
    begin,
    make_study,
    two_conditions,
)
from tests.api.support import GOOD_GENOME


@pytest.fixture
def world(tmp_path: Path) -> Any:
    """A study with participants A and B working on their first condition; each saved a tile."""
    with admin_client(tmp_path / "data") as client:
        body = two_conditions(order="fixed")
        for cond in body["conditions"]:
            cond["vary_seed"] = True  # different tiles (one seed: the same renders, shared)
        study = make_study(client, body)
        a, b = add_people(client, study["id"], 2)
        for person in (a, b):
            me = begin(client, person["token"])
            person["me"] = me
            person["session"] = sid = me["current"]["session_id"]
            state = client.get(f"/api/sessions/{sid}", headers=bearer(person["token"])).json()
            person["tile"] = state["current"]["tiles"][0]
            r = client.post(
                f"/api/taxonomies/{me['taxonomy_id']}/discoveries",
                json={"session_id": sid, "generation": 0, "tile": 0, "label": "Mine"},
                headers=bearer(person["token"]),
            )
            person["discovery"] = r.json()["id"]
        yield client, study, a, b


def test_a_participants_token_on_another_participants_things_is_404(world: Any) -> None:
    client, study, a, b = world
    mine = bearer(a["token"])
    sid, tax, disc = b["session"], b["me"]["taxonomy_id"], b["discovery"]
    requests = [
        ("get", f"/api/sessions/{sid}", None),
        ("get", f"/api/sessions/{sid}/tree", None),
        ("get", f"/api/sessions/{sid}/events/export?format=csv", None),
        ("post", f"/api/sessions/{sid}/advance", {"selected": [0]}),
        ("post", f"/api/sessions/{sid}/skip", None),
        ("post", f"/api/sessions/{sid}/back", None),
        ("post", f"/api/sessions/{sid}/retry", None),
        ("post", f"/api/sessions/{sid}/events", {"kind": "shown", "generation": 0}),
        ("get", f"/api/taxonomies/{tax}", None),
        ("get", f"/api/taxonomies/{tax}/export?format=json", None),
        ("post", f"/api/taxonomies/{tax}/labels", {"label": "Theirs"}),
        (
            "post",
            f"/api/taxonomies/{tax}/discoveries",
            {"session_id": sid, "generation": 0, "tile": 1},
        ),
        ("get", f"/api/discoveries/{disc}", None),
        ("patch", f"/api/discoveries/{disc}", {"label": "Changed"}),
        ("delete", f"/api/discoveries/{disc}", None),
        ("get", b["tile"]["gif_url"].replace(a["tile"]["key"], b["tile"]["key"]), None),
        ("get", f"/api/studies/{study['id']}/export?format=csv", None),
    ]
    if a["tile"]["key"] == b["tile"]["key"]:
        pytest.fail("the two participants should see different tiles (seeds)")
    for method, path, body in requests:
        r = client.request(method, path, json=body, headers=mine)
        assert r.status_code == 404, (method, path, r.status_code, r.text)
        ghost = re.sub(r"/(\d+)(/|$|\?)", lambda m: f"/{int(m.group(1)) + 1000}{m.group(2)}", path)
        same = client.request(method, ghost, json=body, headers=mine)
        if "/renders/" not in path:  # an id that does not exist answers alike
            assert same.status_code == 404 and r.json().keys() == same.json().keys(), ghost
    # B's own requests still work, and nothing of B's changed
    theirs = client.get(f"/api/taxonomies/{tax}", headers=bearer(b["token"])).json()
    assert [d["label"] for d in theirs["discoveries"]] == ["Mine"] and "Theirs" not in theirs[
        "labels"
    ]


def test_a_participants_socket_on_another_session_is_closed_as_if_there_were_none(
    world: Any,
) -> None:
    client, _, a, b = world
    for sid in (b["session"], 999):
        with (
            pytest.raises(WebSocketDisconnect) as info,
            client.websocket_connect(
                f"/api/sessions/{sid}/events", headers=bearer(a["token"])
            ) as ws,
        ):
            ws.receive_json()
        assert info.value.code == 4404
    with client.websocket_connect(
        f"/api/sessions/{a['session']}/events", headers=bearer(a["token"])
    ) as ws:
        assert ws.receive_json()["type"] == "hello"


def test_a_participant_cannot_change_the_study_nor_reach_researcher_routes(world: Any) -> None:
    client, study, a, _ = world
    mine = bearer(a["token"])
    sid = study["id"]
    for method, path, body in [
        ("post", "/api/studies", two_conditions()),
        ("get", "/api/studies", None),
        ("get", f"/api/studies/{sid}", None),
        ("get", f"/api/studies/{sid}/results", None),
        ("post", f"/api/studies/{sid}/participants", {"count": 3}),
        ("post", f"/api/studies/{sid}/participants/{a['participant_id']}/revoke", None),
        ("post", f"/api/studies/{sid}/participants/{a['participant_id']}/link", None),
        ("get", "/api/sessions", None),
        ("post", "/api/sessions", {"mode": "hil-rand"}),
        ("get", "/api/taxonomies", None),
        ("post", "/api/taxonomies", {"name": "mine"}),
        ("patch", f"/api/taxonomies/{a['me']['taxonomy_id']}/labels/Mine", {"name": "Other"}),
        ("delete", f"/api/taxonomies/{a['me']['taxonomy_id']}/labels/Mine", None),
        ("get", "/api/gallery", None),
        ("get", "/api/experiments/automated/table", None),
    ]:
        r = client.request(method, path, json=body, headers=mine)
        assert r.status_code == 404, (method, path, r.text)
    assert client.get(f"/api/studies/{sid}", headers=ADMIN_H).json()["participants"] == 2
    me = client.get("/api/me", headers=mine).json()
    assert me["stage"] == "working"


def test_a_participant_saves_only_tiles_of_the_session_in_progress(world: Any) -> None:
    client, _, a, _ = world
    mine, tax = bearer(a["token"]), a["me"]["taxonomy_id"]
    run = client.post(
        f"/api/taxonomies/{tax}/discoveries", json={"genome": GOOD_GENOME, "seed": 1}, headers=mine
    )
    assert run.status_code == 409 and "tiles" in run.json()["detail"]
    assert client.post(
        f"/api/taxonomies/{tax}/labels", json={"label": "New"}, headers=mine
    ).is_success
    relabel = client.patch(
        f"/api/discoveries/{a['discovery']}", json={"label": "Better"}, headers=mine
    )
    assert relabel.json()["label"] == "Better"
    client.post("/api/me/finish", headers=mine)
    late = client.patch(f"/api/discoveries/{a['discovery']}", json={"label": "Later"}, headers=mine)
    assert late.status_code == 409
    assert (
        client.get(f"/api/discoveries/{a['discovery']}", headers=mine).json()["label"] == "Better"
    )


def test_a_participants_simulation_render_is_theirs_alone(world: Any) -> None:
    client, _, a, b = world
    body = {"genome": GOOD_GENOME, "seed": 7, "steps": 60}
    sim = client.post("/api/simulations", json=body, headers=bearer(a["token"]))
    assert sim.status_code == 200
    assert client.get(sim.json()["gif_url"], headers=bearer(a["token"])).status_code == 200
    assert client.get(sim.json()["gif_url"], headers=bearer(b["token"])).status_code == 404


def test_the_gallery_is_shown_to_participants_only_when_the_study_says_so(tmp_path: Path) -> None:
    with admin_client(tmp_path / "data") as client:
        shown = make_study(client, two_conditions(show_gallery=True))
        hidden = make_study(client, two_conditions())
        yes = add_people(client, shown["id"], 1)[0]["token"]
        no = add_people(client, hidden["id"], 1)[0]["token"]
        gallery = client.get("/api/gallery", headers=bearer(yes))
        assert gallery.status_code == 200 and len(gallery.json()) == 23
        gif = gallery.json()[0]["png_url"]
        assert client.get(gif, headers=bearer(yes)).status_code == 200
        assert client.get("/api/gallery", headers=bearer(no)).status_code == 404
        assert client.get(gif, headers=bearer(no)).status_code == 404
        assert client.get("/api/me", headers=bearer(no)).json()["show_gallery"] is False


def operations(client: TestClient) -> list[tuple[str, str, str]]:
    """``(method, example path, operation id)`` of every operation of the API's schema."""
    out = []
    for template, item in client.app.openapi()["paths"].items():  # type: ignore[attr-defined]
        path = re.sub(r"\{(\w+)\}", lambda m: "0" * 32 if m.group(1) == "key" else "1", template)
        path = path.replace("{kind}", "gif")
        for method, op in item.items():
            out.append((method, path, op["operationId"]))
    return out


def test_every_route_but_the_public_ones_needs_a_valid_token(tmp_path: Path) -> None:
    with admin_client(tmp_path / "data") as client:
        checked = 0
        for method, path, name in operations(client):
            for headers in ({}, bearer("not-the-token-0123456789"), {"Authorization": "Basic x"}):
                r = client.request(method, path, headers=headers, json={})
                if path in PUBLIC_PATHS:
                    assert r.status_code != 401 or name == "login", (method, path)
                else:
                    assert r.status_code == 401, (method, path, headers, r.text)
                    assert r.headers["www-authenticate"] == "Bearer"
                    checked += 1
        assert checked > 3 * 40
        assert client.get("/api/sessions", headers=ADMIN_H).status_code == 200
        assert client.get("/api/health").status_code == 200


def test_the_participant_rules_name_real_routes_and_leave_the_rest_at_404(world: Any) -> None:
    client, _, a, _ = world
    ops = operations(client)
    names = {name for _, _, name in ops}
    assert set(PARTICIPANT_RULES) <= names, set(PARTICIPANT_RULES) - names
    denied = [(m, p, n) for m, p, n in ops if n not in PARTICIPANT_RULES]
    assert len(denied) >= 18  # every researcher route (studies, taxonomies, sessions, ...)
    for method, path, name in denied:
        r = client.request(method, path, headers=bearer(a["token"]), json={})
        assert r.status_code == 404, (name, method, r.text)


def test_the_admin_reaches_everything_and_has_no_study_of_its_own(world: Any) -> None:
    client, study, a, _ = world
    assert client.get(f"/api/sessions/{a['session']}", headers=ADMIN_H).status_code == 200
    assert client.get("/api/me", headers=ADMIN_H).status_code == 404
    assert client.post("/api/me/begin", headers=ADMIN_H).status_code == 404


def test_the_browser_logs_in_with_an_httponly_strict_cookie(tmp_path: Path) -> None:
    with admin_client(tmp_path / "data") as client:
        assert client.get("/api/auth").json()["role"] == "anonymous"
        bad = client.post("/api/login", json={"token": "wrong-token-0123456789"})
        assert bad.status_code == 401
        r = client.post("/api/login", json={"token": ADMIN})
        cookie = r.headers["set-cookie"].lower()
        assert "httponly" in cookie and "samesite=strict" in cookie and "path=/" in cookie
        assert r.json()["role"] == "admin"
        assert client.get("/api/sessions").status_code == 200  # the cookie is the token now
        assert client.get("/api/auth").json()["role"] == "admin"
        assert client.post("/api/logout").status_code == 204
        client.cookies.clear()
        assert client.get("/api/sessions").status_code == 401
        study = make_study(client)
        person = add_people(client, study["id"], 1)[0]
        assert (
            client.post("/api/login", json={"token": person["token"]}).json()["role"]
            == "participant"
        )
        assert client.get("/api/me").json()["code"] == person["code"]
        joined = client.get(f"/api/studies/{study['id']}/participants", headers=ADMIN_H).json()
        assert joined[0]["joined_at"] is not None
        assert client.get("/api/sessions").status_code == 404


def test_a_participant_of_a_study_with_quick_options_can_only_start_their_own(
    tmp_path: Path,
) -> None:
    """Without an admin token (single-user mode) a participant's token still limits its
    holder: a server restarted without the token keeps participants in their place."""
    data = tmp_path / "data"
    with admin_client(data) as client:
        study = make_study(
            client, {"name": "S", "conditions": [{"mode": "hil-rand", "options": QUICK}]}
        )
        token = add_people(client, study["id"], 1)[0]["token"]
    from tests.api.support import running_client

    with running_client(data) as client:
        assert client.get("/api/sessions").status_code == 200  # the owner: everything
        assert client.get("/api/sessions", headers=bearer(token)).status_code == 404
        assert client.get("/api/me", headers=bearer(token)).json()["stage"] == "instructions"
        assert client.get("/api/sessions", headers=bearer(ADMIN)).status_code == 401

"""A study with a Guided condition beside a paper mode: its budget of rounds, its actions."""

from __future__ import annotations

from pathlib import Path

from tests.api.study_support import ADMIN_H, QUICK, add_people, admin_client, bearer, make_study
from tests.support import wait_for

GUIDED = {
    **QUICK,
    "steps": 200,
    "pool_size": 300,
    "block": 100,
    "representation": "handcrafted-aware",
}


def test_a_study_compares_guided_with_a_paper_mode(tmp_path: Path) -> None:
    body = {
        "name": "Guided against HIL-Rand",
        "conditions": [
            {"mode": "guided", "options": GUIDED, "budget": {"generations": 2}},
            {"mode": "hil-rand", "options": QUICK, "budget": {"pages": 2}},
        ],
    }
    with admin_client(tmp_path / "data") as admin:
        study = make_study(admin, body)
        assert [c["title"] for c in study["conditions"]] == ["Guided", "HIL-Rand"]
        assert study["conditions"][0]["options"]["tiles"] == 8
        token = add_people(admin, study["id"], 1)[0]["token"]
        me = admin.post("/api/me/begin", headers=bearer(token)).json()
        sid = me["current"]["session_id"]
        state = admin.get(f"/api/sessions/{sid}", headers=ADMIN_H).json()
        assert state["mode"] == "guided" and state["params"]["rounds"] == 2
        assert state["params"]["suggestions"] == "off"  # the study decides
        url = f"/api/sessions/{sid}"
        wait_for(lambda: admin.get(url, headers=bearer(token)).json()["current"], timeout=120)
        save = {"session_id": sid, "generation": 0, "tile": 1, "label": "Milling"}
        r = admin.post(
            f"/api/taxonomies/{me['taxonomy_id']}/discoveries", json=save, headers=bearer(token)
        )
        assert r.status_code == 201, r.text
        r = admin.post(f"{url}/more", json={"tile": 1}, headers=bearer(token))
        assert r.status_code == 200, r.text
        me = admin.get("/api/me", headers=bearer(token)).json()
        assert me["use"]["reached"] and me["use"]["generations_used"] == 2
        r = admin.post(f"{url}/next", headers=bearer(token))
        assert r.status_code == 409
        wait_for(lambda: admin.get(url, headers=bearer(token)).json()["current"], timeout=120)
        me = admin.post("/api/me/finish", headers=bearer(token)).json()
        assert me["conditions"][0]["end_reason"] == "budget"
        export = admin.get(f"/api/studies/{study['id']}/export", headers=ADMIN_H)
        assert export.status_code == 200, export.text
        kinds = [row["kind"] for row in export.json()["decisions"] if row["session_id"] == sid]
        assert "proposed" in kinds and "saved" in kinds

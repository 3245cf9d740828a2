"""Helpers of the study tests: an app with an admin token, study definitions, participants."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from tests.api.support import running_client

ADMIN = "admin-token-of-the-tests-0123456789"
ADMIN_H = {"Authorization": f"Bearer {ADMIN}"}
QUICK = {"steps": 60}


def bearer(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def two_conditions(**over: Any) -> dict[str, Any]:
    """Swarm Chemistry (2 generations, a questionnaire) and HIL-Rand (2 pages), counterbalanced."""
    body: dict[str, Any] = {
        "name": "Pilot",
        "instructions": "# Welcome\nFind **interesting** swarms.",
        "order": "counterbalanced",
        "conditions": [
            {
                "mode": "swarm-chemistry",
                "title": "Breeding",
                "options": QUICK,
                "budget": {"generations": 2},
                "questionnaire": {
                    "items": [
                        {"kind": "likert", "id": "ease", "text": "Easy?", "scale": 7},
                        {"kind": "free-text", "text": "Anything else?"},
                    ]
                },
            },
            {"mode": "hil-rand", "options": QUICK, "budget": {"pages": 2}},
        ],
    }
    body.update(over)
    return body


@contextmanager
def admin_client(data_dir: Path, **overrides: Any) -> Iterator[TestClient]:
    with running_client(data_dir, admin_token=ADMIN, **overrides) as client:
        yield client


def make_study(client: TestClient, body: dict[str, Any] | None = None) -> dict[str, Any]:
    r = client.post("/api/studies", json=body or two_conditions(), headers=ADMIN_H)
    assert r.status_code == 201, r.text
    return dict(r.json())


def add_people(client: TestClient, study_id: int, n: int) -> list[dict[str, Any]]:
    r = client.post(f"/api/studies/{study_id}/participants", json={"count": n}, headers=ADMIN_H)
    assert r.status_code == 201, r.text
    return list(r.json())


def begin(client: TestClient, token: str) -> dict[str, Any]:
    """Begin the participant's current condition and report its first generation shown."""
    r = client.post("/api/me/begin", headers=bearer(token))
    assert r.status_code == 200, r.text
    me = r.json()
    sid = me["current"]["session_id"]
    shown = {"kind": "shown", "generation": 0, "tile": None, "detail": {}}
    assert client.post(f"/api/sessions/{sid}/events", json=shown, headers=bearer(token)).is_success
    return dict(client.get("/api/me", headers=bearer(token)).json())

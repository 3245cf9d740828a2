"""The behaviour map of an Automated session after a re-cluster: its archive is the archive's
blocks only (never a re-cluster page), coloured by the clusters of the page shown, and it reads
the same after a restart, and in a session an older version re-clustered."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from swarmatlas.search.random_archive import RANDOM_BLOCK
from tests.api.support import running_client, session_ready, without_suggestions
from tests.store.test_existing_data import REPLACED
from tests.support import wait_for

AUTOMATED = {
    "mode": "automated",
    "source": "random",
    "samples": 300,
    "k": 8,
    "steps": 40,
    "learn_from_labels": True,
}
#: five representatives saved: two labels twice, a third once
LABELS = ((0, "A"), (1, "A"), (2, "B"), (3, "B"), (4, "C"))


def _recluster(client: TestClient, *, read_before: bool) -> tuple[int, dict[str, Any]]:
    """A clustered session, five of its representatives saved, re-clustered once."""
    sid = client.post("/api/sessions", json=AUTOMATED).json()["id"]
    first = wait_for(session_ready(client, sid), timeout=240)
    if read_before:
        assert client.get(f"/api/sessions/{sid}/archive").status_code == 200
    for tile, label in LABELS:
        r = client.post(
            "/api/taxonomies/1/discoveries",
            json={
                "session_id": sid,
                "generation": first["generation"],
                "tile": tile,
                "label": label,
            },
        )
        assert r.status_code == 201, r.text
    r = wait_for(
        lambda: (x := client.post(f"/api/sessions/{sid}/recluster")).status_code == 200 and x
    )
    return sid, r.json()


def _check_map(archive: dict[str, Any], page: dict[str, Any]) -> None:
    """Every archive member once, each with a cluster; the shown tiles carry their GIF."""
    entries = archive["entries"]
    assert archive["total"] == len(entries) == AUTOMATED["samples"]
    assert all(isinstance(e["cluster"], int) for e in entries)
    blocks = -(-AUTOMATED["samples"] // RANDOM_BLOCK)
    assert {e["generation"] for e in entries} == set(range(blocks))  # archive blocks only
    shown = sorted((e["genome"], e["seed"]) for e in entries if "gif_url" in e)
    tiles = sorted((t["genome"], t["seed"]) for t in page["current"]["tiles"])
    assert shown == tiles


@pytest.mark.parametrize("read_before", [False, True])
def test_the_map_reads_after_a_recluster_and_after_a_restart(
    tmp_path: Path, read_before: bool
) -> None:
    with running_client(tmp_path / "data") as client:
        sid, page = _recluster(client, read_before=read_before)
        r = client.get(f"/api/sessions/{sid}/archive")
        assert r.status_code == 200, r.text
        _check_map(r.json(), page)
        again = client.get(f"/api/sessions/{sid}/archive")
        assert again.status_code == 200 and again.json() == r.json()
    with running_client(tmp_path / "data") as client:
        after = client.get(f"/api/sessions/{sid}/archive")
        assert after.status_code == 200, after.text
        assert after.json() == r.json()
        body = client.get(f"/api/sessions/{sid}").json()
        assert body["generation"] == page["generation"]
        assert body["progress"]["generations_done"] == page["progress"]["generations_done"]


def _to_old_format(path: Path, sid: int, blocks: int) -> None:
    """Write a session's records as an older version did: one ``generation_record`` numbering
    for all (representatives 0, block b at b + 1, the re-cluster page after the blocks)."""
    with sqlite3.connect(path) as conn:
        for ddl in REPLACED["generation_record"]:
            conn.execute(ddl)
        rows = conn.execute(
            "SELECT kind, number, payload, created_at FROM session_record WHERE session_id = ?",
            (sid,),
        ).fetchall()
        old = {("representatives", 0): 0, ("representatives", 1): blocks + 1}
        for kind, number, payload, created in rows:
            index = number + 1 if kind == "block" else old[(kind, number)]
            conn.execute(
                'INSERT INTO generation_record (session_id, "index", payload, created_at) '
                "VALUES (?, ?, ?, ?)",
                (sid, index, payload, created),
            )
        conn.execute("DROP TABLE session_record")
        (state,) = conn.execute(
            "SELECT state FROM discovery_session WHERE id = ?", (sid,)
        ).fetchone()
        state = {**json.loads(state), "shown": blocks + 1}
        conn.execute(
            "UPDATE discovery_session SET state = ? WHERE id = ?", (json.dumps(state), sid)
        )


def test_a_session_reclustered_by_an_older_version_shows_the_same(tmp_path: Path) -> None:
    with running_client(tmp_path / "data") as client:
        sid, page = _recluster(client, read_before=False)
        archive = client.get(f"/api/sessions/{sid}/archive").json()
    blocks = -(-AUTOMATED["samples"] // RANDOM_BLOCK)
    _to_old_format(tmp_path / "data" / "swarmatlas.db", sid, blocks)
    with running_client(tmp_path / "data") as client:
        body = client.get(f"/api/sessions/{sid}").json()
        assert body["generation"] == blocks + 1  # the page keeps its number
        assert without_suggestions(body["current"]) == {
            **without_suggestions(page["current"]),
            "index": blocks + 1,
        }
        assert body["learning"] == page["learning"]
        r = client.get(f"/api/sessions/{sid}/archive")
        assert r.status_code == 200, r.text
        assert r.json() == archive

"""Eight clients advancing eight Swarm Chemistry sessions at once against a real server."""

from __future__ import annotations

from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import pytest

from tests.e2e_server.support import Server

pytestmark = pytest.mark.slow


@pytest.fixture
def server(tmp_path: Path) -> Iterator[Server]:
    s = Server(tmp_path / "data", workers=2).start()
    yield s
    s.stop()


def _client_run(url: str, seed: int) -> list[int]:
    statuses = []
    with httpx.Client(base_url=url, timeout=120) as c:
        r = c.post("/api/sessions", json={"mode": "swarm-chemistry", "seed": seed, "steps": 150})
        statuses.append(r.status_code)
        sid = r.json()["id"]
        for i in range(3):
            r = c.post(f"/api/sessions/{sid}/advance", json={"selected": [i, 7 - i]})
            statuses.append(r.status_code)
            urls = [t["gif_url"] for t in r.json()["current"]["tiles"]]
            with ThreadPoolExecutor(max_workers=8) as fetch:  # as a browser loads 8 tiles
                statuses += [g.status_code for g in fetch.map(c.get, urls)]
            saved = c.post(
                "/api/taxonomies/1/discoveries",
                json={"session_id": sid, "generation": i + 1, "tile": 0, "label": f"client {seed}"},
            )
            statuses.append(saved.status_code)
    return statuses


def test_eight_sessions_advancing_at_once_all_succeed(server: Server) -> None:
    with ThreadPoolExecutor(max_workers=8) as ex:
        results = list(ex.map(lambda s: _client_run(server.url, s), range(8)))
    flat = [s for r in results for s in r]
    assert len(flat) == 8 * (1 + 3 * 10)
    assert set(flat) <= {200, 201}, sorted(set(flat))
    discoveries = server.get("/api/taxonomies/1/export?format=json")["discoveries"]
    assert len(discoveries) == 24

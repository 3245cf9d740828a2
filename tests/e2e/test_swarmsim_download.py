"""A saved discovery downloads from the taxonomy screen as its swarmsim world file."""

from __future__ import annotations

import json
import urllib.request
from pathlib import Path
from typing import Any

import pytest

from swarmatlas.swarmsim_export import dump_world, world_config

pytestmark = pytest.mark.e2e

GENOME = [0.0, 0.5, 0.6, -0.1, 0.3, 0.7, 0.6, 0.0, 8 / 24]


def _post(url: str, body: dict[str, Any]) -> Any:
    req = urllib.request.Request(
        url, json.dumps(body).encode(), {"Content-Type": "application/json"}, method="POST"
    )
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


def test_the_swarmsim_link_of_a_discovery_downloads_its_world(page: Any, base_url: str) -> None:
    tax = _post(f"{base_url}/api/taxonomies", {"name": "swarmsim", "labels": ["cycles"]})
    disc = _post(
        f"{base_url}/api/taxonomies/{tax['id']}/discoveries",
        {"genome": GENOME, "seed": 6, "steps": 200, "label": "cycles"},
    )
    page.goto(f"/taxonomy/{tax['id']}")
    card = page.locator(f'article.disc[data-discovery="{disc["id"]}"]')
    link = card.get_by_role("link", name=f"Open discovery {disc['id']} in swarmsim")
    with page.expect_download() as info:
        link.click()
    download = info.value
    assert download.suggested_filename == f"discovery-{disc['id']}-seed6-swarmsim.yaml"
    text = Path(download.path()).read_text(encoding="utf-8")
    assert text == dump_world(world_config(GENOME, 6, n_agents=24, steps=200))

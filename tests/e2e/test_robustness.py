"""A saved discovery's "Robustness" button shows its heat map (conditions x swarm sizes), each
cell naming its runs and 95 % interval on hover; the report is stored on the server."""

from __future__ import annotations

import json
import urllib.request
from typing import Any

import pytest

from swarmatlas.gallery import gallery
from tests.e2e.support import get_json, screenshot
from tests.e2e.test_accessibility import assert_accessible

pytestmark = pytest.mark.e2e


def _post(url: str, body: dict[str, Any]) -> Any:
    req = urllib.request.Request(
        url, data=json.dumps(body).encode(), headers={"content-type": "application/json"}
    )
    with urllib.request.urlopen(req, timeout=30) as resp:
        return json.loads(resp.read())


def test_the_robustness_button_opens_a_heat_map_of_the_saved_discovery(
    page: Any, base_url: str
) -> None:
    tax = _post(f"{base_url}/api/taxonomies", {"name": "Robustness e2e"})["id"]
    ids = {}
    for name in ("Spiral", "Milling"):
        b = next(x for x in gallery() if x.name == name)
        body = {"genome": list(b.genome), "seed": 0, "steps": 400, "label": name}
        ids[name] = _post(f"{base_url}/api/taxonomies/{tax}/discoveries", body)["id"]
    page.goto(f"/taxonomy/{tax}")
    card = page.locator(f'article.disc[data-discovery="{ids["Spiral"]}"]')
    card.get_by_role("button", name=f"Robustness of discovery {ids['Spiral']}").click()
    table = card.get_by_role("table", name=f"Robustness of discovery {ids['Spiral']}")
    table.wait_for(timeout=120_000)
    heads = [t.strip() for t in table.locator("thead th").all_inner_texts()]
    assert heads == ["condition", "N=12", "N=24", "N=48"]
    assert table.locator("tbody tr").count() == 8  # noise x gains x delay of the default grid
    cells = table.locator("td.robustness-cell")
    assert cells.count() == 24
    title = cells.first.get_attribute("title") or ""
    assert "of 10 runs kept the behaviour" in title and "95 % CI" in title
    assert "label model (2 labels)" in card.locator(".robustness-judge").inner_text()
    screenshot(page, "robustness-heat-map")
    assert_accessible(page, "taxonomy with a robustness heat map")
    stored = get_json(f"{base_url}/api/discoveries/{ids['Spiral']}/robustness")
    assert len(stored["conditions"]) == 24 and stored["judge"]["label"] == "Spiral"
    shown = [int(t) for t in cells.all_inner_texts()]
    kept = [round(100 * c["share"]) for c in stored["conditions"]]
    assert sorted(shown) == sorted(kept)

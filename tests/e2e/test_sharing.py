"""Sharing in the browser: a playground link opens the run as it was and follows every edit; a
malformed link names what is wrong; a saved discovery's link; an import shows its lineage."""

from __future__ import annotations

import json
import re
import urllib.request
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, urlsplit

from tests.e2e.support import get_json

LINK = (
    "/playground?model=paper&genome=0.5,-0.7,0.9,-0.5,0.7,1,1,0.5,6/24&seed=5&agents=30&steps=150"
)


def _query(page: Any) -> dict[str, str]:
    return {k: v[0] for k, v in parse_qs(urlsplit(page.url).query).items()}


def _post(url: str, body: dict[str, Any]) -> Any:
    req = urllib.request.Request(
        url, data=json.dumps(body).encode(), headers={"Content-Type": "application/json"}
    )
    with urllib.request.urlopen(req, timeout=30) as res:
        return json.loads(res.read().decode())


def test_a_playground_link_opens_the_same_run_and_edits_replace_the_url(page: Any) -> None:
    page.goto(LINK)
    result = page.locator(".pg-result")
    result.get_by_text("seed 5 · 150 steps").wait_for()
    assert (
        page.get_by_label("Genome").input_value()
        == "[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 6/24]"
    )
    fields = [page.locator(f"#pg-{n}").input_value() for n in ("seed", "agents", "steps")]
    assert fields == ["5", "30", "150"]
    assert "8 type-A (red) and 22 type-B" in page.locator(".gene-group").last.inner_text()
    assert page.get_by_role("alert", name="Problems with the link").count() == 0
    entries = page.evaluate("history.length")
    page.locator("#pg-seed").press_sequentially("12")  # "5" -> "512", one keystroke at a time
    page.wait_for_function("() => location.search.includes('seed=512')")
    page.locator("#gene-8").fill("12")
    page.wait_for_function(
        "() => location.search.includes('genome=0.5,-0.7,0.9,-0.5,0.7,1,1,0.5,12/24')"
    )
    assert page.evaluate("history.length") == entries  # replaced, never pushed
    q = _query(page)
    assert (q["model"], q["seed"], q["agents"], q["steps"]) == ("paper", "512", "30", "150")
    # mid-edit (no valid seed) the URL keeps the last valid run
    page.locator("#pg-seed").fill("")
    page.locator("#pg-steps").fill("160")
    assert _query(page)["steps"] == "150"
    page.locator("#pg-seed").fill("3")
    page.wait_for_function("() => location.search.includes('seed=3&agents=30&steps=160')")
    copy = page.get_by_role("button", name="Copy link")
    assert copy.get_attribute("data-link") == page.url


def test_a_malformed_link_names_each_parameter_and_opens_a_valid_run(page: Any) -> None:
    page.goto("/playground?model=robots&genome=0.5,2&seed=-4&agents=999&steps=150")
    alert = page.get_by_role("alert", name="Problems with the link")
    alert.wait_for()
    text = alert.inner_text()
    assert "model must be one of: paper" in text
    assert "genome is not valid" in text and "exactly 9 genes" in text
    assert 'seed must be an integer in [0, 4294967295], got "-4"' in text
    assert 'agents must be an integer in [2, 200], got "999"; showing agents 24' in text
    # the valid parts are kept, the rest falls back, and the URL says what is shown
    page.wait_for_function("() => location.search.startsWith('?model=paper&genome=0.9,1,0.7')")
    q = _query(page)
    assert (q["seed"], q["agents"], q["steps"]) == ("0", "24", "150")
    assert page.locator("#pg-agents").input_value() == "24"


def test_a_saved_discovery_has_a_link_and_an_import_shows_its_lineage(
    page: Any, base_url: str, tmp_path: Path
) -> None:
    genome = [0.1, -0.35, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 0.3]
    body = {"genome": genome, "seed": 11, "n_agents": 20, "steps": 120, "label": "Flail"}
    saved = _post(f"{base_url}/api/taxonomies/1/discoveries", body)
    page.goto("/taxonomy/1")
    card = page.locator(f'article.disc[data-discovery="{saved["id"]}"]')
    card.wait_for()
    link = card.get_by_role("button", name="Copy link").get_attribute("data-link")
    assert link.startswith(
        f"{base_url}/playground?model=paper&genome=0.1,-0.35,0.7,0.7,0.9,-0.7,1,0.8,0.3&seed=11&agents=20&steps=120"
    )
    card.get_by_role("link", name="Playground").click()
    page.locator(".pg-result").get_by_text("seed 11 · 120 steps").wait_for()
    assert (
        page.get_by_label("Genome").input_value()
        == "[0.1, -0.35, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 0.3]"
    )
    assert page.get_by_role("heading", name="Playground: Flail").count() == 1
    # someone else's export, imported from a file: the new taxonomy says where it came from
    export = get_json(f"{base_url}/api/taxonomies/1/export")
    export["provenance"] = {**export["provenance"], "host": "lab-pc", "taxonomy_name": "Their lab"}
    file = tmp_path / "their-lab.json"
    file.write_text(json.dumps(export))
    page.goto("/taxonomy/1")
    page.get_by_label("Import a taxonomy or discovery file").set_input_files(str(file))
    page.wait_for_url(re.compile(r"/taxonomy/(?!1$)\d+$"))
    page.locator(".toolbar").get_by_text("Imported from “Their lab” (lab-pc").wait_for()
    imported = page.locator("article.disc").first
    assert re.search(rf"Imported from “Their lab”.*#{saved['id']} there", imported.inner_text())

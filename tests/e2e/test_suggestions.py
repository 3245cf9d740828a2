"""Label suggestions in Chromium: the picker opens on the top suggestion; Enter accepts it."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import GIFS_SHOWN

pytestmark = pytest.mark.e2e

GRID = "[data-testid=rand-grid]"


def test_the_picker_opens_on_the_top_suggestion_and_one_key_saves_it(page: Any) -> None:
    page.goto("/hil-rand")
    page.get_by_label("Seed").fill("6")
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill("300")
    page.get_by_role("button", name="Start HIL-Rand session").click()
    page.wait_for_url(re.compile(r"/hil-rand/\d+$"))
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    sid = int(page.url.rsplit("/", 1)[1])

    def suggested() -> Any:
        body = page.request.get(f"/api/sessions/{sid}").json()
        return body["current"]["tiles"][0]["suggestions"]

    for _ in range(300):  # the gallery prior is computed once, right after start-up
        if suggested():
            break
        page.wait_for_timeout(200)
    top = suggested()[0]
    page.reload()  # the screen takes the tiles with their suggestions
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    page.keyboard.press("1")
    dialog = page.get_by_role("dialog", name="Save swarm 1")
    first = dialog.get_by_role("option").first
    assert first.get_attribute("aria-selected") == "true"
    assert first.inner_text().startswith(top["label"])
    assert "%" in first.locator(".suggested").inner_text()
    page.keyboard.press("Enter")
    page.locator(f"{GRID} .tile").nth(0).locator(".badge").filter(has_text=top["label"]).wait_for()
    saved = page.request.get("/api/taxonomies/1").json()["discoveries"]
    assert [(d["session_id"], d["tile"], d["label"]) for d in saved] == [(sid, 0, top["label"])]

"""Swarm Chemistry in Chromium with "Let types be added or removed": a three-types session whose
first Advance (seed 16, swarm 1) gives a four-types generation, each tile's legend showing its
own model's four colours while the session keeps its own."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import GIFS_SHOWN, screenshot

pytestmark = pytest.mark.e2e

GRID = "[data-testid=chem-grid]"
VARY = "Let types be added or removed"


def _legend_colours(scope: Any) -> list[str]:
    return scope.locator("[data-testid=legend] .legend-entry").evaluate_all(
        "els => els.map(e => e.dataset.colour)"
    )


def test_a_three_types_session_that_varies_its_types_shows_a_four_types_generation(
    page: Any,
) -> None:
    models = {m["name"]: m for m in page.request.get("/api/models").json()["models"]}
    page.goto("/swarm-chemistry")
    page.get_by_label("Capability model").select_option("three-types")
    box = page.get_by_label(VARY)
    assert box.is_visible() and not box.is_checked()
    box.check()
    page.get_by_label("Seed").fill("16")
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill("300")
    page.get_by_role("button", name="Start Swarm Chemistry session").click()
    page.wait_for_url(re.compile(r"/swarm-chemistry/\d+$"))
    sid = int(page.url.rsplit("/", 1)[1])
    assert page.request.get(f"/api/sessions/{sid}").json()["params"]["vary_types"] is True
    # a first run under a new model compiles its kernel in the worker: a generous deadline
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8], timeout=300_000)
    three = models["three-types"]["type_colours"]
    assert _legend_colours(page.locator(f"{GRID} .tile").first) == three

    page.get_by_role("button", name="Select swarm 1", exact=True).click()
    page.get_by_role("button", name="Advance", exact=True).click()
    page.wait_for_function(
        "([sel, g]) => document.querySelector(sel)?.dataset.generation === g", arg=[GRID, "1"]
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8], timeout=300_000)
    four = models["four-types"]["type_colours"]
    for i in range(8):
        assert _legend_colours(page.locator(f"{GRID} .tile").nth(i)) == four
    assert _legend_colours(page.locator(".session-head")) == three  # the session's own
    screenshot(page, "chemistry-vary-types")

"""HIL-NS (two generations, save a behaviour, behaviour map) and HIL-Rand (paging) in Chromium."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import GIFS_SHOWN, screenshot

pytestmark = pytest.mark.e2e

ROW = "[data-testid=ns-tiles]"
GRID = "[data-testid=rand-grid]"


def test_hil_ns_two_generations_and_save_a_behaviour(page: Any) -> None:
    page.goto("/hil-ns")
    page.get_by_label("Seed").fill("3")
    page.get_by_label("Population").fill("12")
    page.get_by_label("Generations").fill("3")
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill("300")
    page.get_by_role("button", name="Start HIL-NS session").click()
    page.wait_for_url(re.compile(r"/hil-ns/\d+$"))
    page.wait_for_function(GIFS_SHOWN, arg=[ROW, 3], timeout=90_000)
    assert page.get_by_test_id("generation").inner_text() == "Generation 1 of 3"
    scores = page.locator(f"{ROW} .score").all_inner_texts()
    assert len(scores) == 3 and all(re.fullmatch(r"novelty \d+(\.\d+)?", s) for s in scores)
    novelty = [float(s.split()[1]) for s in scores]
    assert novelty == sorted(novelty, reverse=True)  # the 3 most novel, best first
    first = page.eval_on_selector_all(f"{ROW} figure", "els => els.map(e => e.dataset.key)")
    screenshot(page, "hil-ns-generation-1")

    page.keyboard.press("n")
    page.wait_for_function(
        f"() => document.querySelector('{ROW}')?.dataset.generation === '1'", timeout=90_000
    )
    page.wait_for_function(GIFS_SHOWN, arg=[ROW, 3])
    assert page.get_by_test_id("generation").inner_text() == "Generation 2 of 3"
    second = page.eval_on_selector_all(f"{ROW} figure", "els => els.map(e => e.dataset.key)")
    assert second != first

    page.keyboard.press("2")
    dialog = page.get_by_role("dialog", name="Save behaviour 2")
    dialog.get_by_label("Label").fill("disp")
    assert dialog.get_by_role("option").first.inner_text() == "Dispersal"
    page.keyboard.press("ArrowDown")
    page.keyboard.press("ArrowUp")
    page.keyboard.press("Enter")
    page.locator(f"{ROW} figure").nth(1).locator(".badge").filter(has_text="Dispersal").wait_for()
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()
    # The behaviour map shows every evaluated genome of the finished generations (the search
    # runs 2 ahead, so all 3 x 12), the saved one ringed; a click plays one.
    sid = int(page.url.rsplit("/", 1)[1])
    canvas = page.get_by_role("img", name="Behaviour map of 36 behaviours")
    canvas.wait_for(timeout=90_000)
    archive = page.request.get(f"/api/sessions/{sid}/archive").json()
    assert archive["total"] == len(archive["entries"]) == 36
    assert canvas.get_attribute("data-points") == "36"
    caption = page.locator(".map-caption").inner_text()
    assert "15-d" in caption and "1 saved" in caption and "handcrafted-aware" in caption
    page.evaluate("() => window.swarmatlas.currentView().map.play(0)")
    page.locator(".map-preview img.gif").wait_for()
    screenshot(page, "hil-ns-generation-2")


def test_hil_rand_pages_through_the_150(page: Any) -> None:
    page.goto("/hil-rand")
    page.get_by_label("Seed").fill("2")
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill("300")
    page.get_by_label("Save discoveries into").select_option(label="New taxonomy…")
    page.get_by_label("New taxonomy name").fill("Random study")
    page.get_by_role("button", name="Start HIL-Rand session").click()
    page.wait_for_url(re.compile(r"/hil-rand/\d+$"))
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    assert page.get_by_test_id("page").inner_text() == "Page 1 of 19"
    assert "Swarms 1–8 of 150" in page.locator(".side").inner_text()
    screenshot(page, "hil-rand")
    page.get_by_role("button", name="Next page").click()
    page.wait_for_function(f"() => document.querySelector('{GRID}')?.dataset.page === '1'")
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    assert "Swarms 9–16 of 150" in page.locator(".side").inner_text()
    page.keyboard.press("n")
    page.wait_for_function(f"() => document.querySelector('{GRID}')?.dataset.page === '2'")
    page.keyboard.press("b")
    page.wait_for_function(f"() => document.querySelector('{GRID}')?.dataset.page === '1'")
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    page.get_by_role("button", name="Save swarm 8").click()
    page.get_by_role("dialog").get_by_label("Label").fill("Dispersal")
    page.keyboard.press("Enter")
    page.locator(f"{GRID} .tile").nth(7).locator(".badge").filter(has_text="Dispersal").wait_for()
    # The new taxonomy got the discovery, and its comparison shows this session's count.
    page.get_by_role("navigation", name="Screens").get_by_role("link", name="Taxonomy").click()
    chosen = page.locator("#taxonomy-select option:checked")
    assert chosen.inner_text().startswith("Random study")
    page.locator('.compare-group[aria-label="HIL-Rand sessions"] .bar-value').filter(
        has_text="1"
    ).wait_for()
    page.go_back()
    page.wait_for_function(f"() => document.querySelector('{GRID}')?.dataset.page === '1'")
    # The open session is listed for resuming.
    page.get_by_role("link", name="All sessions").click()
    page.get_by_role("link", name=re.compile(r"Resume session \d+")).first.click()
    page.wait_for_function(f"() => document.querySelector('{GRID}')?.dataset.page === '1'")

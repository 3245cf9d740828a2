"""Guided in Chromium: start from its form, 8 tiles whose reasons show on hover and on focus,
a digit + S saves one with a label, M brings a round near it, N another, B goes back; what the
server recorded is read back through the API."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import GIFS_SHOWN, screenshot

pytestmark = pytest.mark.e2e

GRID = "[data-testid=guided-grid]"
ROUND = "([sel, r]) => document.querySelector(sel)?.dataset.round === r"


def start_session(page: Any, seed: int = 3) -> int:
    """A small Guided session from the start form (a pool of 200 in blocks of 20, short runs)."""
    page.goto("/guided")
    form = page.get_by_role("form", name="Start a Guided session")
    form.get_by_label("Seed").fill(str(seed))
    form.get_by_label("Representation").select_option("handcrafted-aware")
    form.get_by_label("Swarms to explore").fill("200")
    assert not form.get_by_label("Exploration block").is_visible()  # under "More options"
    assert form.get_by_label("Tiles").count() == 0  # the screen is a grid of 8
    form.get_by_text("More options").click()
    form.get_by_label("Exploration block").fill("20")
    form.get_by_label("Steps per run").fill("200")
    form.get_by_role("button", name="Start Guided session").click()
    page.wait_for_url(re.compile(r"/guided/\d+$"))
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8], timeout=120_000)
    return int(page.url.rsplit("/", 1)[1])


def reasons(page: Any) -> list[str]:
    return page.eval_on_selector_all(f"{GRID} .tile", "els => els.map(e => e.dataset.reason)")


def tile_keys(page: Any) -> list[str]:
    return page.eval_on_selector_all(f"{GRID} .tile", "els => els.map(e => e.dataset.key)")


def wait_round(page: Any, r: int) -> None:
    page.wait_for_function(ROUND, arg=[GRID, str(r)], timeout=120_000)
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8], timeout=120_000)


def test_a_round_by_keyboard_save_more_like_this_something_else(page: Any) -> None:
    sid = start_session(page)
    api = f"/api/sessions/{sid}"
    assert page.get_by_test_id("round").inner_text() == "Round 1 of 100"
    explored = page.get_by_test_id("explored").inner_text()
    assert re.fullmatch(r"[\d,]+ of 200 swarms explored", explored)
    assert reasons(page) == ["unexplored"] * 8  # nothing seen or saved yet
    first = tile_keys(page)

    # The reason's sentence shows on hover, and on keyboard focus, and is the button's description.
    tiles = page.locator(f"{GRID} .tile")
    detail = tiles.nth(2).get_by_test_id("reason-detail")
    assert not detail.is_visible()
    tiles.nth(2).hover()
    detail.wait_for(state="visible")
    assert "a region you have not seen" in detail.inner_text()
    assert tiles.nth(2).get_by_test_id("reason").inner_text() == "Unexplored region"
    screenshot(page, "guided-reason-hover")
    page.mouse.move(0, 0)
    detail.wait_for(state="hidden")
    select3 = page.get_by_role("button", name="Select swarm 3", exact=True)
    select3.focus()
    detail.wait_for(state="visible")
    assert select3.get_attribute("aria-describedby") == "guided-why-2"
    select3.blur()

    # S and M need a selected swarm first, and say so.
    page.keyboard.press("s")
    page.get_by_role("alert").filter(has_text="Select a swarm first").wait_for()
    assert page.get_by_role("dialog").count() == 0
    assert page.get_by_role("button", name="More like this").is_disabled()

    page.keyboard.press("4")
    assert page.get_by_role("button", name="Select swarm 4").get_attribute("aria-pressed") == "true"
    page.keyboard.press("s")
    dialog = page.get_by_role("dialog", name="Save swarm 4")
    dialog.get_by_label("Label").fill("Guided Ring")
    dialog.get_by_label("Label").press("Enter")
    page.locator(".toast-success").filter(has_text="Guided Ring").wait_for()
    tiles.nth(3).locator(".badge").filter(has_text="Guided Ring").wait_for()
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()

    # M: the next round looks near swarm 4, and says so on every tile.
    page.keyboard.press("m")
    wait_round(page, 1)
    assert page.get_by_test_id("round").inner_text() == "Round 2 of 100"
    assert reasons(page) == ["near-saved"] * 8
    assert set(tile_keys(page)).isdisjoint(first)
    tiles.nth(0).hover()
    detail = tiles.nth(0).get_by_test_id("reason-detail").inner_text()
    assert "near the swarm you asked more of" in detail
    screenshot(page, "guided-more-like-this")

    # N: something else, a third round; B goes back to the second exactly.
    second = tile_keys(page)
    page.keyboard.press("n")
    wait_round(page, 2)
    assert page.get_by_test_id("round").inner_text() == "Round 3 of 100"
    third = tile_keys(page)
    assert set(third).isdisjoint(second)
    page.keyboard.press("b")
    wait_round(page, 1)
    assert tile_keys(page) == second
    assert page.get_by_role("button", name="More like this").is_disabled()  # not the latest
    page.keyboard.press("n")  # forward again: the same third round, not a new one
    wait_round(page, 2)
    assert tile_keys(page) == third

    # What the server recorded: the discovery, the rounds with their reasons, the actions.
    s = page.request.get(api).json()
    assert (s["generation"], s["progress"]["generations_done"]) == (2, 3)
    taxonomy = page.request.get(f"/api/taxonomies/{s['taxonomy_id']}").json()
    saved = [d for d in taxonomy["discoveries"] if d["label"] == "Guided Ring"]
    assert [(d["session_id"], d["generation"], d["tile"]) for d in saved] == [(sid, 0, 3)]
    events = page.request.get(f"{api}/events/export").json()["events"]
    proposed = [e for e in events if e["kind"] == "proposed"]
    assert [e["generation"] for e in proposed] == [0, 1, 2]
    assert [t["reason"] for t in proposed[1]["detail"]["tiles"]] == ["near-saved"] * 8
    moves = [
        (e["generation"], e["detail"]["action"], e["tile"])
        for e in events
        if e["kind"] == "advanced"
    ]
    assert moves == [(0, "more", 3), (1, "next", None), (1, "next", None)]
    assert [(e["generation"], e["detail"]["to"]) for e in events if e["kind"] == "back"] == [(2, 1)]
    assert [(e["generation"], e["tile"]) for e in events if e["kind"] == "selected"] == [(0, 3)]
    assert sorted({e["generation"] for e in events if e["kind"] == "shown"}) == [0, 1, 2]


def test_clicks_select_and_save_from_the_tile(page: Any) -> None:
    start_session(page, seed=8)
    page.get_by_role("button", name="Select swarm 2", exact=True).click()
    page.get_by_role("button", name="Select swarm 6", exact=True).click()  # replaces swarm 2
    pressed = page.eval_on_selector_all(
        f"{GRID} .tile-select", "els => els.map(e => e.getAttribute('aria-pressed'))"
    )
    assert pressed == ["false"] * 5 + ["true"] + ["false"] * 2
    assert page.get_by_text("Selected: swarm 6").is_visible()
    page.get_by_role("button", name="Save swarm 1", exact=True).click()
    dialog = page.get_by_role("dialog", name="Save swarm 1")
    # "Random" (uninteresting) is a label like any other: a click on it saves
    dialog.get_by_label("Label").fill("Rand")
    dialog.get_by_role("option").filter(has_text=re.compile(r"^\s*Random\s*$")).click()
    page.locator(".toast-success").filter(has_text="Random").wait_for()
    page.locator(f"{GRID} .tile").nth(0).locator(".badge").filter(has_text="Random").wait_for()
    page.get_by_role("button", name="Something else").click()
    wait_round(page, 1)
    assert page.get_by_test_id("round").inner_text() == "Round 2 of 100"

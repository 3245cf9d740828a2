"""Swarm Chemistry in Chromium: select, refuse a third, Advance, 8 new GIFs, Back, save, find
the discovery on the Taxonomy screen and in the JSON export; keyboard; live reconnect."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import GIFS_SHOWN, VIEWPORT, screenshot

pytestmark = pytest.mark.e2e

GRID = "[data-testid=chem-grid]"
SHOWN = "([sel, g]) => document.querySelector(sel)?.dataset.generation === g"


def start_session(page: Any, seed: int = 5, steps: int = 300) -> int:
    page.goto("/swarm-chemistry")
    page.get_by_label("Seed").fill(str(seed))
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill(str(steps))
    page.get_by_role("button", name="Start Swarm Chemistry session").click()
    page.wait_for_url(re.compile(r"/swarm-chemistry/\d+$"))
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    return int(page.url.rsplit("/", 1)[1])


def tile_keys(page: Any) -> list[str]:
    return page.eval_on_selector_all(f"{GRID} .tile", "els => els.map(e => e.dataset.key)")


def generation(page: Any) -> str:
    return page.locator(GRID).get_attribute("data-generation")


def select(page: Any, n: int) -> Any:
    return page.get_by_role("button", name=f"Select swarm {n}", exact=True)


def test_select_advance_back_save_and_find_it_in_the_taxonomy(page: Any) -> None:
    sid = start_session(page)
    first = tile_keys(page)
    assert len(set(first)) == 8
    advance = page.get_by_role("button", name="Advance", exact=True)
    assert advance.is_disabled()
    assert page.get_by_role("button", name="Back", exact=True).is_disabled()

    select(page, 2).click()
    select(page, 5).click()
    assert select(page, 2).get_attribute("aria-pressed") == "true"
    assert select(page, 5).get_attribute("aria-pressed") == "true"
    assert advance.is_enabled()
    select(page, 7).click()  # a third is refused, visibly
    assert select(page, 7).get_attribute("aria-pressed") == "false"
    message = page.get_by_role("alert").filter(has_text="At most 2 swarms")
    assert message.is_visible()
    screenshot(page, "chemistry-selected")

    start_gen = generation(page)
    advance.click()
    page.wait_for_function(
        f"() => document.querySelector('{GRID}')?.dataset.generation !== '{start_gen}'"
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    second = tile_keys(page)
    assert second != first
    # Two parents: 5 offspring, the two parents (same genome and seed), 1 random.
    assert second[5:7] == [first[1], first[4]]
    assert page.get_by_test_id("generation").inner_text() == "Generation 2"
    history = page.get_by_role("list", name="History of generations")
    assert history.get_by_role("button").count() == 2
    assert not page.get_by_role("alert").filter(has_text="At most 2 swarms").is_visible()
    screenshot(page, "chemistry-advanced")

    page.get_by_role("button", name="Back", exact=True).click()
    page.wait_for_function(
        f"() => document.querySelector('{GRID}')?.dataset.generation === '{start_gen}'"
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    assert tile_keys(page) == first  # Back restores the generation exactly

    page.get_by_role("button", name="Save swarm 3").click()
    dialog = page.get_by_role("dialog", name="Save swarm 3")
    dialog.get_by_label("Label").fill("Zig Zag")
    assert dialog.get_by_role("option").last.inner_text() == "New label “Zig Zag”"
    dialog.get_by_label("Note").fill("looks like a zig-zag")
    screenshot(page, "label-picker")
    dialog.get_by_label("Label").press("Enter")
    page.locator(".toast-success").filter(has_text="Zig Zag").wait_for()
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()

    page.get_by_role("navigation", name="Screens").get_by_role("link", name="Taxonomy").click()
    group = page.locator('section.label-group[data-label="Zig Zag"]')
    group.wait_for()
    text = group.inner_text()
    assert f"Swarm Chemistry session {sid}, generation 1, swarm 3" in text
    assert page.locator('section.label-group[data-label="Zig Zag"] textarea').input_value() == (
        "looks like a zig-zag"
    )
    page.wait_for_function(
        "() => [...document.querySelectorAll('.disc img.gif')]"
        ".every(i => i.complete && i.naturalWidth > 0)"
    )
    screenshot(page, "taxonomy")

    href = page.get_by_role("link", name="Export JSON").get_attribute("href")
    export = page.request.get(href).json()
    saved = [d for d in export["discoveries"] if d["label"] == "Zig Zag"]
    assert len(saved) == 1
    assert saved[0]["session_id"] == sid and saved[0]["tile"] == 2
    csv = page.request.get(page.get_by_role("link", name="Export CSV").get_attribute("href"))
    assert "Zig Zag" in csv.text()


def test_keyboard_toggles_advances_skips_and_goes_back(page: Any) -> None:
    start_session(page, seed=11)
    first = generation(page)
    page.keyboard.press("1")
    page.keyboard.press("4")
    assert select(page, 1).get_attribute("aria-pressed") == "true"
    page.keyboard.press("4")
    assert select(page, 4).get_attribute("aria-pressed") == "false"
    page.keyboard.press("Enter")  # one tile: 6 mutants, the parent, 1 random
    page.wait_for_function(
        f"() => document.querySelector('{GRID}')?.dataset.generation !== '{first}'"
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    advanced = generation(page)
    page.keyboard.press("k")
    page.wait_for_function(
        f"() => !['{first}', '{advanced}'].includes("
        f"document.querySelector('{GRID}')?.dataset.generation)"
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    assert page.get_by_test_id("generation").inner_text() == "Generation 3"
    page.keyboard.press("b")
    page.wait_for_function(
        f"() => document.querySelector('{GRID}')?.dataset.generation === '{advanced}'"
    )
    # Back then Advance branches: the tree holds 4 generations, two children under generation 2.
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    page.keyboard.press("2")
    page.keyboard.press("Enter")
    page.wait_for_function("() => document.querySelectorAll('ol.history li').length === 4")
    rows = page.locator("ol.history li")
    depths = [r.get_attribute("style") for r in rows.all()]
    assert depths == ["--depth:0", "--depth:1", "--depth:2", "--depth:2"]
    # Clicking the first generation in the history returns to it.
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    page.locator("ol.history button").first.click()
    page.wait_for_function(
        f"() => document.querySelector('{GRID}')?.dataset.generation === '{first}'"
    )
    page.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
    assert page.get_by_test_id("generation").inner_text() == "Generation 1"
    screenshot(page, "chemistry-history")


def test_live_connection_reconnects_by_itself(page: Any) -> None:
    start_session(page, seed=12)
    status = page.locator(".session-head .conn")
    status.filter(has_text="live").wait_for()
    page.evaluate("() => window.swarmatlas.currentView().link.dropConnection()")
    page.wait_for_function(
        "() => document.querySelector('.session-head .conn').textContent !== 'live'", polling=20
    )
    status.filter(has_text="live").wait_for(timeout=15_000)


def test_history_comes_from_the_server_after_a_reload_in_a_fresh_browser(
    page: Any, browser: Any, base_url: str
) -> None:
    sid = start_session(page, seed=21)
    api = f"/api/sessions/{sid}"
    # 0 -advance-> 1 -skip-> 2; Back to 1; 1 -advance-> 3 (shown): made by another client
    for path, body in [("advance", {"selected": [0]}), ("skip", None), ("back", None)]:
        assert page.request.post(f"{api}/{path}", data=body).ok
    assert page.request.post(f"{api}/advance", data={"selected": [1, 2]}).ok

    fresh = browser.new_context(viewport=VIEWPORT, base_url=base_url)  # no localStorage
    try:
        other = fresh.new_page()
        errors: list[str] = []
        other.on("pageerror", lambda e: errors.append(str(e)))
        other.goto(f"/swarm-chemistry/{sid}")
        other.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
        other.wait_for_function("() => document.querySelectorAll('ol.history li').length === 4")
        assert other.get_by_test_id("generation").inner_text() == "Generation 3"
        rows = other.locator("ol.history li")
        assert [r.get_attribute("style") for r in rows.all()] == [
            "--depth:0",
            "--depth:1",
            "--depth:2",
            "--depth:2",
        ]
        labels = other.locator("ol.history .history-gen").all_inner_texts()
        assert labels == ["Generation 1", "Generation 2", "Generation 3", "Generation 3"]
        buttons = other.locator("ol.history button")
        assert [b.is_enabled() for b in buttons.all()] == [True, True, True, False]
        screenshot(other, "chemistry-history-reload")
        # node 2 is on the other branch: no chain of Backs reaches it, goto does
        other.locator("ol.history button[data-node='2']").click()
        other.wait_for_function(SHOWN, arg=[GRID, "2"])
        other.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
        assert other.get_by_test_id("generation").inner_text() == "Generation 3"
        assert "8 new random swarms" in other.locator("ol.history .current").inner_text()
        other.locator("ol.history button[data-node='0']").click()
        other.wait_for_function(SHOWN, arg=[GRID, "0"])
        other.wait_for_function(GIFS_SHOWN, arg=[GRID, 8])
        assert other.get_by_test_id("generation").inner_text() == "Generation 1"
        assert other.get_by_role("button", name="Back", exact=True).is_disabled()
        events = other.request.get(f"{api}/events/export").json()["events"]
        assert [(e["generation"], e["detail"]["to"]) for e in events if e["kind"] == "goto"] == [
            (3, 2),
            (2, 0),
        ]
        assert not errors, errors
    finally:
        fresh.close()

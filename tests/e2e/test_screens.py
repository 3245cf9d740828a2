"""The app shell, the start screens with the paper's defaults, gallery -> playground, errors."""

from __future__ import annotations

import re
from typing import Any

import pytest
from playwright.sync_api import expect

from tests.e2e.support import screenshot

pytestmark = pytest.mark.e2e

NAV = [
    "HIL-NS",
    "Swarm Chemistry",
    "HIL-Rand",
    "Automated",
    "Guided",
    "Taxonomy",
    "Gallery",
    "Playground",
    "Studies",
]


def test_navigation_bar_names_every_screen_and_each_opens(page: Any) -> None:
    page.goto("/")
    nav = page.get_by_role("navigation", name="Screens")
    nav.get_by_role("link").first.wait_for()  # the app asks /api/auth before it draws the nav
    names = [a.inner_text().strip() for a in nav.get_by_role("link").all()]
    assert names == NAV
    for name in NAV:
        nav.get_by_role("link", name=name, exact=True).click()
        link = nav.get_by_role("link", name=name, exact=True)
        assert link.get_attribute("aria-current") == "page"
        page.wait_for_load_state("networkidle")
        if name in ("Gallery", "Taxonomy", "Playground"):
            continue  # screenshotted by their own tests
        screenshot(page, f"start-{name.lower().replace(' ', '-')}")


def test_start_forms_show_the_papers_defaults(page: Any) -> None:
    page.goto("/hil-ns")
    assert page.get_by_label("Population").input_value() == "100"
    assert page.get_by_label("Generations").input_value() == "50"
    assert page.get_by_label("Representation").input_value() == "handcrafted-aware"
    page.goto("/hil-rand")
    assert page.get_by_label("Swarms").input_value() == "150"
    page.goto("/automated")
    assert page.get_by_label("Clusters (k)").input_value() == "20"
    assert page.get_by_label("Archive size").input_value() == "5000"
    assert page.get_by_label("Clustering").input_value() == "kmedoids"
    page.goto("/swarm-chemistry")
    page.get_by_text("More options").click()
    assert page.get_by_label("Agents").input_value() == "24"
    assert page.get_by_label("Steps per run").input_value() == "1200"
    page.goto("/guided")
    assert page.get_by_label("Swarms to explore").input_value() == "30000"
    assert page.get_by_label("Rounds", exact=True).input_value() == "100"
    assert page.get_by_label("Representation").input_value() == "ssl-aware"
    page.get_by_text("More options").click()
    assert page.get_by_label("Exploration block").input_value() == "500"
    assert page.get_by_label("How rounds are chosen").input_value() == "typical"


def test_start_forms_offer_the_servers_representations(page: Any) -> None:
    options = page.request.get("/api/options").json()
    page.goto("/hil-ns")
    select = page.get_by_label("Representation")
    select.wait_for()
    got = select.locator("option").evaluate_all("os => os.map(o => [o.value, o.disabled, o.title])")
    assert [(v, d) for v, d, _ in got] == [
        (r["name"], not r["available"]) for r in options["representations"]
    ]
    for (_, _, title), rep in zip(got, options["representations"], strict=True):
        assert title == (rep["reason"] or "")  # the reason shows on hover
    page.goto("/automated")
    page.get_by_label("Clustering").wait_for()  # the form appears once the options arrive
    methods = (
        page.get_by_label("Clustering").locator("option").evaluate_all("os => os.map(o => o.value)")
    )
    assert methods == options["clustering_methods"]
    assert page.get_by_label("Clusters (k)").get_attribute("max") == str(options["limits"]["k"][1])


def test_gallery_lists_23_behaviours_and_opens_one_in_the_playground(page: Any) -> None:
    page.goto("/gallery")
    cards = page.locator("article.card")
    cards.first.wait_for()
    assert cards.count() == 23
    eye = page.get_by_role("article", name="Eye")
    assert "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]" in eye.inner_text()
    page.wait_for_function(
        "() => [...document.querySelectorAll('article.card img.gif')].slice(0, 4)"
        ".every(i => i.complete && i.naturalWidth > 0)"
    )
    screenshot(page, "gallery")
    eye.get_by_role("link", name="Open Eye in playground").click()
    page.wait_for_url(re.compile(r"/playground\?(model=paper&)?genome="))
    assert (
        page.get_by_label("Genome").input_value()
        == "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]"
    )
    assert page.locator("#pg-seed").input_value() == "1"
    # The link simulates at once: GIF and behaviour vectors appear.
    page.locator(".pg-result img.gif").wait_for()
    page.wait_for_function(
        "() => { const i = document.querySelector('.pg-result img.gif');"
        " return i && i.complete && i.naturalWidth > 0; }"
    )
    rows = page.get_by_role("table", name="Behaviour vectors").locator("tbody tr")
    assert rows.count() == 5
    assert rows.first.inner_text().startswith("speed")
    screenshot(page, "playground")


def test_playground_reads_the_papers_notation_and_names_bad_genes(page: Any) -> None:
    page.goto("/playground")
    field = page.get_by_label("Genome")
    field.fill("[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 6/24]")
    assert page.locator("#gene-1").input_value() == "-0.7"
    assert page.locator("#gene-8").input_value() == "6"
    # the sentence follows the edit once the page has re-read the genome: wait for it
    expect(page.locator(".gene-group").last).to_contain_text("6 type-A (red) and 18 type-B")
    field.fill("[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 1.5, 6/24]")
    assert field.get_attribute("aria-invalid") == "true"
    error = page.locator(".field-error").inner_text()
    assert "gene 7 (vB_r1) is a wheel velocity in [-1, 1]" in error
    # Moving a slider rewrites the text in the paper's notation.
    page.locator("#gene-8").fill("12")
    assert field.input_value().endswith("12/24]")
    assert field.get_attribute("aria-invalid") is None


def test_server_errors_are_shown_as_sentences(page: Any) -> None:
    page.goto("/playground")
    page.locator("#pg-steps").fill("0")
    page.get_by_role("button", name="Simulate").click()
    alert = page.locator(".toast-error")
    alert.wait_for()
    assert re.search(r"steps.*greater than or equal to 1", alert.inner_text())
    # The button is usable again after the failed request.
    assert page.get_by_role("button", name="Simulate").is_enabled()


def test_saving_from_the_playground_lands_in_the_taxonomy(page: Any) -> None:
    page.goto("/playground?genome=[0.0,0.5,0.6,-0.1,0.3,0.7,0.6,0.0,8/24]&seed=4&steps=300")
    page.locator(".pg-result img.gif").wait_for()
    page.get_by_role("button", name="Save to taxonomy").click()
    dialog = page.get_by_role("dialog")
    dialog.get_by_label("Label").fill("nested")
    options = dialog.get_by_role("option")
    assert options.first.inner_text() == "Nested Cycles"
    page.keyboard.press("Enter")
    page.locator(".toast-success").wait_for()
    page.get_by_role("navigation", name="Screens").get_by_role("link", name="Taxonomy").click()
    group = page.locator('section.label-group[data-label="Nested Cycles"]')
    group.wait_for()
    assert "seed 4" in group.inner_text()
    assert "Playground" in group.inner_text()

"""The gallery screen's model picker: the three-types gallery in a real browser."""

from __future__ import annotations

from typing import Any

import pytest

import tests.e2e.test_accessibility as a11y  # its helpers (axe), not its tests
from swarmatlas.gallery import model_gallery
from tests.e2e.support import screenshot

pytestmark = pytest.mark.e2e


def test_the_gallery_picks_a_model_and_shows_its_behaviours(page: Any) -> None:
    page.goto("/gallery")
    page.locator("article.card").first.wait_for()
    assert page.locator("article.card").count() == 23
    page.get_by_label("Gallery model").select_option("three-types")
    page.locator("article.card[data-model='three-types']").first.wait_for()
    cards = page.locator("article.card[data-model='three-types']")
    assert cards.count() == len(model_gallery("three-types"))
    enclosure = page.get_by_role("article", name="Enclosure")
    assert "4/24, 0.5]" in enclosure.inner_text() and "Seed 1001145" in enclosure.inner_text()
    page.wait_for_function(
        "() => { const i = document.querySelector(\"article[data-slug='enclosure'] img.gif\");"
        " return i && i.complete && i.naturalWidth === 240; }"
    )
    screenshot(page, "gallery-three-types")
    a11y.wait_drawn(page)
    a11y.assert_accessible(page, "three-types gallery")
    link = enclosure.get_by_role("link", name="Open Enclosure in playground")
    assert "model=three-types" in (link.get_attribute("href") or "")
    page.get_by_label("Gallery model").select_option("paper")
    page.get_by_role("article", name="Eye").wait_for()
    assert page.locator("article.card").count() == 23

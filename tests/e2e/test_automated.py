"""Automated discovery in Chromium: a small random archive, clustered, representatives labelled."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.e2e.support import screenshot

pytestmark = [pytest.mark.e2e, pytest.mark.slow]


def test_label_the_cluster_representatives_one_by_one(page: Any) -> None:
    page.goto("/automated")
    page.get_by_label("Archive", exact=True).select_option("random")
    page.get_by_label("Clusters (k)").fill("4")
    page.get_by_label("Archive size").fill("40")
    page.get_by_text("More options").click()
    page.get_by_label("Steps per run").fill("200")
    page.get_by_role("button", name="Start Automated session").click()
    page.wait_for_url(re.compile(r"/automated/\d+$"))
    title = page.get_by_test_id("cluster-title")
    title.wait_for(timeout=120_000)
    assert title.inner_text() == "Cluster 1 of 4"
    assert page.get_by_role("region", name="Behaviour map").is_visible()
    # the whole clustered archive is on the map, coloured by cluster
    page.get_by_role("img", name="Behaviour map of 40 behaviours").wait_for()
    assert "coloured by cluster" in page.locator(".map-caption").inner_text()
    screenshot(page, "automated")
    page.keyboard.press("Enter")
    page.get_by_role("dialog").get_by_label("Label").fill("Aggregation")
    page.keyboard.press("Enter")
    # After saving, the next unlabelled representative is shown.
    page.get_by_test_id("cluster-title").filter(has_text="Cluster 2 of 4").wait_for()
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()
    page.keyboard.press("ArrowLeft")
    page.get_by_test_id("cluster-title").filter(has_text="Cluster 1 of 4").wait_for()
    assert "✓ Aggregation" in page.locator(".auto-info").inner_text()

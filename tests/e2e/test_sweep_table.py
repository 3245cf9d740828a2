"""Table I on the Taxonomy screen: a quick automated sweep, one representative labelled, the
table cell updated."""

from __future__ import annotations

import re
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.e2e.support import ROOT, ensure_frontend_built, running_server, screenshot

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

CELL = "td[data-cell='novelty-agnostic/handcrafted-kmedoids']"


def run_quick_sweep(out: Path, data: Path) -> None:
    """``swarmatlas experiment automated --quick`` for the hand-crafted pair, seed 0 (~10 s)."""
    cmd = [
        sys.executable,
        "-m",
        "swarmatlas.cli",
        "experiment",
        "automated",
        "--quick",
        "--out",
        str(out),
        "--data-dir",
        str(data),
        "--representations",
        "handcrafted,handcrafted-aware",
        "--seeds",
        "0",
        "--no-progress",
    ]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A server on a data folder the sweep filled before it started."""
    ensure_frontend_built()
    tmp = tmp_path_factory.mktemp("sweep")
    run_quick_sweep(tmp / "results", tmp / "data")
    with running_server(tmp / "data", workers=1, log=tmp / "server.log") as base:
        yield base


def test_labelling_a_sweep_session_fills_its_table_cell(page: Any) -> None:
    page.goto("/taxonomy")
    panel = page.get_by_test_id("sweep-table")
    panel.wait_for()
    assert panel.get_attribute("open") is not None  # a sweep exists: shown open
    table = page.get_by_role("table", name="Table I: automated discovery")
    head = table.locator("thead").inner_text()
    for title in ("Hand-Crafted Features", "Learned Embedding", "Pretrained ResNet18"):
        assert title in head
    assert head.count("k-Medoids") == 3 and head.count("Spectral") == 3
    rows = table.locator("tbody th").all_inner_texts()
    assert rows == ["Agnostic NS", "Aware NS", "Agnostic Random", "Aware Random"]
    cell = page.locator(CELL)
    assert cell.locator(".sweep-value").inner_text() == "—"
    assert cell.locator(".sweep-hint").inner_text() == "0/1 labelled"
    # the learned and ResNet columns were not run: a dash and no hint
    learned = page.locator("td[data-cell='random-aware/learned-spectral']")
    assert learned.inner_text().strip() == "—"

    cell.locator("a.sweep-link").click()
    page.wait_for_url(re.compile(r"/automated/\d+$"))
    page.get_by_test_id("cluster-title").filter(has_text="Cluster 1 of 20").wait_for()
    page.keyboard.press("Enter")
    page.get_by_role("dialog").get_by_label("Label").fill("Aggregation")
    page.keyboard.press("Enter")
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()

    page.goto("/taxonomy")
    cell = page.locator(CELL)
    cell.locator(".sweep-hint").filter(has_text="1/1 labelled").wait_for()
    assert cell.locator(".sweep-value").inner_text() == "1.00 ± 0.00"
    # the other cells did not move
    other = page.locator("td[data-cell='novelty-aware/handcrafted-kmedoids']")
    assert other.locator(".sweep-hint").inner_text() == "0/1 labelled"
    # the label went into the sweep's taxonomy, exactly as typed
    page.get_by_label("Taxonomy", exact=True).select_option(label="Automated sweep (Table I) (1)")
    page.locator("section.label-group[data-label='Aggregation']").wait_for()
    page.locator(CELL).scroll_into_view_if_needed()
    screenshot(page, "sweep-table")

"""The report folder ``swarmatlas report`` writes opens in Chromium from file:// with no server
and no network: every GIF loads, every discovery shows its label, genome and link."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from sqlmodel import Session

from swarmatlas.cli import main
from swarmatlas.genome import format_genome
from swarmatlas.store import taxonomies as repo
from swarmatlas.store.db import init_db, make_engine

RUNS = (
    ("Eye", [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24], 0),
    ("Snake", [0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 6 / 24], 3),
    ("", [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5], 5),
)


def _report(tmp_path: Path) -> Path:
    data = tmp_path / "data"
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    init_db(engine)
    with Session(engine) as db:
        tax = repo.create_taxonomy(db, name="Shapes <to share>", labels=["Eye", "Snake"])
        for label, genome, seed in RUNS:
            repo.create_discovery(
                db, taxonomy_id=tax.id or 0, genome=genome, seed=seed, n_agents=16, steps=80,
                label=label,
            )  # fmt: skip
    engine.dispose()
    out = tmp_path / "report folder"  # a space: the page's links must still resolve
    args = ["report", "1", "--out", str(out), "--data-dir", str(data)]
    assert main([*args, "--link-base", "https://atlas.example.org"]) == 0
    return out


def test_the_report_opens_from_disk_with_every_picture_genome_and_label(
    browser: Any, tmp_path: Path
) -> None:
    out = _report(tmp_path)
    context = browser.new_context()
    requested: list[str] = []

    def only_files(route: Any) -> None:
        requested.append(route.request.url)
        if route.request.url.startswith("file://"):
            route.continue_()
        else:
            route.abort()

    context.route("**/*", only_files)
    page = context.new_page()
    page.goto((out / "index.html").as_uri())
    page.wait_for_function(
        "() => [...document.images].length === 3 && [...document.images].every(i => i.complete)"
    )
    widths = page.evaluate("[...document.images].map(i => i.naturalWidth)")
    assert len(widths) == 3 and all(w > 0 for w in widths), widths
    assert [u for u in requested if not u.startswith("file://")] == []
    text = page.locator("body").inner_text()
    assert "Shapes <to share>" in text
    for label, genome, seed in RUNS:
        card = page.locator("figure", has_text=format_genome(genome))
        assert card.count() == 1
        assert card.locator(".label").inner_text() == (label or "(unlabelled)")
        assert f"seed {seed} · 16 agents · 80 steps" in card.inner_text()
        href = card.get_by_role("link", name="Open in the playground").get_attribute("href")
        assert href.startswith("https://atlas.example.org/playground?model=paper&genome=")
        assert f"&seed={seed}&agents=16&steps=80" in href
    # the relative links resolve inside the folder
    genome_file = page.get_by_role("link", name="genome file").first.get_attribute("href")
    assert json.loads((out / genome_file).read_text())["n_agents"] == 16
    assert page.get_by_role("link", name="taxonomy.json").get_attribute("href") == "taxonomy.json"
    context.close()

"""Exports in the browser: an MP4 downloaded from the playground, a discovery's robot export."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

import pytest

pytestmark = pytest.mark.e2e

GENOME = "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]"


def test_the_playground_downloads_an_mp4_of_the_run(page: Any, tmp_path: Path) -> None:
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    page.goto(f"/playground?genome={GENOME}&seed=1&steps=100")
    page.locator(".pg-result img.gif").wait_for()
    link = page.get_by_role("link", name="Download GIF")
    assert "format=gif" in (link.get_attribute("href") or "")
    page.get_by_label("Animation format").select_option("mp4")
    page.get_by_label("Size in pixels").fill("201")
    page.get_by_role("alert").filter(has_text="even").wait_for()  # odd sizes are refused
    page.get_by_label("Size in pixels").fill("200")
    page.get_by_label("Frame rate (frames per second)").fill("20")
    with page.expect_download() as info:
        page.get_by_role("link", name="Download MP4").click()
    out = tmp_path / "run.mp4"
    info.value.save_as(out)
    reader = ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (200, 200) and "h264" in meta["codec"]
    assert sum(1 for _ in reader) == 11 + 20  # ticks 0, 10, ..., 100, then 1 s at 20 fps


def test_a_saved_discovery_exports_its_controllers_for_a_robot(page: Any, tmp_path: Path) -> None:
    tax = page.request.get("/api/taxonomies").json()[0]["id"]
    genome = [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24]
    r = page.request.post(
        f"/api/taxonomies/{tax}/discoveries",
        data={"genome": genome, "seed": 1, "steps": 100, "label": "Eye"},
    )
    assert r.ok, r.text()
    disc = r.json()["id"]
    page.goto(f"/taxonomy/{tax}")
    card = page.locator(f'article[data-discovery="{disc}"]')
    card.locator("summary", has_text="Robot export").click()
    card.get_by_role("button", name="Check").click()
    table = card.get_by_role("table", name="Controllers on the robot")
    table.wait_for()
    assert table.locator("tbody tr").count() == 4
    card.get_by_label("Dead zone (rad/s)").fill("100")
    card.get_by_role("button", name="Check").click()
    card.get_by_role("alert").filter(has_text="dead_zone").wait_for()
    card.get_by_label("Dead zone (rad/s)").fill("")
    with page.expect_download() as info:
        card.get_by_role("link", name="Controllers CSV").click()
    out = tmp_path / "controllers.csv"
    info.value.save_as(out)
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["type"] + r["sensor"] for r in rows] == ["A0", "A1", "B0", "B1"]

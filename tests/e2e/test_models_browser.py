"""Capability models in Chromium: a ``three-types`` HIL-NS session started from the form shows
three colours (in the tile's picture and its legend), saves a discovery, and its export names
the model."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path
from typing import Any

import pytest
from PIL import Image

from tests.e2e.support import GIFS_SHOWN, screenshot

pytestmark = pytest.mark.e2e

ROW = "[data-testid=ns-tiles]"
MODEL = "three-types"


def _require_models(page: Any) -> dict[str, Any]:
    """GET /api/models (the API layer's): a server without it fails the test."""
    answer = page.request.get("/api/models")
    assert answer.ok, f"GET /api/models: {answer.status} {answer.text()}"
    models: dict[str, Any] = answer.json()
    by_name = {m["name"]: m for m in models["models"]}
    assert MODEL in by_name, f"the server lists no {MODEL} model: {sorted(by_name)}"
    return by_name[MODEL]


def _colour_pixels(png: bytes, colours: list[str], tolerance: int = 24) -> list[int]:
    """How many pixels of the picture lie within ``tolerance`` (per channel) of each colour."""
    image = Image.open(io.BytesIO(png)).convert("RGB")
    targets = [tuple(int(c[i : i + 2], 16) for i in (1, 3, 5)) for c in colours]
    counts = [0] * len(colours)
    found: list[Any] = image.getcolors(maxcolors=1 << 20) or []
    for n, pixel in found:
        for k, t in enumerate(targets):
            if all(abs(pixel[c] - t[c]) <= tolerance for c in range(3)):
                counts[k] += n
    return counts


def _legend_colours(scope: Any) -> list[str]:
    return scope.locator("[data-testid=legend] .legend-entry").evaluate_all(
        "els => els.map(e => e.dataset.colour)"
    )


def _start_three_types_session(page: Any, model: dict[str, Any]) -> int:
    page.goto("/hil-ns")
    picker = page.get_by_label("Capability model")
    picker.select_option(MODEL)
    # the picker's own legend names the model's three types before anything runs
    form_legend = page.get_by_test_id("model-picker")
    assert _legend_colours(form_legend) == model["type_colours"]
    page.get_by_label("Seed").fill("3")
    page.get_by_label("Population").fill("6")
    page.get_by_label("Generations").fill("2")
    page.get_by_text("More options").click()
    assert page.locator("#hil-ns-n_agents").count() == 0  # the model fixes N
    page.get_by_label("Steps per run").fill("300")
    page.get_by_role("button", name="Start HIL-NS session").click()
    page.wait_for_url(re.compile(r"/hil-ns/\d+$"))
    return int(page.url.rsplit("/", 1)[1])


def test_a_three_types_session_shows_three_colours_and_its_export_names_the_model(
    page: Any, tmp_path: Path
) -> None:
    model = _require_models(page)
    colours = model["type_colours"]
    assert len(set(colours)) == 3
    sid = _start_three_types_session(page, model)
    session = page.request.get(f"/api/sessions/{sid}").json()
    assert session["model"]["name"] == MODEL
    assert session["params"].get("model") == MODEL

    # a first run under a new model compiles its kernel in the worker: a generous deadline
    page.wait_for_function(GIFS_SHOWN, arg=[ROW, 3], timeout=300_000)
    tile = page.locator(f"{ROW} figure").first
    # the legend on the tile: three types, three colours, counts adding up to the model's N
    entries = tile.locator("[data-testid=legend] .legend-entry")
    assert entries.count() == 3
    assert _legend_colours(tile) == colours
    counts = [int(re.sub(r"\D", "", t)) for t in entries.all_inner_texts()]
    assert sum(counts) == model["n_agents"] and min(counts) >= 1
    assert _legend_colours(page.locator(".session-head")) == colours
    # the tile's picture itself shows the three colours
    shown = page.request.get(f"/api/sessions/{sid}").json()["current"]["tiles"][0]
    png = page.request.get(shown["png_url"])
    assert png.ok, png.status
    assert all(n > 0 for n in _colour_pixels(png.body(), colours)), colours
    screenshot(page, "models-three-types-hil-ns")

    page.keyboard.press("1")
    dialog = page.get_by_role("dialog", name="Save behaviour 1")
    dialog.get_by_label("Label").fill("Three-way split")
    page.keyboard.press("Enter")
    page.get_by_test_id("discovery-count").filter(has_text="1 distinct behaviour").wait_for()

    tax = page.request.get(f"/api/taxonomies/{session['taxonomy_id']}").json()
    (disc,) = [d for d in tax["discoveries"] if d["session_id"] == sid]
    assert disc["model"]["name"] == MODEL and len(disc["genome"]) == model["genome_length"]

    # the discovery on the Taxonomy screen: its legend, and its file names the model
    page.goto(f"/taxonomy/{session['taxonomy_id']}")
    card = page.locator(f'article.disc[data-discovery="{disc["id"]}"]')
    card.wait_for()
    assert _legend_colours(card) == colours
    with page.expect_download() as info:
        card.get_by_role("link", name="Export").click()
    out = tmp_path / "discovery.json"
    info.value.save_as(out)
    exported = json.loads(out.read_text(encoding="utf-8"))
    assert exported["format"] == "swarmatlas-discovery"
    assert exported["discovery"]["model"] == MODEL, exported
    # the taxonomy's export names it too
    whole = page.request.get(f"/api/taxonomies/{session['taxonomy_id']}/export?format=json").json()
    assert any(d.get("model") == MODEL for d in whole["discoveries"]), whole.get("models")
    # its playground link opens it under its own model
    card.get_by_role("link", name="Playground").click()
    page.wait_for_url(re.compile(rf"/playground\?model={MODEL}&genome="))
    # the link is read once the server's models are known: then it runs
    page.locator(".pg-result img.gif").wait_for(timeout=120_000)
    assert page.get_by_label("Capability model").input_value() == MODEL
    assert _legend_colours(page.locator(".pg-result")) == colours
    assert page.locator(".link-problems").count() == 0


def test_the_start_form_sends_the_papers_body_and_disables_what_a_model_cannot_use(
    page: Any,
) -> None:
    model = _require_models(page)
    page.goto("/hil-ns")
    picker = page.get_by_label("Capability model")
    assert picker.input_value() == "paper"  # the default
    # a representation this server runs but the chosen model cannot use is disabled, with the
    # model's reason (learned-aware's colour capture is for two types, say)
    options = page.locator("#hil-ns-representation option")
    runs_here = set(options.evaluate_all("os => os.filter(o => !o.disabled).map(o => o.value)"))
    unusable = [r for r in model["representations"] if not r["available"]]
    blocked = [r for r in unusable if r["name"] in runs_here]
    assert "learned-aware" in [r["name"] for r in blocked], blocked
    picker.select_option(MODEL)
    for rep in blocked:
        option = page.locator(f'#hil-ns-representation option[value="{rep["name"]}"]')
        assert option.is_disabled(), rep["name"]
        assert rep["reason"] in option.inner_text()
    picker.select_option("paper")
    page.get_by_label("Population").fill("6")
    page.get_by_label("Generations").fill("2")
    # with the paper's model chosen the create body is exactly the paper's: no model key
    with page.expect_request(
        lambda r: r.method == "POST" and r.url.endswith("/api/sessions")
    ) as info:
        page.get_by_role("button", name="Start HIL-NS session").click()
    body = info.value.post_data_json
    assert "model" not in body and body["n_agents"] == 24 and body["mode"] == "hil-ns"
    page.wait_for_url(re.compile(r"/hil-ns/\d+$"))
    sid = int(page.url.rsplit("/", 1)[1])
    session = page.request.get(f"/api/sessions/{sid}").json()
    assert session["model"]["name"] == "paper" and "model" not in session["params"]
    page.locator(".session-head [data-testid=legend]").wait_for()
    assert _legend_colours(page.locator(".session-head")) == session["model"]["type_colours"]


def test_the_playground_edits_a_two_sensor_model_and_names_a_genome_that_does_not_fit(
    page: Any,
) -> None:
    _require_models(page)
    page.goto("/playground")
    page.get_by_label("Capability model").select_option("two-sensor")
    page.wait_for_url(re.compile(r"/playground\?model=two-sensor&genome="))
    # one type, four sensor states of (left, right), and the second sensor's angle
    assert page.locator(".state-name").count() == 4
    assert page.locator(".gene-group[data-type]").count() == 1
    angle = page.locator("#gene-8")
    assert angle.get_attribute("max") == "14"  # k*pi/8 for k = -7..7
    angle.fill("11")  # k = 4: a quarter turn
    assert "4π/8 (90°)" in page.locator(".gene-group").last.inner_text()
    field = page.get_by_label("Genome")
    assert field.input_value().endswith(", 1.5707963267948966]")
    assert page.locator("#pg-agents").is_disabled()
    page.get_by_role("button", name="Simulate").click()
    page.locator(".pg-result img.gif").wait_for(timeout=300_000)
    assert page.locator(".pg-result [data-testid=legend] .legend-entry").count() == 1
    assert "model two-sensor" in page.locator(".pg-result").inner_text()
    # a genome of another model (three-types' 14 genes): the field says what is wrong
    field.fill("[1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 8/24, 8/24]")
    assert field.get_attribute("aria-invalid") == "true"
    assert "a genome has exactly 9 genes [t0_s0_left" in page.locator(".field-error").inner_text()
    # a link whose genome does not fit its model names it and opens a valid run
    page.goto("/playground?model=three-types&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24")
    problem = page.locator('.link-problems li[data-param="genome"]')
    assert "not valid for the model three-types" in problem.inner_text()
    assert len(page.get_by_label("Genome").input_value().split(",")) == 14

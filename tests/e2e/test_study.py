"""Study mode in Chromium: two participants through a two-condition counterbalanced study
(instructions, each condition's screen within its budget, the questionnaires, the closing page;
closing the browser mid-way and opening the link again resumes), then the researcher logs in,
reads the dashboard and downloads the export."""

from __future__ import annotations

import csv
import io
import json
import urllib.request
from collections.abc import Iterator
from typing import Any

import pytest

from tests.e2e.support import (
    GIFS_SHOWN,
    VIEWPORT,
    ensure_frontend_built,
    running_server,
    screenshot,
)

pytestmark = pytest.mark.e2e

ADMIN = "browser-test-admin-token-0123456789"
QUESTIONS = {
    "items": [
        {
            "kind": "likert",
            "id": "ease",
            "text": "How easy was it?",
            "scale": 5,
            "low": "hard",
            "high": "easy",
        },
        {"kind": "free-text", "id": "notes", "text": "Anything else?"},
    ]
}
STUDY = {
    "name": "Browser study",
    "instructions": "# Welcome\n\nSave every **interesting** swarm.\n\n- one name per behaviour",
    "order": "counterbalanced",
    "conditions": [
        {
            "mode": "swarm-chemistry",
            "title": "Breeding",
            "options": {"steps": 300},
            "budget": {"generations": 2},
            "questionnaire": QUESTIONS,
        },
        {
            "mode": "hil-rand",
            "title": "Random",
            "options": {"steps": 300},
            "budget": {"pages": 2},
            "questionnaire": QUESTIONS,
        },
    ],
}
CHEM, RAND = "[data-testid=chem-grid]", "[data-testid=rand-grid]"


def api(base: str, method: str, path: str, body: Any = None) -> Any:
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(
        base + path,
        data=data,
        method=method,
        headers={"Authorization": f"Bearer {ADMIN}", "content-type": "application/json"},
    )
    with urllib.request.urlopen(req, timeout=60) as res:
        return json.loads(res.read().decode())


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    ensure_frontend_built()
    tmp = tmp_path_factory.mktemp("study")
    with running_server(
        tmp / "data", workers=1, log=tmp / "server.log", env={"SWARMATLAS_ADMIN_TOKEN": ADMIN}
    ) as base:
        yield base


def new_page(browser: Any, base: str) -> Any:
    context = browser.new_context(viewport=VIEWPORT, base_url=base)
    context.set_default_timeout(60_000)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.errors = errors  # checked by the test
    return page


def save_tile(page: Any, button: str, label: str) -> None:
    page.get_by_role("button", name=button, exact=True).click()
    dialog = page.get_by_role("dialog")
    dialog.get_by_label("Label").fill(label)
    page.keyboard.press("Enter")
    page.get_by_text(f"Saved as “{label}”").first.wait_for()


def wait_stage(page: Any, stage: str, position: int) -> None:
    page.wait_for_function(
        "([s, p]) => { const el = document.querySelector('[data-testid=study]');"
        " return el && el.dataset.stage === s && el.dataset.position === String(p); }",
        arg=[stage, position],
        timeout=60_000,
    )


def answer(page: Any, ease: int) -> None:
    form = page.get_by_test_id("questionnaire")
    form.get_by_label(str(ease), exact=True).check()
    form.get_by_label("Anything else?").fill(f"notes {ease}")
    form.get_by_role("button", name="Send answers").click()


def continue_when_used(page: Any) -> None:
    bar = page.get_by_test_id("study-bar")
    bar.get_by_role("button", name="Continue").click(timeout=30_000)  # the budget is used


def do_chemistry(page: Any) -> None:
    page.wait_for_function(GIFS_SHOWN, arg=[CHEM, 8], timeout=90_000)
    save_tile(page, "Save swarm 1", "Snake")
    page.get_by_role("button", name="Select swarm 3", exact=True).click()
    page.get_by_role("button", name="Advance", exact=True).click()
    page.wait_for_function(f"() => document.querySelector('{CHEM}')?.dataset.generation === '1'")
    page.wait_for_function(GIFS_SHOWN, arg=[CHEM, 8], timeout=90_000)


def do_random(page: Any) -> None:
    page.wait_for_function(GIFS_SHOWN, arg=[RAND, 8], timeout=90_000)
    save_tile(page, "Save swarm 2", "Snake")
    page.get_by_role("button", name="Next page").click()
    page.wait_for_function(f"() => document.querySelector('{RAND}')?.dataset.page === '1'")


def test_two_participants_run_a_counterbalanced_study_and_the_researcher_exports_it(
    browser: Any, lab: str
) -> None:
    study = api(lab, "POST", "/api/studies", STUDY)
    people = api(lab, "POST", f"/api/studies/{study['id']}/participants", {"count": 2})
    assert [p["url"].split("#")[0] for p in people] == [f"{lab}/join/{p['code']}" for p in people]
    work = {"swarm-chemistry": do_chemistry, "hil-rand": do_random}
    orders = []
    for n, person in enumerate(people):
        page = new_page(browser, lab)
        page.goto(person["url"])
        wait_stage(page, "instructions", 0)
        assert page.url == f"{lab}/study"  # the token left the address bar
        assert page.get_by_role("navigation", name="Screens").count() == 0
        panel = page.get_by_test_id("instructions")
        assert panel.get_by_role("heading", name="Welcome").is_visible()
        assert panel.locator("strong").inner_text() == "interesting"
        progress = page.get_by_test_id("study-progress").inner_text()
        orders.append(progress)
        modes = [
            c["mode"]
            for c in page.evaluate("() => window.swarmatlas.currentView().current.conditions")
        ]
        if n == 0:
            screenshot(page, "study-instructions")
        for position, mode in enumerate(modes):
            wait_stage(page, "instructions", position)
            page.get_by_role("button", name=f"Begin part {position + 1}").click()
            wait_stage(page, "working", position)
            assert page.get_by_role("link", name="All sessions").count() == 0
            work[mode](page)
            if n == 0 and position == 0:  # the browser closes; the link opens it again
                keys = page.eval_on_selector_all(
                    f"{CHEM if mode == 'swarm-chemistry' else RAND} .tile",
                    "els => els.map(e => e.dataset.key)",
                )
                assert not page.errors, page.errors
                page.context.close()
                page = new_page(browser, lab)
                page.goto(person["url"])
                wait_stage(page, "working", 0)
                grid = CHEM if mode == "swarm-chemistry" else RAND
                page.wait_for_function(GIFS_SHOWN, arg=[grid, 8], timeout=90_000)
                again = page.eval_on_selector_all(
                    f"{grid} .tile", "els => els.map(e => e.dataset.key)"
                )
                assert again == keys
                screenshot(page, "study-working")
            used = "Generation 2 of 2" if mode == "swarm-chemistry" else "Page 2 of 2"
            page.get_by_test_id("budget").filter(has_text=used).wait_for(timeout=10_000)
            continue_when_used(page)
            wait_stage(page, "questionnaire", position)
            answer(page, ease=position + 3)
        wait_stage(page, "done", 2)
        done = page.get_by_test_id("study-done").inner_text()
        assert "Thank you" in done and person["code"] in done
        if n == 1:
            screenshot(page, "study-done")
            # revoked, the link opens nothing any more, and the page says so
            api(
                lab,
                "POST",
                f"/api/studies/{study['id']}/participants/{person['participant_id']}/revoke",
            )
            page.reload()
            page.get_by_role("alert").filter(has_text="revoked").wait_for()
            page.goto(person["url"])
            page.get_by_text("This link does not open a study").wait_for()
        assert not page.errors, page.errors
        page.context.close()
    assert orders[0] != orders[1]  # counterbalanced: the second does the other order

    page = new_page(browser, lab)
    page.goto("/studies")
    page.get_by_label("Admin token").fill(ADMIN)
    page.get_by_role("button", name="Log in").click()
    page.get_by_role("link", name="Browser study").click()
    table = page.get_by_test_id("participants-table")
    for person in people:
        row = table.locator(f"tr[data-code='{person['code']}']")
        row.get_by_test_id("progress").filter(has_text="2 / 2").wait_for()
        assert ("revoked" if person is people[1] else "finished") in row.inner_text()
    for index in (0, 1):
        results = page.get_by_test_id(f"results-{index}")
        results.get_by_test_id("distinct-stat").filter(has_text="1.00 ± 0.00 (n = 2)").wait_for()
        assert "Snake — 2 (100%)" in results.inner_text()
    screenshot(page, "study-dashboard")
    export = page.request.get(f"/api/studies/{study['id']}/export?format=csv")
    assert export.ok  # the login cookie carries the token
    rows = list(csv.DictReader(io.StringIO(export.text())))
    saved = [r for r in rows if r["kind"] == "saved"]
    assert sorted((r["participant"], r["mode"], r["position"]) for r in saved) == sorted(
        (p["code"], mode, str(pos))
        for p, order in zip(people, ([0, 1], [1, 0]), strict=True)
        for pos, mode in enumerate(STUDY["conditions"][i]["mode"] for i in order)
    )
    for r in saved:
        assert r["label"] == "Snake" and r["seed"] and r["vA_l0"] and r["since_shown_s"]
        assert r["q.ease"] == str(int(r["position"]) + 3) and r["q.notes"].startswith("notes")
    assert {r["kind"] for r in rows} >= {"shown", "saved", "labelled", "advanced", "selected"}
    assert not page.errors, page.errors
    page.context.close()


GUIDED_STUDY = {
    "name": "Guided study",
    "instructions": "Save what you recognise.",
    "order": "fixed",
    "conditions": [
        {
            "mode": "guided",
            "title": "Guided",
            "options": {
                "representation": "handcrafted-aware",
                "pool_size": 100,
                "block": 20,
                "steps": 200,
            },
            "budget": {"generations": 2},
        }
    ],
}


def test_a_participant_works_a_guided_condition_on_its_own_screen(browser: Any, lab: str) -> None:
    study = api(lab, "POST", "/api/studies", GUIDED_STUDY)
    person = api(lab, "POST", f"/api/studies/{study['id']}/participants", {"count": 1})[0]
    page = new_page(browser, lab)
    page.goto(person["url"])
    wait_stage(page, "instructions", 0)
    assert "2 rounds" in page.get_by_test_id("instructions").inner_text()
    page.get_by_role("button", name="Begin part 1").click()
    wait_stage(page, "working", 0)
    grid = "[data-testid=guided-grid]"
    page.wait_for_function(GIFS_SHOWN, arg=[grid, 8], timeout=90_000)
    assert page.locator(f"{grid} [data-testid=reason]").count() == 8
    page.get_by_test_id("budget").filter(has_text="Round 1 of 2").wait_for()
    page.keyboard.press("2")
    page.keyboard.press("s")
    page.get_by_role("dialog").get_by_label("Label").fill("Snake")
    page.keyboard.press("Enter")
    page.get_by_text("Saved as “Snake”").first.wait_for()
    page.keyboard.press("m")
    page.wait_for_function(f"() => document.querySelector('{grid}')?.dataset.round === '1'")
    page.wait_for_function(GIFS_SHOWN, arg=[grid, 8], timeout=90_000)
    page.get_by_test_id("budget").filter(has_text="Round 2 of 2").wait_for()
    continue_when_used(page)
    wait_stage(page, "done", 1)
    assert not page.errors, page.errors
    page.context.close()

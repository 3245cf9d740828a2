"""axe-core (the npm dev dependency) run in Chromium on every screen: no violation of any impact.

Each screen is opened as a person would reach it, waited on until its content is drawn, then
axe.min.js is injected and run on the whole document; a failure prints every violation with
the elements it found.
"""

from __future__ import annotations

import json
import urllib.request
from collections.abc import Iterator
from typing import Any

import pytest

from tests.e2e.support import (
    GIFS_SHOWN,
    ROOT,
    VIEWPORT,
    ensure_frontend_built,
    running_server,
)

pytestmark = pytest.mark.e2e

AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
TOKEN = "accessibility-test-admin-token-0123456789"
SMALL = {"seed": 1, "n_agents": 12, "steps": 100}
SESSIONS = {
    "hil-ns": {"mode": "hil-ns", "population": 6, "generations": 3, **SMALL},
    "swarm-chemistry": {"mode": "swarm-chemistry", **SMALL},
    "hil-rand": {"mode": "hil-rand", "samples": 16, **SMALL},
    "automated": {"mode": "automated", "source": "random", "samples": 12, "k": 3, **SMALL},
    "guided": {
        "mode": "guided",
        "representation": "handcrafted-aware",
        "pool_size": 100,
        "block": 20,
        **SMALL,
    },
}
#: What shows that a running session screen is drawn (its tiles loaded).
READY = {
    "hil-ns": ("gifs", "[data-testid=ns-tiles]", 3),
    "swarm-chemistry": ("gifs", "[data-testid=chem-grid]", 8),
    "hil-rand": ("gifs", "[data-testid=rand-grid]", 8),
    "automated": ("selector", "[data-testid=cluster-title]", 0),
    "guided": ("gifs", "[data-testid=guided-grid]", 8),
}


def post(base: str, path: str, body: Any, token: str | None = None) -> Any:
    headers = {"content-type": "application/json"}
    if token:
        headers["Authorization"] = f"Bearer {token}"
    req = urllib.request.Request(
        base + path, data=json.dumps(body).encode(), method="POST", headers=headers
    )
    with urllib.request.urlopen(req, timeout=60) as res:
        return json.loads(res.read().decode())


@pytest.fixture(scope="module")
def sessions(server: str) -> dict[str, int]:
    """One small session of every mode, created through the API."""
    return {mode: post(server, "/api/sessions", body)["id"] for mode, body in SESSIONS.items()}


@pytest.fixture(scope="module")
def locked(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A server that asks for an admin token (its first screen is the login page)."""
    ensure_frontend_built()
    tmp = tmp_path_factory.mktemp("locked")
    env = {"SWARMATLAS_ADMIN_TOKEN": TOKEN}
    with running_server(tmp / "data", workers=1, log=tmp / "server.log", env=env) as base:
        yield base


def violations(page: Any) -> list[dict[str, Any]]:
    """axe-core's violations on the page as it is now (every rule axe runs by default)."""
    assert AXE.is_file(), f"{AXE} is missing: run npm ci"
    page.add_script_tag(path=str(AXE))
    return page.evaluate(
        "async () => (await axe.run(document, { resultTypes: ['violations'] })).violations"
        ".map(v => ({ id: v.id, impact: v.impact, help: v.help,"
        " nodes: v.nodes.map(n => n.target.join(' ') + ': ' + n.failureSummary) }))"
    )


def assert_accessible(page: Any, screen: str) -> None:
    found = violations(page)
    lines = [f"{screen}: {len(found)} axe violation(s)"]
    for v in found:
        lines.append(f"  [{v['impact']}] {v['id']}: {v['help']} ({len(v['nodes'])} element(s))")
        lines += [f"      {n}" for n in v["nodes"][:5]]
    assert not found, "\n".join(lines)


def wait_drawn(page: Any) -> None:
    """The app has drawn the screen: the navigation is there and nothing is loading."""
    page.get_by_role("navigation", name="Screens").get_by_role("link").first.wait_for()
    page.wait_for_load_state("networkidle")
    page.wait_for_function(
        "() => ![...document.querySelectorAll('#main .muted')]"
        ".some(e => /^Loading/.test(e.textContent || ''))"
    )


@pytest.mark.parametrize(
    ("screen", "path", "ready"),
    [
        ("home", "/", "form.start-form"),
        ("gallery", "/gallery", "article.card"),
        ("playground", "/playground", "#pg-seed"),
        (
            "playground with a result",
            "/playground?genome=[0.9,1.0,0.7,0.7,0.9,-0.7,1.0,0.8,8/24]&seed=1&steps=200",
            ".pg-result img.gif",
        ),
        ("taxonomy", "/taxonomy", "section.panel"),
        ("studies", "/studies", "section.panel"),
        ("not found", "/no-such-screen", "#main .screen"),
        *[(f"{mode} start form", f"/{mode}", "form.start-form") for mode in SESSIONS],
    ],
)
def test_screen_has_no_axe_violations(
    page: Any, sessions: dict[str, int], screen: str, path: str, ready: str
) -> None:
    # ``sessions`` first: the start forms list open sessions, the taxonomy compares them
    page.goto(path)
    page.locator(ready).first.wait_for()
    wait_drawn(page)
    assert_accessible(page, screen)


@pytest.mark.parametrize("mode", list(SESSIONS))
def test_running_session_screen_has_no_axe_violations(
    page: Any, sessions: dict[str, int], mode: str
) -> None:
    page.goto(f"/{mode}/{sessions[mode]}")
    kind, selector, n = READY[mode]
    if kind == "gifs":
        page.wait_for_function(GIFS_SHOWN, arg=[selector, n], timeout=120_000)
    else:
        page.locator(selector).wait_for(timeout=120_000)
    page.locator(".conn").filter(has_text="live").wait_for()
    wait_drawn(page)
    assert_accessible(page, f"{mode} session")


def test_guided_reason_shown_on_focus_has_no_axe_violations(
    page: Any, sessions: dict[str, int]
) -> None:
    page.goto(f"/guided/{sessions['guided']}")
    page.wait_for_function(GIFS_SHOWN, arg=["[data-testid=guided-grid]", 8], timeout=120_000)
    page.get_by_role("button", name="Select swarm 1", exact=True).focus()
    page.locator("#guided-why-0").wait_for(state="visible")
    wait_drawn(page)
    assert_accessible(page, "guided reason on focus")


def test_label_dialog_has_no_axe_violations(page: Any, sessions: dict[str, int]) -> None:
    page.goto(f"/hil-rand/{sessions['hil-rand']}")
    page.wait_for_function(GIFS_SHOWN, arg=["[data-testid=rand-grid]", 8], timeout=120_000)
    page.get_by_role("button", name="Save swarm 1", exact=True).click()
    page.get_by_role("dialog").get_by_label("Label").wait_for()
    assert_accessible(page, "label dialog")


def test_prompt_dialog_adds_a_label_and_has_no_axe_violations(
    page: Any, sessions: dict[str, int]
) -> None:
    page.goto("/taxonomy")
    page.get_by_role("button", name="Add label").click()
    field = page.get_by_role("dialog", name="New label").get_by_label("New label")
    field.wait_for()
    assert_accessible(page, "prompt dialog")
    field.fill("Axe spiral")
    page.keyboard.press("Enter")
    page.locator(".chips .chip").filter(has_text="Axe spiral").wait_for(state="attached")
    assert page.get_by_role("dialog").count() == 0


def test_confirm_dialog_deletes_a_discovery_and_has_no_axe_violations(
    page: Any, server: str, sessions: dict[str, int]
) -> None:
    taxonomy = page.request.get("/api/taxonomies").json()[0]["id"]
    run = {"genome": [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24], "seed": 1}
    saved = post(
        server,
        f"/api/taxonomies/{taxonomy}/discoveries",
        {**run, "n_agents": 12, "steps": 100, "label": "Axe eye"},
    )
    page.goto(f"/taxonomy/{taxonomy}")
    card = page.locator(f"article.disc[data-discovery='{saved['id']}']")
    card.get_by_role("button", name="Delete").click()
    dialog = page.get_by_role("dialog", name="Delete this discovery?")
    dialog.wait_for()
    assert_accessible(page, "confirm dialog")
    dialog.get_by_role("button", name="Delete").click()
    card.wait_for(state="detached")


def test_login_page_has_no_axe_violations(browser: Any, locked: str) -> None:
    context = browser.new_context(viewport=VIEWPORT, base_url=locked)
    try:
        page = context.new_page()
        page.goto("/")
        page.get_by_label("Admin token").wait_for()
        assert_accessible(page, "login")
    finally:
        context.close()


STUDY = {
    "name": "Axe study",
    "instructions": "# Welcome\n\nSave every **interesting** swarm.",
    "order": "fixed",
    "conditions": [
        {
            "mode": "swarm-chemistry",
            "title": "Breeding",
            "options": {"steps": 100, "n_agents": 12},
            "budget": {"generations": 2},
            "questionnaire": {
                "items": [{"kind": "likert", "id": "ease", "text": "How easy?", "scale": 5}]
            },
        }
    ],
}


def test_study_screens_have_no_axe_violations(browser: Any, locked: str) -> None:
    """The researcher's study dashboard and a participant's screens, from instructions to done."""
    study = post(locked, "/api/studies", STUDY, token=TOKEN)
    person = post(locked, f"/api/studies/{study['id']}/participants", {"count": 1}, token=TOKEN)[0]
    admin = browser.new_context(viewport=VIEWPORT, base_url=locked)
    participant = browser.new_context(viewport=VIEWPORT, base_url=locked)
    try:
        page = admin.new_page()
        page.goto("/studies")
        page.get_by_label("Admin token").fill(TOKEN)
        page.get_by_role("button", name="Log in").click()
        page.get_by_role("link", name="Axe study").click()
        page.get_by_test_id("participants-table").wait_for()
        wait_drawn(page)
        assert_accessible(page, "study dashboard")

        page = participant.new_page()
        page.goto(person["url"])
        page.get_by_test_id("instructions").wait_for()
        assert_accessible(page, "participant instructions")
        page.get_by_role("button", name="Begin part 1").click()
        page.wait_for_function(GIFS_SHOWN, arg=["[data-testid=chem-grid]", 8], timeout=120_000)
        page.locator(".conn").filter(has_text="live").wait_for()
        assert_accessible(page, "participant working")
        page.get_by_test_id("study-bar").get_by_role("button").click()
        page.get_by_test_id("questionnaire").wait_for()
        assert_accessible(page, "participant questionnaire")
        page.get_by_test_id("questionnaire").get_by_label("3", exact=True).check()
        page.get_by_role("button", name="Send answers").click()
        page.get_by_test_id("study-done").wait_for()
        assert_accessible(page, "participant done")
    finally:
        admin.close()
        participant.close()

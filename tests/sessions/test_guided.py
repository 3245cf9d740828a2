"""Guided sessions: rounds of 8 with their reasons, determinism, more like this, the interest
model, restart, background exploration behind interactive work, option bounds."""

from __future__ import annotations

from pathlib import Path
from typing import Any, get_args

import numpy as np
import pytest
from fastapi.testclient import TestClient

from swarmatlas.learning.guided import REASONS
from swarmatlas.sessions.guided_pool import plan_round
from swarmatlas.sessions.learned import Space
from swarmatlas.sessions.mode_options import GuidedOptions, stored_options
from swarmatlas.sessions.vocabulary import Reason
from swarmatlas.store import records as record_rows
from swarmatlas.store.records import RecordKind
from swarmatlas.workers.scheduler import Priority
from tests.api.support import running_client, session_ready
from tests.support import wait_for

QUICK: dict[str, Any] = {
    "mode": "guided",
    "steps": 200,
    "pool_size": 1000,
    "block": 100,
    "representation": "handcrafted-aware",
    "suggestions": "off",
}


def _create(client: TestClient, **over: Any) -> int:
    tax = client.post("/api/taxonomies", json={"name": f"t{over}", "labels": []}).json()["id"]
    r = client.post("/api/sessions", json={**QUICK, "taxonomy_id": tax, **over})
    assert r.status_code == 201, r.text
    return int(r.json()["id"])


def _round(client: TestClient, sid: int) -> dict[str, Any]:
    ready = session_ready(client, sid)

    def check() -> dict[str, Any] | None:
        body = ready()
        failed = client.get(f"/api/sessions/{sid}").json()
        assert failed["status"] != "failed", failed["error"]
        return body

    return dict(wait_for(check, timeout=120))


def _save(client: TestClient, sid: int, generation: int, tile: int, label: str) -> None:
    tax = client.get(f"/api/sessions/{sid}").json()["taxonomy_id"]
    body = {"session_id": sid, "generation": generation, "tile": tile, "label": label}
    r = client.post(f"/api/taxonomies/{tax}/discoveries", json=body)
    assert r.status_code == 201, r.text


def _record(client: TestClient, sid: int, number: int, kind: RecordKind = "round") -> Any:
    services = client.app.state.swarmatlas.services  # type: ignore[attr-defined]
    with services.db() as db:
        rec = record_rows.get_record(db, session_id=sid, kind=kind, number=number)
        assert rec is not None
        return dict(rec.payload)


def _shown(body: dict[str, Any]) -> list[tuple[Any, ...]]:
    return [
        (tuple(t["genome"]), t["seed"], t["reason"], t["reason_detail"], t["score"])
        for t in body["current"]["tiles"]
    ]


def _act(client: TestClient, sid: int, path: str, body: Any = None) -> dict[str, Any]:
    r = client.post(f"/api/sessions/{sid}/{path}", json=body)
    assert r.status_code == 200, r.text
    return _round(client, sid)


def test_reasons_are_the_choosers() -> None:
    assert set(REASONS) == set(get_args(Reason))


def test_a_session_shows_rounds_of_8_with_their_reasons_in_the_default_representation(
    client: TestClient,
) -> None:
    body = {k: v for k, v in QUICK.items() if k != "representation"}
    r = client.post("/api/sessions", json={**body, "pool_size": 400})
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["params"]["representation"] == "ssl-aware"
    first = _round(client, sid)
    tiles = first["current"]["tiles"]
    assert len(tiles) == 8 and first["generation"] == 0
    assert all(t["reason"] in REASONS and t["reason_detail"] for t in tiles)
    second = _act(client, sid, "next")
    assert second["generation"] == 1 and len(second["current"]["tiles"]) == 8
    again = {(tuple(t["genome"]), t["seed"]) for t in tiles}
    assert not again & {(tuple(t["genome"]), t["seed"]) for t in second["current"]["tiles"]}
    log = client.get(f"/api/sessions/{sid}/events/export").json()["events"]
    proposed = [e for e in log if e["kind"] == "proposed"]
    assert [e["generation"] for e in proposed] == [0, 1]
    assert [t["reason"] for t in proposed[1]["detail"]["tiles"]] == [
        t["reason"] for t in second["current"]["tiles"]
    ]
    # round r chooses among 1 + r blocks
    assert proposed[0]["detail"]["pool"] == 100 and proposed[1]["detail"]["pool"] == 200


def _explored(client: TestClient, sid: int) -> int:
    return int(client.get(f"/api/sessions/{sid}").json()["progress"]["simulations_done"])


def _actions(client: TestClient, sid: int) -> list[list[tuple[Any, ...]]]:
    """Round 0; save tile 2, pass the rest; more like tile 5; mark tile 0 Random; next."""
    rounds = [_shown(_round(client, sid))]
    _save(client, sid, 0, 2, "Dipole")
    rounds.append(_shown(_act(client, sid, "next")))
    rounds.append(_shown(_act(client, sid, "more", {"tile": 5})))
    _save(client, sid, 2, 0, "Random")
    rounds.append(_shown(_act(client, sid, "next")))
    return rounds


@pytest.mark.parametrize("chooser", ["typical", "coverage"])
def test_the_same_seed_and_actions_give_the_same_rounds(client: TestClient, chooser: str) -> None:
    a, b = (
        _create(client, pool_size=3000, chooser=chooser),
        _create(client, pool_size=3000, chooser=chooser),
    )
    first = _actions(client, a)  # while its pool is still being explored
    wait_for(lambda: _explored(client, b) == 3000, timeout=300)
    assert _actions(client, b) == first  # with all of it explored
    other = _create(client, seed=1, chooser=chooser)
    assert _shown(_round(client, other)) != first[0]


def _points(client: TestClient, sid: int, index: int) -> tuple[np.ndarray, Space]:
    rec = _record(client, sid, index)
    space = Space.from_json(rec["space"])
    return space.points(np.asarray(rec["tile_vectors"])), space


def test_more_like_this_looks_near_the_tile(client: TestClient) -> None:
    # round 1 chooses among 300 (2 blocks a round): a pool of this test's size where a tenth of
    # it is 30 members, several times the 8 tiles
    more, other = _create(client, blocks_per_round=2), _create(client, blocks_per_round=2)
    _round(client, more), _round(client, other)
    near = _act(client, more, "more", {"tile": 3})
    _act(client, other, "next")
    assert {t["reason"] for t in near["current"]["tiles"]} == {"near-saved"}
    first, space = _points(client, more, 0)
    focus = first[3]
    d_more = np.linalg.norm(_points(client, more, 1)[0] - focus, axis=1).mean()
    d_next = np.linalg.norm(_points(client, other, 1)[0] - focus, axis=1).mean()
    # in 32 dimensions even a swarm's nearest neighbours are far, so "near" is measured
    # against the pool the round was chosen from: on average the round's tiles are among the
    # nearest tenth of it to the focus (the round "something else" gave, which ignores the
    # focus, sits about at the pool's median distance)
    runner = client.app.state.swarmatlas.sessions._live[more]  # type: ignore[attr-defined]
    _, _, vectors = runner.pool.first(_record(client, more, 1)["blocks"])
    to_pool = np.linalg.norm(space.points(vectors) - focus, axis=1)
    tiles = np.linalg.norm(_points(client, more, 1)[0] - focus, axis=1)
    assert tiles.mean() < np.percentile(to_pool, 10)
    assert d_more < 0.8 * d_next
    rec = _record(client, more, 1)
    assert rec["action"] == "more" and rec["focus"] == [0, 3]


def test_the_round_chosen_ahead_is_chosen_again_after_a_save(client: TestClient) -> None:
    sid = _create(client)
    _round(client, sid)
    runner = client.app.state.swarmatlas.sessions._live[sid]  # type: ignore[attr-defined]
    members = _record(client, sid, 0)["members"]

    def guessed_judged() -> dict[int, bool] | None:
        guess = runner._guess
        return None if guess is None else {int(m): bool(y) for m, y in guess[1]["judged"]}

    # first chosen as if every tile were passed over, then with tile 2 saved
    assert wait_for(lambda: guessed_judged() == {m: False for m in members}, timeout=120)
    _save(client, sid, 0, 2, "Dipole")
    saved = {m: t == 2 for t, m in enumerate(members)}
    assert wait_for(lambda: guessed_judged() == saved, timeout=120)
    guess = runner._guess[1]
    _act(client, sid, "next")
    assert _record(client, sid, 1)["members"] == guess["members"]


def test_random_marks_and_passes_train_the_interest_model(client: TestClient) -> None:
    sid = _create(client)
    _round(client, sid)
    _save(client, sid, 0, 1, "Dipole")
    _save(client, sid, 0, 4, "Random")
    _act(client, sid, "next")
    rec = _record(client, sid, 1)
    assert rec["interest"] is not None
    members = _record(client, sid, 0)["members"]
    judged = {m: y for m, y in rec["judged"]}
    assert judged == {m: t == 1 for t, m in enumerate(members)}
    # the same round without what the person passed over and marked: different tiles
    runner = client.app.state.swarmatlas.sessions._live[sid]  # type: ignore[attr-defined]
    _, _, vectors = runner.pool.first(rec["blocks"])
    points = Space.from_json(rec["space"]).points(vectors)
    kw = {
        "shown": members,
        "focus": None,
        "n": 8,
        "seed": runner.seed,
        "chooser": runner.options.chooser,
        "round_index": 1,
    }
    assert [p.index for p in plan_round(points, judged=rec["judged"], **kw).picks] == rec["members"]
    # and the model it was chosen with learned from them: the saved tile rates above every
    # tile passed over or marked "Random" (the kernel is wide: 4 spacings of what was judged)
    model = plan_round(points, judged=rec["judged"], **kw).interest
    assert model is not None and len(model.votes) == 8
    rates = model.predict(points[members])
    assert all(rates[1] > rates[t] for t in range(8) if t != 1)


def test_a_restart_keeps_exploration_rounds_and_the_interest_model(tmp_path: Path) -> None:
    def before_the_stop(client: TestClient, sid: int) -> dict[str, Any]:
        _round(client, sid)
        _save(client, sid, 0, 6, "Dipole")
        _act(client, sid, "next")
        return _act(client, sid, "more", {"tile": 3})

    def after_the_stop(client: TestClient, sid: int) -> list[tuple[Any, ...]]:
        _save(client, sid, 2, 2, "Random")
        return _shown(_act(client, sid, "next"))

    with running_client(tmp_path / "data") as client:
        sid = _create(client, pool_size=1500)
        before = before_the_stop(client, sid)
        wait_for(lambda: _explored(client, sid) >= 900, timeout=120)
        explored = _explored(client, sid)
    with running_client(tmp_path / "data") as client:
        after = client.get(f"/api/sessions/{sid}").json()
        assert after["progress"]["simulations_done"] >= explored  # no finished block lost
        assert _shown(after) == _shown(before)
        resumed = after_the_stop(client, sid)
        wait_for(lambda: _explored(client, sid) == 1500, timeout=180)
        blocks = [_record(client, sid, b, "block")["source"] for b in range(15)]
        assert blocks == ["random", "novelty"] * 7 + ["random"]
        judged, interest = (_record(client, sid, 3)[k] for k in ("judged", "interest"))
        assert interest is not None
    with running_client(tmp_path / "straight") as client:
        sid = _create(client, pool_size=1500)
        before_the_stop(client, sid)
        assert after_the_stop(client, sid) == resumed
        assert _record(client, sid, 3)["judged"] == judged
        assert _record(client, sid, 3)["interest"] == interest


def test_exploration_runs_in_the_background_behind_the_renders_of_shown_tiles(
    client: TestClient,
) -> None:
    pool = client.app.state.swarmatlas.services.compute.pool  # type: ignore[attr-defined]
    seen: list[tuple[Priority, object]] = []
    submit = pool.submit_evaluate

    def spy(*args: Any, **kw: Any) -> Any:
        seen.append((kw.get("priority"), kw.get("group")))
        return submit(*args, **kw)

    pool.submit_evaluate = spy
    sid = _create(client, pool_size=100_000, block=1000)
    tiles = _round(client, sid)["current"]["tiles"]
    wait_for(lambda: (Priority.BACKGROUND, sid) in seen, timeout=60)
    for tile in tiles[:2]:
        gif = client.get(tile["gif_url"])
        assert gif.status_code == 200 and gif.headers["content-type"] == "image/gif"
    assert client.get(f"/api/sessions/{sid}").json()["progress"]["simulations_done"] < 100_000
    assert {p for p, g in seen if g == sid} <= {Priority.SOON, Priority.BACKGROUND}


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("tiles", 0),
        ("tiles", 65),
        ("pool_size", 99),
        ("pool_size", 100_001),
        ("block", 9),
        ("rounds", 0),
        ("rounds", 501),
        ("representation", "nope"),
        ("block", 2000),
        ("chooser", "nearest"),
        ("blocks_per_round", 0),
        ("blocks_per_round", 21),
    ],
)
def test_options_out_of_range_are_a_422_naming_the_field(
    client: TestClient, field: str, value: Any
) -> None:
    over = {"pool_size": 1000, "block": 1000} if (field, value) == ("block", 2000) else {}
    r = client.post("/api/sessions", json={**QUICK, **over, field: value})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field


def test_actions_of_the_wrong_state_are_a_409(client: TestClient) -> None:
    sid = _create(client, rounds=2)
    _round(client, sid)
    assert client.post(f"/api/sessions/{sid}/advance", json={"selected": [0]}).status_code == 409
    r = client.post(f"/api/sessions/{sid}/more", json={"tile": 8})  # schema-valid, not in round
    assert r.status_code == 404 and "tiles are 0..7" in r.json()["detail"]
    _act(client, sid, "next")
    r = client.post(f"/api/sessions/{sid}/next")
    assert r.status_code == 409 and "last of 2" in r.json()["detail"]
    assert client.post(f"/api/sessions/{sid}/back").status_code == 200
    r = client.post(f"/api/sessions/{sid}/more", json={"tile": 0})
    assert r.status_code == 409 and "latest" in r.json()["detail"]
    rand = client.post("/api/sessions", json={"mode": "hil-rand", "steps": 60}).json()["id"]
    tiles = client.get(f"/api/sessions/{rand}").json()["current"]["tiles"]
    assert {(t["reason"], t["reason_detail"]) for t in tiles} == {(None, None)}
    assert client.post(f"/api/sessions/{rand}/more", json={"tile": 0}).status_code == 409
    assert client.post("/api/sessions/999/more", json={"tile": 0}).status_code == 404


def test_the_chooser_names_what_is_allowed(client: TestClient) -> None:
    r = client.post("/api/sessions", json={**QUICK, "chooser": "nearest"})
    assert r.status_code == 422 and r.json()["field"] == "chooser"
    assert "coverage" in r.text and "typical" in r.text


def test_typical_is_the_default_chooser_and_coverage_is_an_option(client: TestClient) -> None:
    cover, typical = _create(client, chooser="coverage"), _create(client)
    params = client.get(f"/api/sessions/{typical}").json()["params"]
    assert params["chooser"] == "typical"
    rounds = {sid: _round(client, sid) for sid in (cover, typical)}
    assert _shown(rounds[cover]) != _shown(rounds[typical])
    runner = client.app.state.swarmatlas.sessions._live[cover]  # type: ignore[attr-defined]
    _, _, vectors = runner.pool.first(1)
    kw: dict[str, Any] = {"shown": [], "judged": [], "focus": None, "n": 8, "seed": runner.seed}
    for sid, chooser in ((cover, "coverage"), (typical, "typical")):
        rec = _record(client, sid, 0)
        points = Space.from_json(rec["space"]).points(vectors)
        plan = plan_round(points, chooser=chooser, round_index=0, **kw)
        assert [p.index for p in plan.picks] == rec["members"]
    details = [t["reason_detail"] for t in rounds[cover]["current"]["tiles"]]
    assert all("of the pool" in d for d in details)


def test_a_guided_row_stored_before_the_chooser_existed_replays_with_the_typical_rule() -> None:
    old = {"pool_size": 1000, "block": 100, "tiles": 8, "rounds": 100}
    assert stored_options("guided", old).chooser == "typical"
    assert stored_options("guided", {**old, "chooser": "coverage"}).chooser == "coverage"
    assert GuidedOptions().chooser == "typical"


def test_a_guided_row_stored_before_the_schedule_option_replays_two_blocks_a_round() -> None:
    old = {"pool_size": 1000, "block": 100, "tiles": 8, "rounds": 100, "chooser": "typical"}
    assert stored_options("guided", old).blocks_per_round == 2
    assert stored_options("guided", {**old, "blocks_per_round": 1}).blocks_per_round == 1
    assert GuidedOptions().blocks_per_round == 1
    assert GuidedOptions().stored()["blocks_per_round"] == 1  # a new row says what it was made with


@pytest.mark.parametrize(("per_round", "chosen_among"), [(None, [1, 2, 3]), (3, [1, 4, 7])])
def test_each_round_chooses_among_the_blocks_the_schedule_names(
    client: TestClient, per_round: int | None, chosen_among: list[int]
) -> None:
    over = {} if per_round is None else {"blocks_per_round": per_round}
    sid = _create(client, **over)
    _round(client, sid)
    _act(client, sid, "next")
    _act(client, sid, "next")
    recs = [_record(client, sid, r) for r in range(3)]
    assert [rec["blocks"] for rec in recs] == chosen_among
    assert [rec["pool"] for rec in recs] == [100 * b for b in chosen_among]

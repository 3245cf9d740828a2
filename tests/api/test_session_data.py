"""The routes the browser app asked for: archive (behaviour map), tree + goto, options."""

from __future__ import annotations

from dataclasses import asdict, fields
from pathlib import Path
from typing import Any, get_args

import numpy as np
import pytest
from fastapi.testclient import TestClient

from swarmatlas.api.schemas import AutomatedCreate, LimitsPublic
from swarmatlas.clustering import ALL_METHODS, METHODS, cluster
from swarmatlas.config import LIMITS, Limits
from swarmatlas.representations import representation_names
from swarmatlas.representations.registry import register, unregister
from swarmatlas.search.chemistry import ChemistryTree
from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.sessions.guided_options import DEFAULT_GUIDED_REPRESENTATION
from swarmatlas.sessions.hil_ns import novelty_config
from swarmatlas.workers.tasks import evaluate
from tests.api.support import running_client, session_ready
from tests.support import wait_for

NS = {"mode": "hil-ns", "seed": 4, "steps": 80, "population": 10, "generations": 3}
CHEM = {"mode": "swarm-chemistry", "seed": 8, "steps": 60}


def _finished(client: TestClient, sid: int, n: int) -> None:
    wait_for(lambda: client.get(f"/api/sessions/{sid}").json()["progress"]["generations_done"] >= n)


# --- archive -----------------------------------------------------------------------------------


def test_hil_ns_archive_holds_every_evaluated_genome_with_its_novelty(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=NS).json()["id"]
    _finished(client, sid, 3)
    body = client.get(f"/api/sessions/{sid}/archive").json()
    assert body["mode"] == "hil-ns" and body["representation"] == "handcrafted-aware"
    assert body["total"] == 30 and len(body["entries"]) == 30 and not body["sampled"]
    assert body["dim"] == 15
    # the same numbers as the search run here, generation by generation
    config = novelty_config({**NS, "representation": "handcrafted-aware", "n_agents": 24})
    search = NoveltySearch(config, 4)
    tiles_with_gif = 0
    for g in range(3):
        genomes, seeds = search.ask()
        vectors = evaluate(genomes, seeds, "handcrafted-aware", 24, 80)
        report = search.tell(vectors)
        got = body["entries"][10 * g : 10 * (g + 1)]
        assert [e["generation"] for e in got] == [g] * 10
        np.testing.assert_array_equal([e["genome"] for e in got], genomes)
        assert [e["seed"] for e in got] == seeds.tolist()
        np.testing.assert_array_equal([e["vector"] for e in got], vectors)
        assert [e["novelty"] for e in got] == report.novelty.tolist()
        assert all(e["cluster"] is None for e in got)
        shown = {i for i, e in enumerate(got) if "gif_url" in e}
        assert shown == {int(i) for i in report.top}  # the tiles carry their animation
        tiles_with_gif += len(shown)
    assert tiles_with_gif == 9
    gif = next(e["gif_url"] for e in body["entries"] if "gif_url" in e)
    assert client.get(gif).status_code == 200


def test_archive_max_keeps_the_tiles_and_spreads_the_rest(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=NS).json()["id"]
    _finished(client, sid, 3)
    full = client.get(f"/api/sessions/{sid}/archive").json()["entries"]
    body = client.get(f"/api/sessions/{sid}/archive", params={"max": 15}).json()
    assert body["total"] == 30 and body["sampled"] and len(body["entries"]) == 15
    assert sum("gif_url" in e for e in body["entries"]) == 9
    assert {e["generation"] for e in body["entries"]} == {0, 1, 2}
    assert all(e in full for e in body["entries"])
    again = client.get(f"/api/sessions/{sid}/archive", params={"max": 15}).json()
    assert again == body  # deterministic
    r = client.get(f"/api/sessions/{sid}/archive", params={"max": 0})
    assert r.status_code == 422 and r.json()["detail"].startswith("max:")


def test_automated_archive_gives_every_entry_its_cluster(client: TestClient) -> None:
    params = {
        "mode": "automated",
        "source": "novelty",
        "samples": 40,
        "population": 20,
        "k": 4,
        "steps": 60,
        "representation": "handcrafted",
    }
    sid = client.post("/api/sessions", json=params).json()["id"]
    reps = wait_for(session_ready(client, sid))["current"]["tiles"]
    body = client.get(f"/api/sessions/{sid}/archive").json()
    entries = body["entries"]
    assert body["total"] == 40 and body["dim"] == 5 and body["representation"] == "handcrafted"
    assert [e["generation"] for e in entries] == [0] * 20 + [1] * 20
    assert all(e["novelty"] is not None for e in entries)
    labels = [e["cluster"] for e in entries]
    expected = cluster(np.asarray([e["vector"] for e in entries]), "kmedoids", k=4, seed=0)
    assert labels == expected.labels.tolist()
    sizes = np.bincount(labels).tolist()
    assert sorted(sizes) == sorted(int(t["score"]) for t in reps)
    shown = [e for e in entries if "gif_url" in e]
    assert sorted((e["genome"], e["seed"]) for e in shown) == sorted(
        (t["genome"], t["seed"]) for t in reps
    )
    assert {e["cluster"] for e in shown} == {0, 1, 2, 3}


def test_automated_archive_labels_an_old_session_clustered_before_labels_were_kept(
    tmp_path: Path,
) -> None:
    params = {"mode": "automated", "source": "random", "samples": 30, "k": 3, "steps": 50}
    with running_client(tmp_path / "data") as client:
        sid = client.post("/api/sessions", json=params).json()["id"]
        wait_for(session_ready(client, sid))
        before = client.get(f"/api/sessions/{sid}/archive").json()
    from sqlmodel import Session

    from swarmatlas.store import records as record_rows
    from swarmatlas.store.db import make_engine

    engine = make_engine(f"sqlite:///{(tmp_path / 'data' / 'swarmatlas.db').resolve()}")
    with Session(engine) as db:  # what an older server wrote: no labels, no novelty
        rec = record_rows.get_record(db, session_id=sid, kind="representatives", number=0)
        assert rec is not None
        payload = {k: v for k, v in rec.payload.items() if k != "labels"}
        record_rows.save_record(
            db, session_id=sid, kind="representatives", number=0, payload=payload
        )
    engine.dispose()
    with running_client(tmp_path / "data") as client:
        after = client.get(f"/api/sessions/{sid}/archive").json()
    assert after == before
    assert all(e["novelty"] is None for e in after["entries"])  # a random archive has none


@pytest.mark.parametrize("mode", ["swarm-chemistry", "hil-rand"])
def test_archive_of_a_mode_without_vectors_is_a_409(client: TestClient, mode: str) -> None:
    sid = client.post("/api/sessions", json={"mode": mode, "steps": 40}).json()["id"]
    r = client.get(f"/api/sessions/{sid}/archive")
    assert r.status_code == 409
    assert "only hil-ns and automated sessions have an archive" in r.json()["detail"]


def test_archive_of_an_unknown_session_is_a_404(client: TestClient) -> None:
    r = client.get("/api/sessions/999/archive")
    assert r.status_code == 404 and r.json()["detail"] == "session 999 does not exist"


# --- tree and goto -----------------------------------------------------------------------------


def _branched(client: TestClient) -> int:
    """0 -advance-> 1 -skip-> 2; back to 1; 1 -advance-> 3 (shown)."""
    sid = client.post("/api/sessions", json=CHEM).json()["id"]
    client.post(f"/api/sessions/{sid}/advance", json={"selected": [1, 4]})
    client.post(f"/api/sessions/{sid}/skip")
    client.post(f"/api/sessions/{sid}/back")
    client.post(f"/api/sessions/{sid}/advance", json={"selected": [0]})
    return int(sid)


def test_tree_lists_every_node_with_depth_and_generation_number(client: TestClient) -> None:
    sid = _branched(client)
    tree = client.get(f"/api/sessions/{sid}/tree").json()
    assert [(n["id"], n["parent_id"], n["origin"], n["selected"], n["depth"]) for n in tree] == [
        (0, None, "initial", [], 0),
        (1, 0, "advance", [1, 4], 1),
        (2, 1, "skip", [], 2),
        (3, 1, "advance", [0], 2),
    ]
    assert [n["generation_number"] for n in tree] == [1, 2, 3, 3]
    state = client.get(f"/api/sessions/{sid}").json()
    assert (state["generation"], state["depth"], state["generation_number"]) == (3, 2, 3)


def test_goto_jumps_to_any_node_exactly_and_is_logged(client: TestClient) -> None:
    sid = _branched(client)
    tree = ChemistryTree(CHEM["seed"])
    tree.advance(0, [1, 4])
    skipped = tree.skip(1)
    body = client.post(f"/api/sessions/{sid}/goto", json={"generation": 2}).json()
    assert (body["generation"], body["depth"], body["generation_number"]) == (2, 2, 3)
    np.testing.assert_array_equal([t["genome"] for t in body["current"]["tiles"]], skipped.genomes)
    assert [t["seed"] for t in body["current"]["tiles"]] == skipped.seeds.tolist()
    assert body["can_back"]
    root = client.post(f"/api/sessions/{sid}/goto", json={"generation": 0}).json()
    assert (root["generation"], root["generation_number"], root["can_back"]) == (0, 1, False)
    same = client.post(f"/api/sessions/{sid}/goto", json={"generation": 0}).json()
    assert same["generation"] == 0  # going where one is changes nothing
    events = client.get(f"/api/sessions/{sid}/events/export").json()["events"]
    gotos = [(e["generation"], e["detail"]) for e in events if e["kind"] == "goto"]
    assert gotos == [(3, {"to": 2, "to_depth": 2}), (2, {"to": 0, "to_depth": 0})]
    assert len(client.get(f"/api/sessions/{sid}/tree").json()) == 4  # goto adds no node


def test_goto_refuses_a_node_that_does_not_exist(client: TestClient) -> None:
    sid = _branched(client)
    r = client.post(f"/api/sessions/{sid}/goto", json={"generation": 4})
    assert r.status_code == 409  # named in the body: the tree lacks it
    assert r.json()["detail"] == "generation 4 is not a node of this session's tree (0..3)"
    r = client.post(f"/api/sessions/{sid}/goto", json={"generation": -1})
    assert r.status_code == 422 and r.json()["detail"].startswith("generation:")
    r = client.post(f"/api/sessions/{sid}/goto", json={})
    assert r.status_code == 422 and r.json()["detail"] == "generation is required"


def test_tree_and_goto_survive_a_restart(tmp_path: Path) -> None:
    with running_client(tmp_path / "data") as client:
        sid = _branched(client)
        before = client.get(f"/api/sessions/{sid}/tree").json()
    with running_client(tmp_path / "data") as client:
        assert client.get(f"/api/sessions/{sid}/tree").json() == before
        body = client.post(f"/api/sessions/{sid}/goto", json={"generation": 2}).json()
        assert body["generation"] == 2 and body["current"] is not None


@pytest.mark.parametrize("mode", ["hil-rand", "hil-ns"])
def test_tree_and_goto_belong_to_swarm_chemistry(client: TestClient, mode: str) -> None:
    body: dict[str, Any] = {"mode": mode, "steps": 40}
    if mode == "hil-ns":
        body.update(population=4, generations=1)
    sid = client.post("/api/sessions", json=body).json()["id"]
    r = client.get(f"/api/sessions/{sid}/tree")
    assert r.status_code == 409 and "only swarm-chemistry sessions" in r.json()["detail"]
    r = client.post(f"/api/sessions/{sid}/goto", json={"generation": 0})
    assert r.status_code == 409
    assert r.json()["detail"] == f"goto is not an action of a {mode} session"


def test_linear_modes_count_generations_from_one(client: TestClient) -> None:
    sid = client.post("/api/sessions", json={"mode": "hil-rand", "steps": 40}).json()["id"]
    body = client.post(f"/api/sessions/{sid}/next").json()
    assert (body["generation"], body["depth"], body["generation_number"]) == (1, None, 2)


# --- options -----------------------------------------------------------------------------------


def test_options_list_the_registered_engines_and_the_limits(client: TestClient) -> None:
    body = client.get("/api/options").json()
    assert body["modes"] == ["hil-ns", "swarm-chemistry", "hil-rand", "automated", "guided"]
    assert body["defaults"]["guided"]["representation"] == DEFAULT_GUIDED_REPRESENTATION
    names = [r["name"] for r in body["representations"]]
    assert sorted(names) == representation_names()
    assert names[0] == body["default_representation"] == "handcrafted-aware"
    by_name = {r["name"]: r for r in body["representations"]}
    quality = by_name["handcrafted"].pop("quality")
    assert by_name["handcrafted"] == {
        "name": "handcrafted",
        "available": True,
        "reason": None,
        "dim": 5,
        "type_aware": False,
    }
    assert 0 < quality["nn1_accuracy"] <= 1 and 0 < quality["triplet_accuracy"] <= 1
    assert body["clustering_methods"] == list(ALL_METHODS)
    assert body["clustering_methods"][:3] == list(METHODS)
    assert body["sources"] == list(get_args(AutomatedCreate.model_fields["source"].annotation))
    assert body["limits"]["population"] == list(LIMITS.population)
    limits = {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(LIMITS).items()}
    assert body["limits"] == limits


def test_limits_schema_has_every_limit() -> None:
    assert list(LimitsPublic.model_fields) == [f.name for f in fields(Limits)]


class _Broken:
    """A registered representation that cannot run here (its factory would fail)."""

    name = "test-broken"
    dim = 3
    type_aware = False
    requires = frozenset({"features"})

    def embed(self, batch: Any) -> Any:
        raise AssertionError("never called")


def test_an_unavailable_representation_is_flagged_with_its_reason(
    client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    from swarmatlas.representations import RepresentationError, resnet
    from swarmatlas.representations.registry import register_factory

    def fail() -> Any:
        raise RepresentationError("test-broken needs the moon")

    register_factory("test-broken", fail)
    monkeypatch.setattr(resnet, "torch_available", lambda: False)
    try:
        reps = {r["name"]: r for r in client.get("/api/options").json()["representations"]}
        assert reps["test-broken"]["available"] is False
        assert reps["test-broken"]["reason"] == "test-broken needs the moon"
        assert reps["resnet"]["available"] is False and reps["resnet"]["dim"] == 512
        assert "need PyTorch" in reps["resnet"]["reason"]
        assert reps["resnet-aware"]["type_aware"] is True
        r = client.post("/api/sessions", json={"mode": "hil-ns", "representation": "test-broken"})
        assert r.status_code == 409  # registered, but this server cannot run it
        assert r.json()["detail"] == (
            "representation 'test-broken' cannot run on this server: test-broken needs the moon"
        )
        r = client.post("/api/sessions", json={"mode": "automated", "representation": "resnet"})
        assert r.status_code == 409 and "need PyTorch" in r.json()["detail"]
        r = client.post("/api/sessions", json={"mode": "hil-ns", "representation": "nope"})
        assert r.status_code == 422 and "representation must be one of" in r.json()["detail"]
        assert client.get("/api/sessions").json() == []  # nothing was created
    finally:
        unregister("test-broken")


def test_options_follow_the_registry(client: TestClient) -> None:
    register(_Broken())  # type: ignore[arg-type]
    try:
        reps = {r["name"]: r for r in client.get("/api/options").json()["representations"]}
        assert reps["test-broken"]["available"] is True and reps["test-broken"]["dim"] == 3
    finally:
        unregister("test-broken")
    names = [r["name"] for r in client.get("/api/options").json()["representations"]]
    assert "test-broken" not in names


def test_an_automated_clustering_that_cannot_fit_is_refused_naming_samples(
    client: TestClient,
) -> None:
    body = {"mode": "automated", "samples": 100_000, "clustering": "kmedoids-exact"}
    r = client.post("/api/sessions", json=body)
    assert r.status_code == 422 and r.json()["field"] == "samples"
    assert "memory budget" in r.json()["detail"] and "kmedoids-clara" in r.json()["detail"]
    assert client.get("/api/sessions").json() == []  # nothing was created
    options = client.get("/api/options").json()
    assert "kmedoids-clara" in options["clustering_methods"]
    quality = {r["name"]: r["quality"] for r in options["representations"]}
    assert quality["ssl"]["nn1_accuracy"] > 0.5 and quality["handcrafted"]["triplet_accuracy"] > 0.5

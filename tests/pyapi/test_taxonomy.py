"""``sa.open_taxonomy`` from a data folder, an export file and a running server: the same
records from all three (a real ``swarmatlas serve`` process)."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

import swarmatlas as sa
from swarmatlas.gallery import find_behaviour
from tests.e2e_server.support import Server, free_port

pytestmark = pytest.mark.slow

TOKEN = "notebook-test-admin-token"

EXPORT = {
    "format": "swarmatlas-taxonomy",
    "version": 1,
    "taxonomy": {"name": "Notebook test", "labels": ["Snake", "Cyclic pursuit", "Unused"]},
    "discoveries": [
        {
            "label": "Snake",
            "note": "the appendix genome",
            "genome": list(find_behaviour("snake").genome),
            "seed": 3,
            "n_agents": 24,
            "steps": 80,
            "created_at": "2026-12-01T10:00:00+00:00",
        },
        {
            "label": "Cyclic pursuit",
            "note": "",
            "genome": list(find_behaviour("cyclic-pursuit").genome),
            "seed": 11,
            "n_agents": 12,
            "steps": 90,
            "created_at": "2026-12-02T11:30:00+00:00",
        },
        {
            "label": "",
            "note": "no label yet",
            "genome": [0.5, -0.5, 1.0, 0.2, -0.3, 0.4, 0.9, -1.0, 8 / 24],
            "seed": 0,
            "n_agents": 24,
            "steps": 50,
            "created_at": "2026-12-03T09:15:00+00:00",
        },
    ],
}


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    data = tmp_path_factory.mktemp("pyapi") / "data"
    # with an admin token, as a shared server has: the URL source must send it
    srv = Server(data, workers=0, env={"SWARMATLAS_ADMIN_TOKEN": TOKEN}, token=TOKEN).start()
    try:
        yield srv
    finally:
        srv.stop()


@pytest.fixture(scope="module")
def imported(server: Server) -> int:
    return int(server.post("/api/taxonomies/import", EXPORT, status=201)["id"])


def test_the_three_sources_give_the_same_records(
    server: Server, imported: int, tmp_path: Path
) -> None:
    export = tmp_path / "taxonomy.json"
    export.write_bytes(server.fetch(f"/api/taxonomies/{imported}/export"))

    from_url = sa.open_taxonomy(server.url, taxonomy=imported, token=TOKEN)
    from_folder = sa.open_taxonomy(server.data_dir, taxonomy="Notebook test")
    from_db_file = sa.open_taxonomy(server.data_dir / "swarmatlas.db", taxonomy=imported)
    from_file = sa.open_taxonomy(export)

    assert len(from_url) == 3
    for other in (from_folder, from_db_file, from_file):
        assert other.records == from_url.records
        assert (other.id, other.name, other.labels) == (
            imported,
            "Notebook test",
            ("Snake", "Cyclic pursuit", "Unused"),
        )
    first = from_url.records[0]
    assert first.label == "Snake" and first.note == "the appendix genome"
    assert first.genome == tuple(find_behaviour("snake").genome)
    assert (first.seed, first.n_agents, first.steps) == (3, 24, 80)
    assert (first.n_a, first.n_b) == (1, 23)  # Snake: eta = 1/24
    assert first.created_at == "2026-12-01T10:00:00+00:00"
    assert [r.label for r in from_url.with_label("Cyclic pursuit")] == ["Cyclic pursuit"]


def test_a_record_simulates_its_saved_run(server: Server, imported: int) -> None:
    record = sa.open_taxonomy(server.url, taxonomy=imported, token=TOKEN).records[1]
    run = record.simulate()
    assert run.positions.shape == (91, 12, 2) and run.seed == 11
    assert run.genome.tolist() == list(record.genome)


def test_records_as_a_dataframe(server: Server, imported: int) -> None:
    frame = sa.open_taxonomy(server.data_dir, taxonomy=imported).to_dataframe()
    assert frame.shape[0] == 3
    assert list(frame.columns[:12]) == [
        "id",
        "label",
        "note",
        "vA_l0",
        "vA_r0",
        "vA_l1",
        "vA_r1",
        "vB_l0",
        "vB_r0",
        "vB_l1",
        "vB_r1",
        "eta",
    ]
    assert frame["eta"].iloc[2] == pytest.approx(8 / 24)
    assert frame["label"].tolist() == ["Snake", "Cyclic pursuit", ""]


def test_without_pandas_the_message_names_the_notebook_extra(
    server: Server, imported: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    tax = sa.open_taxonomy(server.url, taxonomy=imported, token=TOKEN)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    with pytest.raises(ImportError, match=r"needs pandas.*swarmatlas\[notebook\]"):
        tax.to_dataframe()


def test_several_taxonomies_need_a_choice_and_the_message_lists_them(
    server: Server, imported: int
) -> None:
    listed = server.get("/api/taxonomies")
    assert len(listed) >= 2  # the default taxonomy and the imported one
    for source in (server.url, server.data_dir):
        with pytest.raises(ValueError, match=r"taxonomies: pass taxonomy=.*'Notebook test'"):
            sa.open_taxonomy(source, token=TOKEN)
        with pytest.raises(ValueError, match=r"taxonomy 'Nope' is not in .*'Notebook test'"):
            sa.open_taxonomy(source, taxonomy="Nope", token=TOKEN)


def test_a_server_with_a_token_needs_it(server: Server, imported: int) -> None:
    with pytest.raises(ValueError, match=r"answered 401 .*pass token="):
        sa.open_taxonomy(server.url, taxonomy=imported)
    with pytest.raises(ValueError, match=r"answered 401"):
        sa.open_taxonomy(server.url, taxonomy=imported, token="not-the-admin-token")


def test_bad_sources_say_what_is_allowed(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"neither a data folder, an export file nor an http"):
        sa.open_taxonomy(tmp_path / "missing")
    with pytest.raises(ValueError, match=r"not a SwarmAtlas data folder: no swarmatlas.db"):
        sa.open_taxonomy(tmp_path)
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"format": "something-else"}))
    with pytest.raises(ValueError, match=r"is not a taxonomy export"):
        sa.open_taxonomy(other)
    newer = tmp_path / "newer.json"
    newer.write_text(json.dumps({**EXPORT, "version": 3}))
    with pytest.raises(ValueError, match=r"version 3; this SwarmAtlas reads versions 1 to 2"):
        sa.open_taxonomy(newer)
    with pytest.raises(TypeError, match=r"source must be a data folder"):
        sa.open_taxonomy(42)  # type: ignore[arg-type]


def test_an_unreachable_server_is_named() -> None:
    url = f"http://127.0.0.1:{free_port()}"  # nothing listens there
    with pytest.raises(ValueError, match=rf"cannot reach {url}/api/taxonomies"):
        sa.open_taxonomy(url)


def test_it_reads_every_version_the_store_writes() -> None:
    from swarmatlas.pyapi import taxonomy
    from swarmatlas.store import exchange

    assert taxonomy.EXPORT_VERSION == exchange.EXPORT_VERSION
    rec = {**EXPORT["discoveries"][0], "n_a": 12, "n_b": 12, "mode": None, "session_id": None}
    rec |= {"generation": None, "tile": None}
    for version in ({}, {"version": 1}, {"version": 2}):
        old = {"format": "swarmatlas-taxonomy", "taxonomy": EXPORT["taxonomy"], **version}
        got = taxonomy.from_export({**old, "discoveries": [rec]}, source="file")
        assert got.records[0].seed == 3 and got.records[0].lineage == ()

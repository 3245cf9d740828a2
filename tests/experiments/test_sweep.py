"""The whole automated-sweep path in --quick mode: runs, clusterings, renders, sessions, table.

One sweep (two representations, one seed, both sources, all three methods) is built once for
the module through the command line, then checked from the results folder, the database and a
running server, as a person labelling it in the browser would see it.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from sqlmodel import Session

from swarmatlas.cli.experiment import add_experiment_parser
from swarmatlas.experiments.sessions import open_store
from swarmatlas.experiments.table import sweep_table
from swarmatlas.search.runs import read_archive
from swarmatlas.store import sessions as session_rows
from tests.api.support import running_client

REPS = "handcrafted,learned-aware"
ARGS = [
    "experiment",
    "automated",
    "--quick",
    "--representations",
    REPS,
    "--seeds",
    "0",
    "--render-size",
    "64",
    "--frame-every",
    "20",
    "--no-progress",
]


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    add_experiment_parser(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return int(args.func(args))


@pytest.fixture(scope="module")
def sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    root = tmp_path_factory.mktemp("sweep")
    out, data = root / "results", root / "data"
    assert _run([*ARGS, "--out", str(out), "--data-dir", str(data)]) == 0
    return out, data


def test_every_run_and_taxonomy_is_on_disk(sweep: tuple[Path, Path]) -> None:
    out, data = sweep
    for rep in REPS.split(","):
        assert len(read_archive(out / "runs" / rep / "novelty-s0")) == 20 * 5
        assert len(read_archive(out / "runs" / rep / "random-s0")) == 500
        for source in ("novelty", "random"):
            for method in ("kmedoids", "hierarchical", "spectral"):
                tax = json.loads(
                    (out / "taxonomies" / rep / f"{source}-s0" / f"{method}.json").read_text()
                )
                assert tax["key"] == f"{rep}/{source}/{method}/s0"
                assert len(tax["representatives"]) == 20
                assert sum(m["size"] for m in tax["representatives"]) == tax["archive_size"]
    times = json.loads((out / "times.json").read_text())
    assert times["rendered"] > 20
    assert len(list((data / "renders").glob("*.gif"))) == times["rendered"]


def test_rerunning_skips_finished_work_and_keeps_the_sessions(sweep: tuple[Path, Path]) -> None:
    out, data = sweep
    archive = out / "runs" / "learned-aware" / "random-s0" / "archive.jsonl"
    before = archive.read_bytes(), archive.stat().st_mtime_ns
    sessions = json.loads((out / "sessions.json").read_text())["sessions"]
    assert _run([*ARGS, "--out", str(out), "--data-dir", str(data)]) == 0
    assert (archive.read_bytes(), archive.stat().st_mtime_ns) == before
    assert json.loads((out / "sessions.json").read_text())["sessions"] == sessions
    assert json.loads((out / "times.json").read_text())["rendered"] == 0
    with Session(open_store(data)) as db:
        assert len(session_rows.list_session_rows(db)) == 12
    assert _run([*ARGS[:-1], "--seeds", "1", "--out", str(out), "--no-progress"]) == 2


def test_sessions_are_ready_to_label_in_the_browser_and_fill_the_table(
    sweep: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    out, data = sweep
    sessions = json.loads((out / "sessions.json").read_text())["sessions"]
    sid = sessions["learned-aware/novelty/spectral/s0"]
    with running_client(data) as client:
        body = client.get(f"/api/sessions/{sid}").json()
        assert body["mode"] == "automated" and body["status"] == "ready"
        assert body["params"]["representation"] == "learned-aware"
        tiles = body["current"]["tiles"]
        assert len(tiles) == 20
        key = tiles[0]["gif_url"].rsplit("/", 1)[1]
        assert (data / "renders" / key).is_file()  # rendered by the sweep, same key
        assert client.get(tiles[0]["gif_url"]).status_code == 200
        tax_id = body["taxonomy_id"]
        for tile, label in ((0, "Aggregation"), (1, "Dispersal"), (2, "Aggregation")):
            saved = client.post(
                f"/api/taxonomies/{tax_id}/discoveries",
                json={"session_id": sid, "generation": 0, "tile": tile, "label": label},
            )
            assert saved.status_code == 201, saved.text
    table = sweep_table(open_store(data))
    cell = table["cells"]["NS aware"]["Learned spectral"]
    assert (cell["counts"], cell["mean"], cell["se"], cell["n"]) == ([2], 2.0, 0.0, 1)
    assert table["cells"]["NS agnostic"]["Hand-crafted kmedoids"]["unlabelled"] == 1
    assert table["cells"]["NS agnostic"]["ResNet18 kmedoids"]["n"] == 0
    assert _run(["experiment", "table", "--data-dir", str(data)]) == 0
    assert "2.00 ± 0.00 (1)" in capsys.readouterr().out

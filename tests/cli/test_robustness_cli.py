"""``swarmatlas robustness``: a report from a taxonomy file or a data folder; bad input exits 2."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from sqlmodel import Session

from swarmatlas.cli import main
from swarmatlas.gallery import gallery
from swarmatlas.store import taxonomies
from swarmatlas.store.db import init_db, make_engine

SPIRAL = next(b for b in gallery() if b.name == "Spiral")
GRID = [
    "--seeds",
    "0-1",
    "--sizes",
    "12,24",
    "--noise",
    "0",
    "--gain-spread",
    "0",
    "--delay",
    "0",
    "--steps",
    "200",
]


def _taxonomy_file(tmp_path: Path, names: list[str]) -> Path:
    chosen = [b for b in gallery() if b.name in names]
    doc = {
        "format": "swarmatlas-taxonomy",
        "version": 1,
        "taxonomy": {"name": "t", "labels": names},
        "discoveries": [
            {"genome": list(b.genome), "seed": 0, "n_agents": 24, "steps": 200, "label": b.name}
            for b in chosen
        ],
    }
    path = tmp_path / "taxonomy.json"
    path.write_text(json.dumps(doc))
    return path


def test_a_genome_judged_by_a_taxonomy_file_gives_csv_and_json(tmp_path, capsys) -> None:
    tax = _taxonomy_file(tmp_path, ["Spiral", "Milling", "Dispersal"])
    genome = ",".join(str(x) for x in SPIRAL.genome)
    out = tmp_path / "r.json"
    args = ["robustness", "--genome", genome, "--taxonomy", str(tax), "--label", "Spiral", *GRID]
    assert main([*args, "--csv", "-", "--json", str(out)]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert [int(r["n_agents"]) for r in rows] == [12, 24]
    assert all(r["rule"] == "classifier" and r["label"] == "Spiral" for r in rows)
    first = json.loads(out.read_text())
    assert main([*args, "--json", str(out)]) == 0  # the same request: the same numbers
    second = json.loads(out.read_text())
    assert first["conditions"] == second["conditions"] and first["vectors"] == second["vectors"]


def test_a_discovery_in_a_data_folder_is_judged_by_its_taxonomy(tmp_path, capsys) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'swarmatlas.db'}")
    init_db(engine)
    with Session(engine) as db:
        tax = taxonomies.create_taxonomy(db, name="t", labels=["Spiral"])
        assert tax.id is not None
        disc = taxonomies.create_discovery(
            db,
            taxonomy_id=tax.id,
            genome=list(SPIRAL.genome),
            seed=3,
            n_agents=24,
            steps=200,
            label="Spiral",
        )
    engine.dispose()
    code = main(
        ["robustness", "--discovery", str(disc.id), "--data", str(tmp_path), *GRID, "--json", "-"]
    )
    assert code == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["discovery"]["id"] == disc.id and doc["discovery"]["seed"] == 3
    assert doc["judge"]["rule"] == "distance" and "1 label" in doc["judge"]["reason"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--sizes", "1,24"], "sizes"),
        (["--noise", "1.5"], "noise"),
        (["--delay", "500"], "delays"),
        (["--gain-spread", "0.9"], "gain_spreads"),
        (["--taxonomy", "/no/such/file.json"], "cannot read"),
        (["--representation", "nope"], "unknown representation"),
        (["--discovery", "1"], "either --discovery"),
    ],
)
def test_bad_input_exits_2_naming_what_is_wrong(tmp_path, capsys, extra, message) -> None:
    tax = _taxonomy_file(tmp_path, ["Spiral", "Milling"])
    genome = ",".join(str(x) for x in SPIRAL.genome)
    args = ["robustness", "--genome", genome, "--taxonomy", str(tax), *GRID, *extra]
    assert main(args) == 2
    assert message in capsys.readouterr().err


def test_an_unknown_discovery_or_folder_exits_2(tmp_path, capsys) -> None:
    assert main(["robustness", "--discovery", "5", "--data", str(tmp_path)]) == 2
    assert "no SwarmAtlas database" in capsys.readouterr().err
    engine = make_engine(f"sqlite:///{tmp_path / 'swarmatlas.db'}")
    init_db(engine)
    engine.dispose()
    assert main(["robustness", "--discovery", "5", "--data", str(tmp_path)]) == 2
    assert "5" in capsys.readouterr().err

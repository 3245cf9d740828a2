"""Reading human labels from a taxonomy export, and the ``train`` command line."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.cli.train import add_train_parser
from swarmatlas.representations.learned import learned
from swarmatlas.training.labels import LabelsError, labelled_captures, parse_export, read_export

CYCLIC = [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]
AGGREGATION = [-0.7, -1.0, 1.0, -1.0, -0.7, -1.0, 1.0, -1.0, 0.5]
DISPERSAL = [0.2, 0.7, -0.5, -0.1, 0.2, 0.7, -0.5, -0.1, 0.5]


def export(rows: list[tuple[str, list[float], int]], steps: int = 80) -> dict:
    return {
        "format": "swarmatlas-taxonomy",
        "version": 1,
        "taxonomy": {"name": "t", "labels": sorted({r[0] for r in rows if r[0]})},
        "discoveries": [
            {"label": label, "genome": g, "seed": s, "n_agents": 12, "steps": steps}
            for label, g, s in rows
        ],
    }


def test_export_parsing_skips_unlabelled_and_names_bad_rows() -> None:
    runs = parse_export(export([("Cyclic", CYCLIC, 0), ("", AGGREGATION, 1)]))
    assert [(r.label, r.seed, r.n_agents) for r in runs] == [("Cyclic", 0, 12)]
    with pytest.raises(LabelsError, match="not a SwarmAtlas taxonomy export"):
        parse_export({"format": "other"})
    bad = export([("Cyclic", CYCLIC, 0), ("Broken", [0.1] * 8, 0)])
    with pytest.raises(LabelsError, match="discovery 1 \\('Broken'\\)"):
        parse_export(bad)


def test_labelled_runs_are_simulated_into_captures(tmp_path: Path) -> None:
    path = tmp_path / "export.json"
    path.write_text(json.dumps(export([("Cyclic", CYCLIC, 0), ("Aggregation", AGGREGATION, 2)])))
    images, labels = labelled_captures(read_export(path))
    assert images.shape == (2, 50, 50) and images.dtype == np.uint8
    assert labels == ["Cyclic", "Aggregation"]
    assert images.max() > 0
    with pytest.raises(LabelsError, match="no such file"):
        read_export(tmp_path / "missing.json")


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    add_train_parser(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return int(args.func(args))


def test_train_commands_build_a_dataset_and_weights_with_a_card(tmp_path: Path) -> None:
    data, out = tmp_path / "ds", tmp_path / "w.npz"
    assert (
        _run(
            [
                "train",
                "dataset",
                "--out",
                str(data),
                "--size",
                "12",
                "--steps",
                "60",
                "--no-progress",
            ]
        )
        == 0
    )
    labels = tmp_path / "export.json"
    rows = [("Cyclic", CYCLIC, s) for s in range(3)] + [
        ("Aggregation", AGGREGATION, s) for s in range(3)
    ]
    rows += [("Dispersal", DISPERSAL, 0), ("Random", CYCLIC, 9)]
    labels.write_text(json.dumps(export(rows, steps=60)))
    assert (
        _run(
            [
                "train",
                "embedding",
                "--data",
                str(data),
                "--out",
                str(out),
                "--epochs",
                "2",
                "--batch-size",
                "8",
                "--threads",
                "1",
                "--labels",
                str(labels),
                "--label-epochs",
                "2",
                "--label-triplets",
                "2",
                "--no-progress",
            ]
        )
        == 0
    )
    card = json.loads(out.with_suffix(".json").read_text())
    assert card["dataset"]["size"] == 12 and card["stage1"]["epochs_run"] == 2
    assert card["stage2"]["labelled"] == 8
    assert card["command"].startswith("swarmatlas train embedding --data")
    vec = learned(out).embed_images(np.zeros((1, 50, 50), dtype=np.uint8))
    assert vec.shape == (1, 5)
    assert _run(["train", "embedding", "--data", str(tmp_path / "none"), "--out", str(out)]) == 2


def test_the_label_stage_runs_from_a_sessions_taxonomy(tmp_path: Path) -> None:
    """``train embedding --session ID --data-dir DATA``: the session's taxonomy is the export."""
    from sqlmodel import Session

    from swarmatlas.cli.train import session_labels
    from swarmatlas.store import sessions as session_rows
    from swarmatlas.store import taxonomies
    from swarmatlas.store.db import init_db, make_engine

    data = tmp_path / "data"
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    init_db(engine)
    with Session(engine) as db:
        tax = taxonomies.create_taxonomy(db, name="mine", labels=[])
        assert tax.id is not None
        sid = session_rows.create_session_row(
            db, mode="hil-rand", seed=0, taxonomy_id=tax.id, params={}
        ).id
        for label, genome in (("Cyclic", CYCLIC), ("Cyclic", CYCLIC), ("", DISPERSAL)):
            taxonomies.create_discovery(
                db, taxonomy_id=tax.id, genome=genome, seed=1, n_agents=12, steps=60, label=label
            )
    engine.dispose()
    assert sid is not None
    runs = session_labels(data, sid)
    assert [(r.label, r.n_agents) for r in runs] == [("Cyclic", 12), ("Cyclic", 12)]
    with pytest.raises(LabelsError, match="session 99 does not exist"):
        session_labels(data, 99)
    with pytest.raises(LabelsError, match="needs --data-dir"):
        session_labels(None, sid)
    assert (
        _run(
            [
                "train",
                "embedding",
                "--data",
                str(tmp_path),
                "--out",
                "x.npz",
                "--session",
                "99",
                "--data-dir",
                str(data),
            ]
        )
        == 2
    )

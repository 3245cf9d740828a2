"""Table I statistics: distinct labels per session, mean and standard error over seeds."""

from __future__ import annotations

import math
from pathlib import Path

from sqlmodel import Session

from swarmatlas.experiments.sessions import open_store, sweep_taxonomy_id
from swarmatlas.experiments.table import format_table, sweep_table
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies

GENOME = [0.1] * 8 + [0.5]


def _session(db: Session, tax: int, seed: int, labels: list[str], method: str = "kmedoids") -> None:
    params = {
        "sweep": {
            "key": f"handcrafted/random/{method}/s{seed}",
            "family": "handcrafted",
            "aware": False,
            "method": method,
            "source": "random",
            "seed": seed,
        }
    }
    row = session_rows.create_session_row(
        db, mode="automated", seed=seed, taxonomy_id=tax, params=params
    )
    for label in labels:
        taxonomies.create_discovery(
            db,
            taxonomy_id=tax,
            genome=GENOME,
            seed=0,
            n_agents=24,
            steps=1200,
            label=label,
            session_id=row.id,
            mode="automated",
        )


def test_cells_average_distinct_labels_over_labelled_seeds(tmp_path: Path) -> None:
    engine = open_store(tmp_path)
    with Session(engine) as db:
        tax = sweep_taxonomy_id(db)
        assert sweep_taxonomy_id(db) == tax  # found again, not duplicated
        _session(db, tax, 0, ["Milling", "Milling", "Dispersal"])  # 2 distinct
        _session(db, tax, 1, ["Milling", "Dispersal", "Aggregation", "Snake", "Random"])  # 4
        _session(db, tax, 2, [])  # not labelled yet
        session_rows.create_session_row(db, mode="hil-ns", seed=0, taxonomy_id=tax, params={})
    table = sweep_table(engine)
    cell = table["cells"]["Random agnostic"]["Hand-crafted kmedoids"]
    assert cell["counts"] == [2, 4] and cell["n"] == 2 and cell["unlabelled"] == 1
    assert cell["mean"] == 3.0
    assert math.isclose(cell["se"], math.sqrt(2.0) / math.sqrt(2.0))
    assert [r["title"] for r in table["rows"]] == [
        "NS agnostic",
        "NS aware",
        "Random agnostic",
        "Random aware",
    ]
    assert len(table["columns"]) == 9
    text = format_table(table)
    assert "| Random agnostic | 3.00 ± 1.00 (2) |" in text
    assert text.count("\n") == 6


def test_guided_gets_its_columns_only_when_the_sweep_ran_it(tmp_path: Path) -> None:
    engine = open_store(tmp_path)
    with Session(engine) as db:
        tax = sweep_taxonomy_id(db)
        _session(db, tax, 0, ["Milling"])
    assert "guided" not in {c["method"] for c in sweep_table(engine)["columns"]}
    with Session(engine) as db:
        _session(db, tax, 0, ["Milling", "Snake", "Random"], method="guided")
    table = sweep_table(engine)
    titles = [c["title"] for c in table["columns"]]
    assert len(titles) == 12  # the paper's 9, then guided for each family
    assert titles[:4] == [
        "Hand-crafted kmedoids",
        "Hand-crafted hierarchical",
        "Hand-crafted spectral",
        "Hand-crafted guided",
    ]
    cell = table["cells"]["Random agnostic"]["Hand-crafted guided"]
    assert cell["counts"] == [2]
    assert table["cells"]["Random agnostic"]["Hand-crafted kmedoids"]["counts"] == [1]

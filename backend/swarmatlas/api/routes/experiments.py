"""``GET /api/experiments/automated/table``: the paper's Table I from the sweep's labels.

A thin reshaping of :func:`swarmatlas.experiments.table.sweep_table` (which does the counting)
into typed rows, columns and a flat list of cells, titled as in the paper. With no sweep in the
database every cell is there, empty (``n = 0``, ``mean = se = null``).
"""

from __future__ import annotations

from typing import Any, Literal

from fastapi import APIRouter
from pydantic import BaseModel, Field

from swarmatlas.api.deps import DbDep, ServicesDep
from swarmatlas.experiments.sessions import SWEEP_TAXONOMY
from swarmatlas.experiments.table import sweep_table
from swarmatlas.store import taxonomies

router = APIRouter(prefix="/experiments", tags=["experiments"])

#: The paper's titles (Table I).
FAMILY_TITLES = {
    "ssl": "Self-Supervised Embedding",
    "handcrafted": "Hand-Crafted Features",
    "learned": "Learned Embedding",
    "resnet": "Pretrained ResNet18",
}
METHOD_TITLES = {"kmedoids": "k-Medoids", "hierarchical": "Hierarchical", "spectral": "Spectral"}
SOURCE_TITLES = {"novelty": "NS", "random": "Random"}


class SweepRowPublic(BaseModel):
    key: str = Field(description='"<source>-<agnostic|aware>", e.g. "novelty-aware"')
    source: Literal["novelty", "random"]
    aware: bool
    title: str = Field(description='the paper\'s row label, e.g. "Aware NS"')


class SweepColumnPublic(BaseModel):
    key: str = Field(description='"<family>-<method>", e.g. "learned-spectral"')
    family: str
    family_title: str = Field(description='e.g. "Hand-Crafted Features"')
    method: str
    method_title: str = Field(description='e.g. "k-Medoids"')


class SweepCellPublic(BaseModel):
    """Distinct-behaviour counts of one (row, column) over its seeds' sessions."""

    row: str = Field(description="the row's key")
    column: str = Field(description="the column's key")
    mean: float | None = Field(description="mean distinct labels over the labelled sessions")
    se: float | None = Field(description="standard error (sample std / sqrt(labelled)); 0 for one")
    n: int = Field(description="sessions (seeds) of the cell, labelled or not")
    labelled: int = Field(description="sessions with at least one saved label (mean/se use these)")
    unlabelled: int = Field(description="sessions with no saved label yet")
    counts: list[int] = Field(description="distinct labels of each labelled session")
    session_ids: list[int] = Field(description="every session of the cell, ascending")
    unlabelled_session_ids: list[int] = Field(description="the sessions left to label")


class SweepTablePublic(BaseModel):
    """The paper's Table I: rows (NS | Random) x (agnostic | aware), columns family x method."""

    taxonomy: str = Field(description="the taxonomy the sweep's labels are saved into")
    taxonomy_id: int | None = Field(description="its id; null before any sweep created it")
    rows: list[SweepRowPublic]
    columns: list[SweepColumnPublic]
    cells: list[SweepCellPublic] = Field(description="one per (row, column), row-major")


def table_public(table: dict[str, Any], *, taxonomy_id: int | None = None) -> SweepTablePublic:
    """``sweep_table(engine)``'s JSON -> the typed schema (keys, the paper's titles, flat cells)."""
    rows = [
        SweepRowPublic(
            key=f"{r['source']}-{'aware' if r['aware'] else 'agnostic'}",
            source=r["source"],
            aware=r["aware"],
            title=f"{'Aware' if r['aware'] else 'Agnostic'} {SOURCE_TITLES[r['source']]}",
        )
        for r in table["rows"]
    ]
    columns = [
        SweepColumnPublic(
            key=f"{c['family']}-{c['method']}",
            family=c["family"],
            family_title=FAMILY_TITLES.get(c["family"], c["family"]),
            method=c["method"],
            method_title=METHOD_TITLES.get(c["method"], c["method"]),
        )
        for c in table["columns"]
    ]
    cells = []
    for r, row in zip(table["rows"], rows, strict=True):
        for c, col in zip(table["columns"], columns, strict=True):
            cell = table["cells"][r["title"]][c["title"]]
            pending = sorted(cell["unlabelled_sessions"])
            cells.append(
                SweepCellPublic(
                    row=row.key,
                    column=col.key,
                    mean=cell["mean"],
                    se=cell["se"],
                    n=cell["n"] + cell["unlabelled"],
                    labelled=cell["n"],
                    unlabelled=cell["unlabelled"],
                    counts=cell["counts"],
                    session_ids=sorted([*cell["sessions"], *pending]),
                    unlabelled_session_ids=pending,
                )
            )
    return SweepTablePublic(
        taxonomy=SWEEP_TAXONOMY, taxonomy_id=taxonomy_id, rows=rows, columns=columns, cells=cells
    )


@router.get("/automated/table", response_model=SweepTablePublic)
def read_automated_table(services: ServicesDep, db: DbDep) -> SweepTablePublic:
    """Table I from the labels saved so far into the sweep's sessions (``swarmatlas experiment
    automated --data-dir`` creates them): mean ± standard error of distinct behaviours."""
    tax_id = next((t.id for t in taxonomies.list_taxonomies(db) if t.name == SWEEP_TAXONOMY), None)
    return table_public(sweep_table(services.engine), taxonomy_id=tax_id)

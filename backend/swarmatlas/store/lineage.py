"""Lineage: where an imported taxonomy or discovery came from (keyword-only access).

An export carries its ``provenance`` (:class:`Provenance`: the source taxonomy, the exporting
host and app version, the export time) and, per discovery, the lineage it had there. An import
writes one :class:`~swarmatlas.store.models.LineageRecord` for the new taxonomy and one per
discovery: a new :class:`LineageStep` (when, from which file version, the source, the original
id) in front of the steps the file carried, so a discovery shared twice names both hops.
Nothing here commits: the import's one transaction does.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from datetime import datetime
from typing import Any

from pydantic import BaseModel, Field, ValidationError
from sqlmodel import Session, col, select

from swarmatlas.store.errors import StoreError
from swarmatlas.store.models import LineageRecord

#: The most steps kept per taxonomy or discovery (the oldest go first): a file cannot make a
#: row grow without bound.
MAX_STEPS = 32
_TEXT = 200


class Provenance(BaseModel):
    """Where an export was made: ``taxonomy_id`` / ``taxonomy_name`` of the source taxonomy,
    the exporting ``host`` and ``app_version``, ``exported_at`` (UTC). Old exports (format 1)
    have only the taxonomy's id and name; any field may be missing."""

    app: str | None = Field(default=None, max_length=_TEXT)
    app_version: str | None = Field(default=None, max_length=_TEXT)
    host: str | None = Field(default=None, max_length=_TEXT)
    exported_at: datetime | None = None
    taxonomy_id: int | None = None
    taxonomy_name: str | None = Field(default=None, max_length=_TEXT)


class LineageStep(BaseModel):
    """One import: when (``imported_at``, UTC), the ``format_version`` of the file read, its
    ``file`` name when known, the ``source`` it named and the ``original_id`` of the discovery
    there (None for a taxonomy's own step) and the ``original_session_id`` it was saved from
    there (a session of the source's data folder, not of this one)."""

    imported_at: datetime
    format_version: int
    file: str | None = Field(default=None, max_length=_TEXT)
    source: Provenance
    original_id: int | None = None
    original_session_id: int | None = None


def check_steps(value: Any, *, where: str) -> list[dict[str, Any]]:
    """A file's lineage list (missing: none) checked step by step, as JSON-ready dicts."""
    if value is None:
        return []
    if not isinstance(value, list):
        raise StoreError(f"{where} must be a list of lineage steps", field=where)
    out = []
    for i, raw in enumerate(value):
        try:
            out.append(LineageStep.model_validate(raw).model_dump(mode="json"))
        except ValidationError as exc:
            first = exc.errors()[0]
            loc = ".".join(str(x) for x in first["loc"])
            message = f"{where}[{i}].{loc}: {first['msg']}"
            raise StoreError(message, field=where) from None
    return out


def new_steps(step: LineageStep, earlier: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """``step`` in front of the ``earlier`` ones, at most :data:`MAX_STEPS` in all."""
    return [step.model_dump(mode="json"), *earlier][:MAX_STEPS]


def add_lineage(
    db: Session, *, taxonomy_id: int, discovery_id: int | None, steps: list[dict[str, Any]]
) -> None:
    """Record the lineage of a taxonomy (``discovery_id`` None) or of one discovery (no commit)."""
    db.add(LineageRecord(taxonomy_id=taxonomy_id, discovery_id=discovery_id, steps=steps))


def taxonomy_lineage(db: Session, *, taxonomy_id: int) -> list[dict[str, Any]]:
    """The taxonomy's own steps (empty: made here)."""
    row = db.exec(
        select(LineageRecord).where(
            LineageRecord.taxonomy_id == taxonomy_id, col(LineageRecord.discovery_id).is_(None)
        )
    ).first()
    return list(row.steps) if row is not None else []


def discovery_lineages(db: Session, *, discovery_ids: Iterable[int]) -> dict[int, list[Any]]:
    """Discovery id -> its steps, for those of ``discovery_ids`` that were imported."""
    ids = list(discovery_ids)
    if not ids:
        return {}
    rows = db.exec(select(LineageRecord).where(col(LineageRecord.discovery_id).in_(ids))).all()
    return {int(r.discovery_id): list(r.steps) for r in rows if r.discovery_id is not None}

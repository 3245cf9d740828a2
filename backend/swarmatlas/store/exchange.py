"""Taxonomy export (JSON, CSV) and import (the JSON export round-trips).

JSON layout::

    {"format": "swarmatlas-taxonomy", "version": 1,
     "taxonomy": {"name": str, "labels": [str, ...]},
     "discoveries": [{"label", "note", "genome": [9 floats], "seed", "n_agents", "n_a", "n_b",
                      "steps", "mode", "session_id", "generation", "tile", "created_at"}, ...]}

The CSV has one row per discovery, the genome spread over the columns ``vA_l0 .. eta``.
"""

from __future__ import annotations

import csv
import io
from datetime import datetime
from typing import Any

from sqlmodel import Session

from swarmatlas.config import LIMITS
from swarmatlas.genome import GENE_NAMES, GenomeError, agent_counts, validate_genome
from swarmatlas.store import taxonomies as repo
from swarmatlas.store.models import Discovery, Taxonomy

EXPORT_FORMAT = "swarmatlas-taxonomy"
EXPORT_VERSION = 1
CSV_COLUMNS: tuple[str, ...] = (
    "id",
    "label",
    "note",
    *GENE_NAMES,
    "seed",
    "n_agents",
    "n_a",
    "n_b",
    "steps",
    "mode",
    "session_id",
    "generation",
    "tile",
    "created_at",
)


def discovery_record(disc: Discovery) -> dict[str, Any]:
    """One discovery as a flat, JSON-ready dict (the export's row)."""
    n_a, n_b = agent_counts(disc.genome[8], disc.n_agents)
    return {
        "id": disc.id,
        "label": disc.label,
        "note": disc.note,
        "genome": list(disc.genome),
        "seed": disc.seed,
        "n_agents": disc.n_agents,
        "n_a": n_a,
        "n_b": n_b,
        "steps": disc.steps,
        "mode": disc.mode,
        "session_id": disc.session_id,
        "generation": disc.generation,
        "tile": disc.tile,
        "created_at": disc.created_at.isoformat(),
    }


def export_json(db: Session, *, taxonomy_id: int) -> dict[str, Any]:
    tax = repo.get_taxonomy(db, taxonomy_id=taxonomy_id)
    return {
        "format": EXPORT_FORMAT,
        "version": EXPORT_VERSION,
        "taxonomy": {"id": tax.id, "name": tax.name, "labels": list(tax.labels)},
        "discoveries": [
            discovery_record(d) for d in repo.list_discoveries(db, taxonomy_id=taxonomy_id)
        ],
    }


def export_csv(db: Session, *, taxonomy_id: int) -> str:
    data = export_json(db, taxonomy_id=taxonomy_id)
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(CSV_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for rec in data["discoveries"]:
        row = {k: v for k, v in rec.items() if k != "genome"}
        row.update(
            {name: repr(float(v)) for name, v in zip(GENE_NAMES, rec["genome"], strict=True)}
        )
        writer.writerow({k: "" if row.get(k) is None else row[k] for k in CSV_COLUMNS})
    return out.getvalue()


def _int_field(rec: dict[str, Any], name: str, where: str, lo: int, hi: int) -> int:
    value = rec.get(name)
    if not isinstance(value, int) or isinstance(value, bool) or not lo <= value <= hi:
        raise repo.StoreError(f"{where}.{name} must be an integer in [{lo}, {hi}], got {value!r}")
    return value


def _optional_int(rec: dict[str, Any], name: str, where: str) -> int | None:
    value = rec.get(name)
    if value is None:
        return None
    if not isinstance(value, int) or isinstance(value, bool):
        raise repo.StoreError(f"{where}.{name} must be an integer or null, got {value!r}")
    return value


def _check_discovery(rec: Any, i: int) -> dict[str, Any]:
    where = f"discoveries[{i}]"
    if not isinstance(rec, dict):
        raise repo.StoreError(f"{where} must be an object")
    try:
        genome = validate_genome(rec.get("genome"))  # type: ignore[arg-type]
    except GenomeError as exc:
        raise repo.StoreError(f"{where}.genome: {exc}") from None
    created = rec.get("created_at")
    try:
        created_at = datetime.fromisoformat(created) if isinstance(created, str) else None
    except ValueError:
        raise repo.StoreError(f"{where}.created_at must be an ISO 8601 time") from None
    label, note = rec.get("label") or "", rec.get("note") or ""
    if not isinstance(label, str) or not isinstance(note, str):
        raise repo.StoreError(f"{where}.label and .note must be texts")
    mode = rec.get("mode")
    return {
        "genome": genome.tolist(),
        "seed": _int_field(rec, "seed", where, *LIMITS.seed),
        "n_agents": _int_field(rec, "n_agents", where, *LIMITS.agents),
        "steps": _int_field(rec, "steps", where, *LIMITS.steps),
        "label": label,
        "note": note,
        "mode": mode if isinstance(mode, str) else None,
        "session_id": _optional_int(rec, "session_id", where),
        "generation": _optional_int(rec, "generation", where),
        "tile": _optional_int(rec, "tile", where),
        "created_at": created_at,
    }


def import_json(db: Session, *, payload: Any, name: str | None = None) -> Taxonomy:
    """Create a new taxonomy from an export; everything is checked before anything is written."""
    if not isinstance(payload, dict) or payload.get("format") != EXPORT_FORMAT:
        raise repo.StoreError(f"format must be {EXPORT_FORMAT!r} (a JSON taxonomy export)")
    if payload.get("version") != EXPORT_VERSION:
        raise repo.StoreError(f"version must be {EXPORT_VERSION}, got {payload.get('version')!r}")
    tax_in = payload.get("taxonomy")
    if not isinstance(tax_in, dict) or not isinstance(tax_in.get("labels"), list):
        raise repo.StoreError("taxonomy must be an object with a name and a list of labels")
    discoveries = payload.get("discoveries")
    if not isinstance(discoveries, list):
        raise repo.StoreError("discoveries must be a list")
    checked = [_check_discovery(rec, i) for i, rec in enumerate(discoveries)]
    tax_name = name or str(tax_in.get("name") or "Imported taxonomy")
    tax = repo.create_taxonomy(db, name=tax_name, labels=[str(x) for x in tax_in["labels"]])
    assert tax.id is not None
    for rec in checked:
        repo.create_discovery(db, taxonomy_id=tax.id, **rec)
    db.refresh(tax)
    return tax

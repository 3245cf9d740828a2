"""Taxonomy and discovery export (JSON, CSV) and import, with lineage (the JSON round-trips).

JSON layout (format version 2)::

    {"format": "swarmatlas-taxonomy", "version": 2,
     "provenance": {"app", "app_version", "host", "exported_at", "taxonomy_id", "taxonomy_name"},
     "taxonomy": {"id", "name": str, "labels": [str, ...], "lineage": [step, ...]},
     "models": [model_ref, ...],
     "discoveries": [{"id", "label", "note", "model": model_ref, "genome": [L floats], "seed",
                      "n_agents", "counts": [M ints], "n_a", "n_b", "steps", "mode",
                      "session_id", "generation", "tile", "created_at",
                      "lineage": [step, ...]}, ...]}

``model_ref`` is a preset's name (``"paper"`` too) or a user's model as its JSON object
(:mod:`swarmatlas.store.exchange_models`); a record without one imports as the paper's.

One discovery's file is ``{"format": "swarmatlas-discovery", "version": 2, "provenance",
"discovery": {...one record as above...}}``. Version 1 (and an old export with no version) is
the taxonomy layout without provenance and lineage; it still imports. A version newer than
:data:`EXPORT_VERSION` is refused, naming both. A lineage step is
:class:`swarmatlas.store.lineage.LineageStep`.

The CSV has one row per discovery: its model, the genome as a JSON list (any model) and, for
the paper's model, spread over the columns ``vA_l0 .. eta`` too.
"""

from __future__ import annotations

import csv
import io
import json
import socket
from datetime import UTC, datetime
from typing import Any

from sqlmodel import Session

from swarmatlas import __version__
from swarmatlas.capability.resolve import model_ref
from swarmatlas.config import LIMITS
from swarmatlas.genome import GENE_NAMES
from swarmatlas.store import exchange_models, lineage
from swarmatlas.store import taxonomies as repo
from swarmatlas.store.models import Discovery, Taxonomy, utcnow

EXPORT_FORMAT = "swarmatlas-taxonomy"
DISCOVERY_FORMAT = "swarmatlas-discovery"
#: The format version written; every version up to it is read (a file without one is 1).
EXPORT_VERSION = 2
CSV_COLUMNS: tuple[str, ...] = (
    "id",
    "label",
    "note",
    "model",
    "genome",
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


def discovery_record(disc: Discovery, steps: list[Any] | None = None) -> dict[str, Any]:
    """One discovery as a flat, JSON-ready dict (the export's row); ``steps`` its lineage."""
    model = exchange_models.record_fields(disc)
    return {
        "id": disc.id,
        "label": disc.label,
        "note": disc.note,
        "model": model["model"],
        "genome": list(disc.genome),
        "seed": disc.seed,
        "n_agents": disc.n_agents,
        "counts": model["counts"],
        "n_a": model["n_a"],
        "n_b": model["n_b"],
        "steps": disc.steps,
        "mode": disc.mode,
        "session_id": disc.session_id,
        "generation": disc.generation,
        "tile": disc.tile,
        "created_at": disc.created_at.isoformat(),
        "lineage": list(steps or []),
    }


def provenance(tax: Taxonomy) -> dict[str, Any]:
    """Where an export is made: this taxonomy, this host and app version, now (UTC)."""
    return lineage.Provenance(
        app="swarmatlas",
        app_version=__version__,
        host=socket.gethostname()[:200] or None,
        exported_at=utcnow(),
        taxonomy_id=tax.id,
        taxonomy_name=tax.name,
    ).model_dump(mode="json")


def export_json(db: Session, *, taxonomy_id: int) -> dict[str, Any]:
    """The taxonomy, its discoveries and their lineage (format :data:`EXPORT_VERSION`)."""
    tax = repo.get_taxonomy(db, taxonomy_id=taxonomy_id)
    discs = repo.list_discoveries(db, taxonomy_id=taxonomy_id)
    steps = lineage.discovery_lineages(db, discovery_ids=[d.id for d in discs if d.id])
    records = [discovery_record(d, steps.get(d.id or -1)) for d in discs]
    return {
        "format": EXPORT_FORMAT,
        "version": EXPORT_VERSION,
        "provenance": provenance(tax),
        "taxonomy": {
            "id": tax.id,
            "name": tax.name,
            "labels": list(tax.labels),
            "lineage": lineage.taxonomy_lineage(db, taxonomy_id=taxonomy_id),
        },
        "models": exchange_models.models_used(records),
        "discoveries": records,
    }


def export_discovery(db: Session, *, discovery_id: int) -> dict[str, Any]:
    """One discovery as a file another taxonomy can import."""
    disc = repo.get_discovery(db, discovery_id=discovery_id)
    tax = repo.get_taxonomy(db, taxonomy_id=disc.taxonomy_id)
    steps = lineage.discovery_lineages(db, discovery_ids=[discovery_id])
    return {
        "format": DISCOVERY_FORMAT,
        "version": EXPORT_VERSION,
        "provenance": provenance(tax),
        "discovery": discovery_record(disc, steps.get(discovery_id)),
    }


def export_csv(db: Session, *, taxonomy_id: int) -> str:
    return csv_from_export(export_json(db, taxonomy_id=taxonomy_id))


def csv_from_export(data: dict[str, Any]) -> str:
    """The CSV of a JSON export: one row per discovery, its model (a name, or a user's model's
    JSON), the genome as a JSON list and, for the paper's model, over ``vA_l0 .. eta``."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(CSV_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for rec in data["discoveries"]:
        row = {k: v for k, v in rec.items() if k not in ("genome", "lineage", "counts", "model")}
        ref = rec.get("model", "paper")
        row["model"] = ref if isinstance(ref, str) else json.dumps(ref, sort_keys=True)
        row["genome"] = json.dumps([float(v) for v in rec["genome"]])
        if ref == "paper":
            genes = zip(GENE_NAMES, rec["genome"], strict=True)
            row.update({name: repr(float(v)) for name, v in genes})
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
    where = f"discoveries[{i}]" if i >= 0 else "discovery"
    if not isinstance(rec, dict):
        raise repo.StoreError(f"{where} must be an object")
    model, genome = exchange_models.check_model_and_genome(rec, where)
    created = rec.get("created_at")
    try:
        created_at = datetime.fromisoformat(created) if isinstance(created, str) else None
    except ValueError:
        raise repo.StoreError(f"{where}.created_at must be an ISO 8601 time") from None
    if created_at is not None and created_at.tzinfo is None:
        created_at = created_at.replace(tzinfo=UTC)  # a time without a zone is read as UTC
    label, note = rec.get("label") or "", rec.get("note") or ""
    if not isinstance(label, str) or not isinstance(note, str):
        raise repo.StoreError(f"{where}.label and .note must be texts")
    mode = rec.get("mode")
    n_agents = _int_field(rec, "n_agents", where, *LIMITS.agents)
    exchange_models.check_agents(model, n_agents, where)
    checked = {
        "genome": genome,
        "model": model,
        "seed": _int_field(rec, "seed", where, *LIMITS.seed),
        "n_agents": n_agents,
        "steps": _int_field(rec, "steps", where, *LIMITS.steps),
        "label": label,
        "note": note,
        "mode": mode if isinstance(mode, str) else None,
        "session_id": _optional_int(rec, "session_id", where),
        "generation": _optional_int(rec, "generation", where),
        "tile": _optional_int(rec, "tile", where),
        "created_at": created_at,
    }
    return checked | {
        "original_id": _optional_int(rec, "id", where),
        "lineage": lineage.check_steps(rec.get("lineage"), where=f"{where}.lineage"),
    }


class NewerFormatError(repo.StoreError):
    """A file written by a newer SwarmAtlas, in a format version this one cannot read."""


def file_version(payload: dict[str, Any]) -> int:
    """The format version of an export (none: 1, the first); a newer one than this SwarmAtlas
    reads is a :class:`NewerFormatError` naming both."""
    version = payload.get("version", 1)
    if version is None:
        return 1
    if isinstance(version, float) and version.is_integer():
        version = int(version)  # JSON has one kind of number: 2.0 is 2
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise repo.StoreError(
            f"version must be a format version 1..{EXPORT_VERSION}, got {version!r}",
            field="version",
        )
    if version > EXPORT_VERSION:
        raise NewerFormatError(
            f"version: the file is export format version {version}, made by a newer "
            f"SwarmAtlas; this one reads 1 to {EXPORT_VERSION}: update SwarmAtlas "
            "to import it",
            field="version",
        )
    return version


def _source(payload: dict[str, Any], tax_in: dict[str, Any] | None) -> lineage.Provenance:
    """The file's provenance; an old export's is its taxonomy's id and name."""
    raw = payload.get("provenance")
    if raw is not None:
        try:
            return lineage.Provenance.model_validate(raw)
        except ValueError as exc:
            raise repo.StoreError(f"provenance: {exc}", field="provenance") from None
    tax_in = tax_in or {}
    tax_id, tax_name = tax_in.get("id"), tax_in.get("name")
    return lineage.Provenance(
        taxonomy_id=tax_id if isinstance(tax_id, int) and not isinstance(tax_id, bool) else None,
        taxonomy_name=str(tax_name)[:200] if tax_name is not None else None,
    )


def _write_discoveries(
    db: Session,
    *,
    taxonomy_id: int,
    checked: list[dict[str, Any]],
    step: lineage.LineageStep,
) -> list[Discovery]:
    """Add checked records with their lineage (no commit)."""
    out = []
    for rec in checked:
        fields: dict[str, Any] = {
            k: v for k, v in rec.items() if k not in ("original_id", "lineage", "session_id")
        }
        here = step.model_copy(
            update={"original_id": rec["original_id"], "original_session_id": rec["session_id"]}
        )
        # a session id names a session of the source's data folder: it lives in the lineage
        disc = repo.create_discovery(
            db, taxonomy_id=taxonomy_id, session_id=None, commit=False, **fields
        )
        assert disc.id is not None
        steps = lineage.new_steps(here, rec["lineage"])
        lineage.add_lineage(db, taxonomy_id=taxonomy_id, discovery_id=disc.id, steps=steps)
        out.append(disc)
    return out


def _one_transaction(db: Session, work: Any) -> Any:
    """Run ``work()`` and commit once; any failure rolls everything back (nothing half
    imported, nothing saved before lost)."""
    try:
        result = work()
        db.commit()
    except BaseException:
        db.rollback()
        raise
    return result


def import_json(
    db: Session, *, payload: Any, name: str | None = None, file: str | None = None
) -> Taxonomy:
    """Create a new taxonomy from a taxonomy export (any version up to :data:`EXPORT_VERSION`),
    with its lineage and each discovery's; everything is checked before anything is written,
    and everything is written in one transaction. ``file``: the file's name, when known."""
    if not isinstance(payload, dict) or payload.get("format") != EXPORT_FORMAT:
        raise repo.StoreError(f"format must be {EXPORT_FORMAT!r} (a JSON taxonomy export)")
    version = file_version(payload)
    tax_in = payload.get("taxonomy")
    if not isinstance(tax_in, dict) or not isinstance(tax_in.get("labels"), list):
        raise repo.StoreError("taxonomy must be an object with a name and a list of labels")
    discoveries = payload.get("discoveries")
    if not isinstance(discoveries, list):
        raise repo.StoreError("discoveries must be a list")
    checked = [_check_discovery(rec, i) for i, rec in enumerate(discoveries)]
    earlier = lineage.check_steps(tax_in.get("lineage"), where="taxonomy.lineage")
    step = lineage.LineageStep(
        imported_at=utcnow(), format_version=version, file=file, source=_source(payload, tax_in)
    )
    tax_name = name or str(tax_in.get("name") or "Imported taxonomy")

    def work() -> Taxonomy:
        labels = [str(x) for x in tax_in["labels"]]
        tax = repo.create_taxonomy(db, name=tax_name, labels=labels, commit=False)
        assert tax.id is not None
        steps = lineage.new_steps(step, earlier)
        lineage.add_lineage(db, taxonomy_id=tax.id, discovery_id=None, steps=steps)
        _write_discoveries(db, taxonomy_id=tax.id, checked=checked, step=step)
        return tax

    tax = _one_transaction(db, work)
    db.refresh(tax)
    return tax


def import_discovery(
    db: Session, *, taxonomy_id: int, payload: Any, file: str | None = None
) -> Discovery:
    """Add one discovery file's discovery to an existing taxonomy (its label joins the label
    set), with its lineage; one transaction."""
    repo.get_taxonomy(db, taxonomy_id=taxonomy_id)
    if not isinstance(payload, dict) or payload.get("format") != DISCOVERY_FORMAT:
        raise repo.StoreError(
            f"format must be {DISCOVERY_FORMAT!r} (one discovery's file)", field="format"
        )
    version = file_version(payload)
    checked = [_check_discovery(payload.get("discovery"), -1)]
    step = lineage.LineageStep(
        imported_at=utcnow(), format_version=version, file=file, source=_source(payload, None)
    )

    def work() -> list[Discovery]:
        return _write_discoveries(db, taxonomy_id=taxonomy_id, checked=checked, step=step)

    (disc,) = _one_transaction(db, work)
    db.refresh(disc)
    return disc


def check_export(payload: Any) -> dict[str, Any]:
    """A taxonomy export read from a file, checked as an import checks it (format, version,
    every discovery), as the export layout: what a report is made from."""
    if not isinstance(payload, dict) or payload.get("format") != EXPORT_FORMAT:
        raise repo.StoreError(f"format must be {EXPORT_FORMAT!r} (a JSON taxonomy export)")
    file_version(payload)
    tax_in = payload.get("taxonomy")
    discoveries = payload.get("discoveries")
    if not isinstance(tax_in, dict) or not isinstance(discoveries, list):
        raise repo.StoreError("an export has a taxonomy object and a list of discoveries")
    records = []
    for i, rec in enumerate(discoveries):
        checked = _check_discovery(rec, i)
        created = checked["created_at"]
        model = checked["model"]
        counts = exchange_models.counts_of(model, checked["genome"], checked["n_agents"])
        records.append(
            {k: v for k, v in checked.items() if k not in ("original_id", "model")}
            | {"id": checked["original_id"], "model": model_ref(model), "counts": counts}
            | {"n_a": counts[0], "n_b": counts[1] if len(counts) > 1 else None}
            | {"created_at": created.isoformat() if created else None}
        )
    labels = [str(x) for x in tax_in.get("labels") or []]
    taxonomy = {"id": tax_in.get("id"), "name": str(tax_in.get("name") or ""), "labels": labels}
    models = exchange_models.models_used(records)
    return {**payload, "taxonomy": {**tax_in, **taxonomy}, "models": models, "discoveries": records}

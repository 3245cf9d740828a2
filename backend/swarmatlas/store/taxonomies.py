"""Taxonomies, their ordered labels and the discoveries saved under them (keyword-only access).

Errors (:mod:`swarmatlas.store.errors`): :class:`NotFoundError` (an unknown id, the message
names it), :class:`StoreError` (a request that contradicts the stored data, e.g. renaming a
label that does not exist) and :class:`NameTakenError` (a label name the taxonomy already has).
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime

from sqlmodel import Session, col, func, select

from swarmatlas.capability import CapabilityModel
from swarmatlas.config import LIMITS, PAPER_LABELS
from swarmatlas.store.errors import (
    FullError,
    InUseError,
    MissingLabelError,
    NameTakenError,
    NotFoundError,
    StoreError,
)
from swarmatlas.store.model_column import encode_model
from swarmatlas.store.models import Discovery, Taxonomy, utcnow

__all__ = ["FullError", "InUseError", "NameTakenError", "NotFoundError", "StoreError"]

#: What is stripped from both ends of a label: the ASCII whitespace the API's schema knows.
SPACE = " \t\n\r\f\v"

DEFAULT_TAXONOMY_NAME = "Paper behaviours"


def clean_text(text: str, *, field: str, max_length: int) -> str:
    """Strip a name and check it is valid text of 1..max_length characters."""
    out = text.strip(SPACE)
    try:
        out.encode("utf-8")
    except UnicodeEncodeError:
        raise StoreError(
            f"{field} must be valid Unicode text (no lone surrogates)", field=field
        ) from None
    if not out:
        raise StoreError(f"{field} must be a non-empty text", field=field)
    if len(out) > max_length:
        raise StoreError(f"{field} must be at most {max_length} characters", field=field)
    return out


def check_note(note: str) -> str:
    """A note may be empty or any valid text up to LIMITS.note_length characters."""
    try:
        note.encode("utf-8")
    except UnicodeEncodeError:
        message = "note must be valid Unicode text (no lone surrogates)"
        raise StoreError(message, field="note") from None
    if len(note) > LIMITS.note_length:
        raise StoreError(f"note must be at most {LIMITS.note_length} characters", field="note")
    return note


def clean_label(label: str, *, field: str = "label") -> str:
    """Strip a label and check it is text of 1..LIMITS.label_length characters."""
    return clean_text(label, field=field, max_length=LIMITS.label_length)


def _unique_labels(labels: Sequence[str], *, adding: bool = False) -> list[str]:
    """Cleaned labels without repeats; ``adding`` one to a taxonomy that is full is a
    ConflictError, too many in a request an error of the request."""
    out: list[str] = []
    for raw in labels:
        text = clean_label(raw, field="labels")
        if text not in out:
            out.append(text)
    if len(out) > LIMITS.labels_per_taxonomy:
        message = f"a taxonomy holds at most {LIMITS.labels_per_taxonomy} labels"
        raise FullError(message) if adding else StoreError(message, field="labels")
    return out


# --- taxonomies ------------------------------------------------------------------------------


def create_taxonomy(
    db: Session, *, name: str, labels: Sequence[str] | None = None, commit: bool = True
) -> Taxonomy:
    """A new taxonomy; ``labels=None`` seeds it with the paper's 23 behaviours plus "Random".

    ``commit=False`` only flushes (the id is set): the caller commits a batch at once.
    """
    name = clean_text(name, field="name", max_length=LIMITS.name_length)
    tax = Taxonomy(name=name, labels=_unique_labels(PAPER_LABELS if labels is None else labels))
    db.add(tax)
    if not commit:
        db.flush()
        return tax
    db.commit()
    db.refresh(tax)
    return tax


def ensure_default_taxonomy(db: Session) -> Taxonomy:
    """The first taxonomy, created (seeded with the paper's labels) when the store is empty."""
    first = db.exec(select(Taxonomy).order_by(col(Taxonomy.id))).first()
    return first if first is not None else create_taxonomy(db, name=DEFAULT_TAXONOMY_NAME)


def list_taxonomies(db: Session) -> list[Taxonomy]:
    return list(db.exec(select(Taxonomy).order_by(col(Taxonomy.id))).all())


def get_taxonomy(db: Session, *, taxonomy_id: int) -> Taxonomy:
    tax = db.get(Taxonomy, taxonomy_id)
    if tax is None:
        raise NotFoundError(f"taxonomy {taxonomy_id} does not exist")
    return tax


def _set_labels(db: Session, tax: Taxonomy, labels: list[str]) -> Taxonomy:
    tax.labels = list(labels)  # a new list so SQLAlchemy sees the change
    db.add(tax)
    db.commit()
    db.refresh(tax)
    return tax


def add_label(db: Session, *, taxonomy_id: int, label: str) -> Taxonomy:
    """Append a label (no-op when present)."""
    tax = get_taxonomy(db, taxonomy_id=taxonomy_id)
    text = clean_label(label)
    if text in tax.labels:
        return tax
    return _set_labels(db, tax, _unique_labels([*tax.labels, text], adding=True))


def rename_label(db: Session, *, taxonomy_id: int, old: str, new: str) -> Taxonomy:
    """Rename a label in place (keeps its position) and on every discovery that carries it."""
    tax = get_taxonomy(db, taxonomy_id=taxonomy_id)
    new_text = clean_label(new, field="name")
    if old not in tax.labels:
        raise NotFoundError(f"label {old!r} is not in taxonomy {taxonomy_id}")
    if new_text != old and new_text in tax.labels:
        raise NameTakenError(f"label {new_text!r} already exists; merge the labels instead")
    for disc in db.exec(
        select(Discovery).where(Discovery.taxonomy_id == taxonomy_id, Discovery.label == old)
    ):
        disc.label = new_text
        db.add(disc)
    labels = [new_text if x == old else x for x in tax.labels]
    return _set_labels(db, tax, labels)


def merge_labels(db: Session, *, taxonomy_id: int, sources: Sequence[str], into: str) -> Taxonomy:
    """Relabel every discovery of ``sources`` as ``into`` and drop the sources from the set."""
    tax = get_taxonomy(db, taxonomy_id=taxonomy_id)
    target = clean_label(into, field="into")
    if not sources:
        raise StoreError("sources must list at least one label", field="sources")
    missing = [s for s in sources if s not in tax.labels]
    if missing:
        raise MissingLabelError(f"sources {missing} are not labels of taxonomy {taxonomy_id}")
    for disc in db.exec(
        select(Discovery).where(
            Discovery.taxonomy_id == taxonomy_id, col(Discovery.label).in_(list(sources))
        )
    ):
        disc.label = target
        db.add(disc)
    labels = list(tax.labels)
    if target not in labels:
        labels.insert(labels.index(sources[0]), target)
    labels = [x for x in labels if x == target or x not in sources]
    return _set_labels(db, tax, labels)


def delete_label(db: Session, *, taxonomy_id: int, label: str) -> Taxonomy:
    """Remove an unused label; a label still carried by discoveries must be merged instead."""
    tax = get_taxonomy(db, taxonomy_id=taxonomy_id)
    if label not in tax.labels:
        raise NotFoundError(f"label {label!r} is not in taxonomy {taxonomy_id}")
    used = db.exec(
        select(func.count())
        .select_from(Discovery)
        .where(Discovery.taxonomy_id == taxonomy_id, Discovery.label == label)
    ).one()
    if used:
        raise InUseError(f"label {label!r} is used by {used} discoveries; merge it instead")
    return _set_labels(db, tax, [x for x in tax.labels if x != label])


# --- discoveries -----------------------------------------------------------------------------


def create_discovery(
    db: Session,
    *,
    taxonomy_id: int,
    genome: Sequence[float],
    seed: int,
    n_agents: int,
    steps: int,
    label: str = "",
    note: str = "",
    session_id: int | None = None,
    mode: str | None = None,
    generation: int | None = None,
    tile: int | None = None,
    created_at: datetime | None = None,
    commit: bool = True,
    model: CapabilityModel | None = None,
) -> Discovery:
    """Save a behaviour; a new label is appended to the taxonomy's label set. ``model``: the
    capability model the genome belongs to (None: the paper's), recorded with it.

    ``commit=False`` only flushes (the id is set): the caller commits a batch at once.
    """
    tax = get_taxonomy(db, taxonomy_id=taxonomy_id)
    text = clean_label(label) if label.strip() else ""
    if text and text not in tax.labels:
        tax.labels = _unique_labels([*tax.labels, text], adding=True)
        db.add(tax)
    disc = Discovery(
        taxonomy_id=taxonomy_id,
        genome=[float(x) for x in genome],
        seed=int(seed),
        n_agents=int(n_agents),
        steps=int(steps),
        label=text,
        note=check_note(note),
        session_id=session_id,
        mode=mode,
        generation=generation,
        tile=tile,
        model=encode_model(model),
        created_at=created_at or utcnow(),
    )
    db.add(disc)
    if not commit:
        db.flush()
        return disc
    db.commit()
    db.refresh(disc)
    return disc


def get_discovery(db: Session, *, discovery_id: int) -> Discovery:
    disc = db.get(Discovery, discovery_id)
    if disc is None:
        raise NotFoundError(f"discovery {discovery_id} does not exist")
    return disc


def update_discovery(
    db: Session, *, discovery_id: int, label: str | None = None, note: str | None = None
) -> Discovery:
    """Change a discovery's label and/or note; a new label joins the taxonomy."""
    disc = get_discovery(db, discovery_id=discovery_id)
    if label is not None:
        text = clean_label(label) if label.strip() else ""
        tax = get_taxonomy(db, taxonomy_id=disc.taxonomy_id)
        if text and text not in tax.labels:
            tax.labels = _unique_labels([*tax.labels, text], adding=True)
            db.add(tax)
        disc.label = text
    if note is not None:
        disc.note = check_note(note)
    db.add(disc)
    db.commit()
    db.refresh(disc)
    return disc


def delete_discovery(db: Session, *, discovery_id: int) -> Discovery:
    disc = get_discovery(db, discovery_id=discovery_id)
    db.delete(disc)
    db.commit()
    return disc


def list_discoveries(
    db: Session, *, taxonomy_id: int | None = None, session_id: int | None = None
) -> list[Discovery]:
    query = select(Discovery).order_by(col(Discovery.id))
    if taxonomy_id is not None:
        query = query.where(Discovery.taxonomy_id == taxonomy_id)
    if session_id is not None:
        query = query.where(Discovery.session_id == session_id)
    return list(db.exec(query).all())


#: The label for uninteresting behaviour. It is a label a person can save, but not a behaviour
#: discovered: discovery counts leave it out, as the paper's distinct-behaviour counts do.
UNINTERESTING_LABEL = "Random"


def discovery_count(labels: list[str]) -> int:
    """Distinct behaviours among a session's distinct labels: all but the "Random" label."""
    return sum(1 for label in labels if label.strip().lower() != UNINTERESTING_LABEL.lower())


def distinct_labels(db: Session, *, session_id: int) -> list[str]:
    """The distinct non-empty labels saved from one session, "Random" included (sorted)."""
    rows = db.exec(
        select(Discovery.label)
        .where(Discovery.session_id == session_id, Discovery.label != "")
        .distinct()
    ).all()
    return sorted(rows)

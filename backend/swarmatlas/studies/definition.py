"""A study definition (already checked by the request schema) made into a stored study.

What is stored for each condition: ``title`` (default: the mode's name), ``mode``,
``options`` (the session options with every default filled in, ``seed`` included),
``budget`` (``generations``, ``pages``, ``minutes``; null = no limit), ``questionnaire`` (null,
or items each with an ``id``: ``q1``, ``q2``, ... by position where none was given) and
``vary_seed``. The definition never changes afterwards.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

from sqlmodel import Session

from swarmatlas.config import LIMITS
from swarmatlas.errors import InvalidInputError
from swarmatlas.store import studies as rows
from swarmatlas.store import taxonomies
from swarmatlas.store.models import Study

MODE_TITLES = {
    "hil-ns": "HIL-NS",
    "swarm-chemistry": "Swarm Chemistry",
    "hil-rand": "HIL-Rand",
    "guided": "Guided",
}


def condition_record(index: int, cond: dict[str, Any]) -> dict[str, Any]:
    """One condition as stored.

    Raises:
        InvalidInputError: two questionnaire items with the same id.
    """
    budget = cond.get("budget") or {}
    questionnaire = cond.get("questionnaire")
    if questionnaire is not None:
        items, seen = [], set()
        for i, item in enumerate(questionnaire["items"]):
            item_id = item.get("id") or f"q{i + 1}"
            if item_id in seen:
                field = f"conditions[{index}].questionnaire.items[{i}].id"
                raise InvalidInputError(
                    f"{field}: {item_id!r} is the id of another item", field=field
                )
            seen.add(item_id)
            items.append({**item, "id": item_id})
        questionnaire = {"items": items}
    return {
        "title": cond.get("title") or MODE_TITLES.get(cond["mode"], cond["mode"]),
        "mode": cond["mode"],
        "options": dict(cond.get("options") or {}),
        "budget": {k: budget.get(k) for k in ("generations", "pages", "minutes")},
        "questionnaire": questionnaire,
        "vary_seed": bool(cond.get("vary_seed", False)),
    }


def create_study(
    db: Session,
    *,
    name: str,
    instructions: str,
    order: str,
    conditions: Sequence[dict[str, Any]],
    labels: Sequence[str] | None,
    show_gallery: bool = False,
    own_suggestions: bool = False,
) -> Study:
    """Store a study; ``labels`` None or empty: participants' taxonomies start empty."""
    clean_name = taxonomies.clean_text(name, field="name", max_length=LIMITS.name_length)
    start: list[str] = []
    for label in labels or []:
        text = taxonomies.clean_label(label, field="labels")
        if text not in start:
            start.append(text)
    return rows.create_study(
        db,
        name=clean_name,
        instructions=instructions,
        order=order,
        conditions=[condition_record(i, c) for i, c in enumerate(conditions)],
        labels=start,
        show_gallery=show_gallery,
        own_suggestions=own_suggestions,
    )


def suggestion_mode(study: Study) -> Literal["prior", "own", "off"]:
    """The ``suggestions`` option of every session (and playground run) of the study's
    participants: off unless the study turns on suggestions from the participant's own labels;
    the gallery prior only when the study also shows the gallery."""
    if not study.own_suggestions:
        return "off"
    return "prior" if study.show_gallery else "own"

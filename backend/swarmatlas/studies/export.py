"""A study's data for analysis: JSON (everything) and CSV (tidy: one row per decision; and one
row per questionnaire answer).

JSON layout::

    {"format": "swarmatlas-study", "version": 1, "exported_at": iso,
     "study": {definition: name, instructions, order, conditions, labels, ...},
     "participants": [{"id", "code", "number", "order", "joined_at", "revoked", "stage",
                       "conditions": [{"position", "condition", "title", "mode", "session_id",
                                       "started_at", "finished_at", "end_reason",
                                       "answers": {item: value}, "answered_at"}]}],
     "decisions": [one object per decision, the CSV's columns with "genome" a list],
     "results": the results table (GET /api/studies/{id}/results)}

Every decision row names the participant (code and number), their order, the order position,
the condition (index, title, mode), the session, the event (id, kind, time, time since shown,
time since the condition's first shown generation), generation and tile, label, discovery, the
tile's genome (9 genes), seed and run size when the decision is about a tile, the event's
detail (JSON), and that condition's questionnaire answers (columns ``q.<item id>``).
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Awaitable, Callable
from datetime import datetime
from typing import Any

from sqlmodel import Session

from swarmatlas.genome import GENE_NAMES
from swarmatlas.store import studies as rows
from swarmatlas.store.models import Study
from swarmatlas.studies.participants import conditions_public, list_participants_public
from swarmatlas.studies.results import gather, study_results

EXPORT_FORMAT = "swarmatlas-study"
EXPORT_VERSION = 1
#: (session id, generation, tile) -> (genome, seed, n_agents, steps), or None when unknown.
TileResolver = Callable[[int, int, int], Awaitable[tuple[list[float], int, int, int] | None]]
BASE_COLUMNS: tuple[str, ...] = (
    "study_id",
    "participant",
    "participant_number",
    "order",
    "position",
    "condition",
    "condition_title",
    "mode",
    "session_id",
    "event_id",
    "kind",
    "created_at",
    "since_shown_s",
    "elapsed_s",
    "generation",
    "tile",
    "label",
    "discovery_id",
    *GENE_NAMES,
    "seed",
    "n_agents",
    "steps",
    "detail",
)
ANSWER_COLUMNS: tuple[str, ...] = (
    "study_id",
    "participant",
    "participant_number",
    "position",
    "condition",
    "condition_title",
    "item",
    "kind",
    "text",
    "answer",
    "answered_at",
)


def _iso(moment: datetime | None) -> str | None:
    return None if moment is None else rows.as_utc(moment).isoformat()


def _items(study: Study) -> list[str]:
    """Every questionnaire item id of the study, in the order first defined."""
    out: list[str] = []
    for cond in study.conditions:
        for item in (cond.get("questionnaire") or {}).get("items", []):
            if item["id"] not in out:
                out.append(item["id"])
    return out


async def export_data(
    db: Session, *, study: Study, resolve: TileResolver, now: datetime
) -> dict[str, Any]:
    """The JSON export (reads only)."""
    assert study.id is not None
    people, works = gather(db, study=study)
    public = {p.id: p for p in list_participants_public(db, study=study)}
    items = _items(study)
    per_person: dict[int, list[dict[str, Any]]] = {}
    decisions: list[dict[str, Any]] = []
    for index, ws in works.items():
        cond = study.conditions[index]
        for w in ws:
            shown = [e.created_at for e in w.events if e.kind == "shown"]
            started = rows.as_utc(min(shown)) if shown else None
            per_person.setdefault(w.part.participant_id, []).append(
                {
                    "position": w.part.position,
                    "condition": index,
                    "title": cond["title"],
                    "mode": cond["mode"],
                    "session_id": w.part.session_id,
                    "created_at": _iso(w.part.created_at),
                    "started_at": _iso(started),
                    "finished_at": _iso(w.part.finished_at),
                    "end_reason": w.part.end_reason,
                    "answers": dict(w.part.answers),
                    "answered_at": _iso(w.part.answered_at),
                }
            )
            for e in w.events:
                tile = None
                if e.generation is not None and e.tile is not None:
                    tile = await resolve(w.part.session_id, e.generation, e.tile)
                at = rows.as_utc(e.created_at)
                row: dict[str, Any] = {
                    "study_id": study.id,
                    "participant": w.participant.code,
                    "participant_number": w.participant.number,
                    "order": "-".join(str(c) for c in w.participant.order),
                    "position": w.part.position,
                    "condition": index,
                    "condition_title": cond["title"],
                    "mode": cond["mode"],
                    "session_id": w.part.session_id,
                    "event_id": e.id,
                    "kind": e.kind,
                    "created_at": at.isoformat(),
                    "since_shown_s": e.since_shown_s,
                    "elapsed_s": None
                    if started is None
                    else round((at - started).total_seconds(), 4),
                    "generation": e.generation,
                    "tile": e.tile,
                    "label": e.label,
                    "discovery_id": e.discovery_id,
                    "genome": None if tile is None else list(tile[0]),
                    "seed": None if tile is None else tile[1],
                    "n_agents": None if tile is None else tile[2],
                    "steps": None if tile is None else tile[3],
                    "detail": dict(e.detail),
                }
                for item in items:
                    row[f"q.{item}"] = w.part.answers.get(item)
                decisions.append(row)
    decisions.sort(key=lambda r: (r["participant_number"], r["position"], r["event_id"]))
    participants = []
    for person in people:
        assert person.id is not None
        pub = public[person.id]
        participants.append(
            {
                "id": person.id,
                "code": person.code,
                "number": person.number,
                "order": list(person.order),
                "joined_at": _iso(person.joined_at),
                "revoked": pub.revoked,
                "stage": pub.stage,
                "conditions": sorted(per_person.get(person.id, []), key=lambda c: c["position"]),
            }
        )
    return {
        "format": EXPORT_FORMAT,
        "version": EXPORT_VERSION,
        "exported_at": now.isoformat(),
        "study": {
            "id": study.id,
            "name": study.name,
            "instructions": study.instructions,
            "order": study.order,
            "conditions": [c.model_dump(mode="json") for c in conditions_public(study)],
            "labels": list(study.labels),
            "show_gallery": study.show_gallery,
            "own_suggestions": study.own_suggestions,
            "created_at": _iso(study.created_at),
        },
        "participants": participants,
        "decisions": decisions,
        "results": study_results(db, study=study).model_dump(mode="json"),
    }


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, dict | list):
        return json.dumps(value, sort_keys=True)
    if isinstance(value, float):
        return repr(value)
    return value


def decisions_csv(data: dict[str, Any]) -> str:
    """One row per decision (the JSON export's ``decisions``), genes in their own columns."""
    items = [k for k in (data["decisions"][0] if data["decisions"] else {}) if k.startswith("q.")]
    if not data["decisions"]:  # still name the questionnaire columns
        items = [
            f"q.{i['id']}"
            for c in data["study"]["conditions"]
            for i in ((c.get("questionnaire") or {}).get("items") or [])
        ]
        items = list(dict.fromkeys(items))
    columns = [*BASE_COLUMNS, *items]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    models = [(c.get("options") or {}).get("model", "paper") for c in data["study"]["conditions"]]
    for rec in data["decisions"]:
        row = {k: v for k, v in rec.items() if k != "genome"}
        genome = rec["genome"] or [None] * len(GENE_NAMES)
        condition = rec.get("condition")
        known = isinstance(condition, int) and 0 <= condition < len(models)
        model = models[condition] if known else "paper"
        if model == "paper":  # the paper's genes have their columns (another model's: the JSON)
            row.update(dict(zip(GENE_NAMES, genome, strict=True)))
        writer.writerow({k: _cell(row.get(k)) for k in columns})
    return out.getvalue()


def answers_csv(data: dict[str, Any]) -> str:
    """One row per questionnaire answer."""
    texts = {
        (c["index"], i["id"]): (i["kind"], i["text"])
        for c in data["study"]["conditions"]
        for i in ((c.get("questionnaire") or {}).get("items") or [])
    }
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(ANSWER_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for person in data["participants"]:
        for cond in person["conditions"]:
            for item, value in cond["answers"].items():
                kind, text = texts.get((cond["condition"], item), ("", ""))
                writer.writerow(
                    {
                        "study_id": data["study"]["id"],
                        "participant": person["code"],
                        "participant_number": person["number"],
                        "position": cond["position"],
                        "condition": cond["condition"],
                        "condition_title": cond["title"],
                        "item": item,
                        "kind": kind,
                        "text": text,
                        "answer": _cell(value),
                        "answered_at": _cell(cond["answered_at"]),
                    }
                )
    return out.getvalue()

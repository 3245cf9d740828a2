"""A study's results per condition: distinct behaviours, time on task, decisions per minute and
how much the participants agree (which behaviours, by label, each found; the pairwise overlap).

- *Distinct behaviours* of a participant in a condition: the distinct labels saved from its
  session, leaving out "Random", as the paper counts them (``taxonomies.discovery_count``).
- *Time on task*: from the session's first "shown" event to the end of the condition (or, while
  it runs, to the latest decision).
- *Decisions*: every logged event but "shown" (saved, selected, advanced, relabelled, ...);
  the "labelled" logged with a save that has a label is part of that save, not another.
- *Agreement*: labels compared case-insensitively (spaces collapsed); the Jaccard index of two
  participants' sets of behaviours; its mean over every pair.

The statistics (mean, standard error = sample std / sqrt(n), 0 for n = 1) are over the
participants who finished the condition; everyone who began it is listed.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime

from sqlmodel import Session

from swarmatlas.store import decisions, taxonomies
from swarmatlas.store import studies as rows
from swarmatlas.store.models import DecisionEvent, Participant, Participation, Study
from swarmatlas.studies.progress import locate
from swarmatlas.studies.vocabulary import (
    ConditionResults,
    LabelAgreement,
    PairOverlap,
    ParticipantResult,
    Stat,
    StudyResults,
)


def stat(values: Sequence[float]) -> Stat:
    n = len(values)
    if n == 0:
        return Stat(n=0, mean=None, se=None)
    mean = sum(values) / n
    if n == 1:
        return Stat(n=1, mean=mean, se=0.0)
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return Stat(n=n, mean=mean, se=math.sqrt(var / n))


def behaviour_key(label: str) -> str:
    """Labels that name the same behaviour: case and runs of spaces do not matter."""
    return " ".join(label.split()).casefold()


def behaviours(labels: Sequence[str]) -> dict[str, str]:
    """key -> the label as first written, leaving out the uninteresting "Random"."""
    out: dict[str, str] = {}
    for label in labels:
        key = behaviour_key(label)
        if key and key != behaviour_key(taxonomies.UNINTERESTING_LABEL):
            out.setdefault(key, label)
    return out


def jaccard(a: set[str], b: set[str]) -> float | None:
    union = a | b
    return len(a & b) / len(union) if union else None


def is_decision(event: DecisionEvent) -> bool:
    """A decision of the person: not what was shown, nor the label that came with a save
    (logged as "labelled" without a "from")."""
    if event.kind == "shown":
        return False
    return not (event.kind == "labelled" and "from" not in (event.detail or {}))


@dataclass(frozen=True)
class Work:
    """One participant's participation with its events and labels."""

    participant: Participant
    part: Participation
    events: list[DecisionEvent]
    labels: list[str]


def participant_result(work: Work) -> ParticipantResult:
    events = work.events
    shown = [e.created_at for e in events if e.kind == "shown"]
    start = rows.as_utc(min(shown)) if shown else None
    end: datetime | None = None
    if work.part.finished_at is not None:
        end = rows.as_utc(work.part.finished_at)
    elif events:
        end = rows.as_utc(events[-1].created_at)
    seconds = None if start is None or end is None else max(0.0, (end - start).total_seconds())
    made = sum(1 for e in events if is_decision(e))
    per_minute = made / (seconds / 60) if seconds else None
    assert work.participant.id is not None
    return ParticipantResult(
        participant_id=work.participant.id,
        code=work.participant.code,
        position=work.part.position,
        session_id=work.part.session_id,
        finished=work.part.finished_at is not None,
        distinct_behaviours=taxonomies.discovery_count(work.labels),
        labels=list(work.labels),
        time_on_task_s=None if seconds is None else round(seconds, 3),
        decisions=made,
        decisions_per_minute=None if per_minute is None else round(per_minute, 4),
    )


def condition_results(
    index: int, cond: dict[str, object], works: Sequence[Work]
) -> ConditionResults:
    results = [participant_result(w) for w in works]
    done = [r for r in results if r.finished]
    found: dict[str, dict[str, str]] = {r.code: behaviours(r.labels) for r in done}
    first_label: dict[str, str] = {}
    who: dict[str, list[str]] = {}
    for code, keys in found.items():
        for key, label in keys.items():
            first_label.setdefault(key, label)
            who.setdefault(key, []).append(code)
    agreement = sorted(
        (
            LabelAgreement(label=first_label[k], participants=codes, share=len(codes) / len(done))
            for k, codes in who.items()
        ),
        key=lambda a: (-len(a.participants), a.label.casefold()),
    )
    pairs = []
    for a, b in itertools.combinations(sorted(found), 2):
        sa, sb = set(found[a]), set(found[b])
        pairs.append(
            PairOverlap(a=a, b=b, shared=len(sa & sb), union=len(sa | sb), jaccard=jaccard(sa, sb))
        )
    indices = [p.jaccard for p in pairs if p.jaccard is not None]
    return ConditionResults(
        condition=index,
        title=str(cond["title"]),
        mode=cond["mode"],  # type: ignore[arg-type]
        started=len(results),
        finished=len(done),
        participants=results,
        distinct_behaviours=stat([r.distinct_behaviours for r in done]),
        time_on_task_s=stat([r.time_on_task_s for r in done if r.time_on_task_s is not None]),
        decisions_per_minute=stat(
            [r.decisions_per_minute for r in done if r.decisions_per_minute is not None]
        ),
        labels=agreement,
        overlap=pairs,
        mean_jaccard=sum(indices) / len(indices) if indices else None,
    )


def gather(db: Session, *, study: Study) -> tuple[list[Participant], dict[int, list[Work]]]:
    """The study's participants and, per condition index, every participation's work."""
    assert study.id is not None
    people = {p.id: p for p in rows.list_participants(db, study_id=study.id)}
    parts = rows.study_participations(db, study_id=study.id)
    events: dict[int, list[DecisionEvent]] = {}
    for event in decisions.events_of(db, session_ids=[p.session_id for p in parts]):
        assert event.session_id is not None
        events.setdefault(event.session_id, []).append(event)
    works: dict[int, list[Work]] = {i: [] for i in range(len(study.conditions))}
    for part in parts:
        labels = taxonomies.distinct_labels(db, session_id=part.session_id)
        work = Work(people[part.participant_id], part, events.get(part.session_id, []), labels)
        works[part.condition].append(work)
    return list(people.values()), works


def study_results(db: Session, *, study: Study) -> StudyResults:
    people, works = gather(db, study=study)
    assert study.id is not None
    by_participant: dict[int, list[Participation]] = {}
    for ws in works.values():
        for w in ws:
            by_participant.setdefault(w.part.participant_id, []).append(w.part)
    finished = sum(
        1 for p in people if locate(study, p, by_participant.get(p.id or 0, [])).stage == "done"
    )
    return StudyResults(
        study_id=study.id,
        name=study.name,
        participants=len(people),
        finished=finished,
        conditions=[condition_results(i, c, works[i]) for i, c in enumerate(study.conditions)],
    )

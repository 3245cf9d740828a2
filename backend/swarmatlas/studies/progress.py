"""Where a participant is in their study, what their budget allows, and the moves between parts.

A participant goes through the conditions of their order; at each position: the study's
``instructions``, then ``working`` on the condition's session (created when they begin), then
its ``questionnaire`` (when it has one), then the next position; after the last, ``done``. The
place is derived from the participation rows alone (one per begun condition), so it survives
anything: closing the browser, a restart of the server.

Budgets end a condition: generations (HIL-NS: generations seen, at most the session's; Swarm
Chemistry: generations made, the first included), pages (HIL-Rand: pages seen) and minutes
(from the first "shown" event of the session). Once the budget is used the participant may
still look and save what is on screen (except after the time is up), but not make more.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import Any, Literal

from sqlmodel import Session

from swarmatlas.errors import ConflictError, InvalidInputError
from swarmatlas.sessions.base import shown_number
from swarmatlas.sessions.mode_options import (
    ChemistryOptions,
    GuidedOptions,
    HilNsOptions,
    HilRandOptions,
    stored_options,
)
from swarmatlas.store import decisions
from swarmatlas.store import records as record_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import studies as rows
from swarmatlas.store.models import Participant, Participation, Study
from swarmatlas.studies.vocabulary import (
    BudgetPublic,
    BudgetUse,
    ConditionPublic,
    ConditionState,
    ParticipantState,
    QuestionnairePublic,
    Stage,
)

#: What a participant's request does to their session: make a generation (Advance, Skip,
#: Next), move among the generations there are (Back, Goto), save or relabel a behaviour, log
#: what the browser showed, run a simulation for the behaviour map, retry a failed session.
Action = Literal["generation", "move", "save", "log", "simulate", "retry"]


@dataclass(frozen=True)
class Place:
    """A participant's stage and position, and their participations by position."""

    study: Study
    participant: Participant
    stage: Stage
    position: int
    by_position: dict[int, Participation] = field(default_factory=dict)

    @property
    def participation(self) -> Participation | None:
        return self.by_position.get(self.position)

    def condition(self, position: int | None = None) -> tuple[int, dict[str, Any]]:
        """``(index, definition)`` of the condition at ``position`` (default: the current)."""
        index = int(self.participant.order[self.position if position is None else position])
        return index, self.study.conditions[index]

    def is_done(self, position: int) -> bool:
        part = self.by_position.get(position)
        if part is None or part.finished_at is None:
            return False
        _, cond = self.condition(position)
        return cond.get("questionnaire") is None or part.answered_at is not None


def locate(study: Study, participant: Participant, parts: Sequence[Participation]) -> Place:
    by_position = {p.position: p for p in parts}
    for position in range(len(participant.order)):
        part = by_position.get(position)
        stage: Stage | None = None
        if part is None:
            stage = "instructions"
        elif part.finished_at is None:
            stage = "working"
        elif study.conditions[participant.order[position]].get("questionnaire") is not None:
            stage = "questionnaire" if part.answered_at is None else None
        if stage is not None:
            return Place(study, participant, stage, position, by_position)
    return Place(study, participant, "done", len(participant.order), by_position)


def place_of(db: Session, *, study: Study, participant: Participant) -> Place:
    assert participant.id is not None
    return locate(study, participant, rows.participations(db, participant_id=participant.id))


def condition_public(index: int, cond: dict[str, Any]) -> ConditionPublic:
    return ConditionPublic(
        index=index,
        title=cond["title"],
        mode=cond["mode"],
        options=dict(cond["options"]),
        budget=BudgetPublic(**cond["budget"]),
        questionnaire=None
        if cond.get("questionnaire") is None
        else QuestionnairePublic.model_validate(cond["questionnaire"]),
        vary_seed=bool(cond.get("vary_seed", False)),
    )


def budget_use(
    db: Session, *, condition: dict[str, Any], part: Participation, now: datetime
) -> BudgetUse:
    """How much of the condition in progress ``part`` has used (reads only)."""
    row = session_rows.get_session_row(db, session_id=part.session_id)
    options, budget = stored_options(row.mode, row.params), condition["budget"]
    shown = shown_number(row.state)
    gens = gen_limit = pages = page_limit = None
    why = None
    if isinstance(options, HilNsOptions):
        gens, gen_limit = shown + 1, options.generations
        if gens >= gen_limit:
            why = f"you have seen all {gen_limit} generations of this part"
    elif isinstance(options, GuidedOptions):
        gens, gen_limit = shown + 1, options.rounds
        if gens >= gen_limit:
            why = f"you have seen all {gen_limit} rounds of this part"
    elif isinstance(options, ChemistryOptions):
        gens = record_rows.count_records(db, session_id=part.session_id, kind="node")
        gen_limit = budget.get("generations")
        if gen_limit is not None and gens >= gen_limit:
            why = f"you have made the {gen_limit} generations of this part"
    elif isinstance(options, HilRandOptions):
        pages, page_limit = shown + 1, options.pages
        if pages >= page_limit:
            why = f"you have seen all {page_limit} pages of this part"
    started = decisions.first_shown(db, session_id=part.session_id)
    started = None if started is None else rows.as_utc(started)
    deadline = remaining = None
    time_up = False
    minutes = budget.get("minutes")
    if minutes is not None and started is not None:
        deadline = started + timedelta(minutes=float(minutes))
        remaining = max(0.0, round((deadline - now).total_seconds(), 3))
        if remaining <= 0:
            time_up, why = True, f"the {float(minutes):g} minutes of this part are over"
    return BudgetUse(
        generations_used=gens,
        generations_limit=gen_limit,
        pages_used=pages,
        pages_limit=page_limit,
        started_at=started,
        deadline=deadline,
        remaining_s=remaining,
        reached=why is not None,
        time_up=time_up,
        why=why,
    )


def _condition_state(place: Place, position: int) -> ConditionState:
    index, cond = place.condition(position)
    part = place.by_position.get(position)
    if place.is_done(position):
        status: Literal["pending", "current", "done"] = "done"
    else:
        status = "current" if position == place.position else "pending"
    return ConditionState(
        position=position,
        condition=index,
        title=cond["title"],
        mode=cond["mode"],
        budget=BudgetPublic(**cond["budget"]),
        status=status,
        session_id=None if part is None else part.session_id,
        finished_at=None
        if part is None or part.finished_at is None
        else rows.as_utc(part.finished_at),
        end_reason=None if part is None else part.end_reason,  # type: ignore[arg-type]
        answered=part is not None and part.answered_at is not None,
        has_questionnaire=cond.get("questionnaire") is not None,
    )


def participant_state(db: Session, *, place: Place, now: datetime) -> ParticipantState:
    """The participant's view of their study (reads only)."""
    study, participant = place.study, place.participant
    states = [_condition_state(place, p) for p in range(len(participant.order))]
    current = states[place.position] if place.stage != "done" else None
    use = questionnaire = None
    if place.stage == "working" and place.participation is not None:
        use = budget_use(db, condition=place.condition()[1], part=place.participation, now=now)
    if place.stage == "questionnaire":
        questionnaire = QuestionnairePublic.model_validate(place.condition()[1]["questionnaire"])
    assert study.id is not None
    return ParticipantState(
        study_id=study.id,
        study_name=study.name,
        instructions=study.instructions,
        code=participant.code,
        stage=place.stage,
        position=place.position,
        total=len(participant.order),
        conditions=states,
        current=current,
        use=use,
        questionnaire=questionnaire,
        taxonomy_id=participant.taxonomy_id,
        show_gallery=study.show_gallery,
        own_suggestions=study.own_suggestions,
    )


def check_action(
    db: Session, *, place: Place, session_id: int, action: Action, now: datetime
) -> None:
    """May the participant do ``action`` on their session ``session_id`` now?

    Raises:
        ConflictError: the session is of a part that is over (or not begun), the time is up,
            or (Swarm Chemistry) the budget of generations is used.
    """
    part = place.participation if place.stage == "working" else None
    if part is None or part.session_id != session_id:
        raise ConflictError(
            f"session {session_id} belongs to a part of the study that is not in progress: "
            "it can be looked at, not changed"
        )
    if action in {"log", "move"}:
        return
    index, cond = place.condition()
    use = budget_use(db, condition=cond, part=part, now=now)
    if use.time_up:
        raise ConflictError(f"{use.why}; go on to the next step of the study")
    if action == "generation" and cond["mode"] == "swarm-chemistry" and use.reached:
        raise ConflictError(f"{use.why}: save what you like, then go on")


def finish(db: Session, *, place: Place, now: datetime) -> Participation:
    """End the condition in progress (the budget used, the time up, or the participant's
    choice, as ``end_reason`` records)."""
    part = place.participation
    if place.stage != "working" or part is None:
        raise ConflictError(f"no part of the study is in progress (the stage is {place.stage})")
    use = budget_use(db, condition=place.condition()[1], part=part, now=now)
    reason = "time" if use.time_up else "budget" if use.reached else "participant"
    assert part.id is not None
    return rows.finish_participation(db, participation_id=part.id, reason=reason)


def check_answers(items: Sequence[dict[str, Any]], answers: dict[str, Any]) -> dict[str, Any]:
    """The answers to keep: every required item answered, each answer of its item's kind.

    Raises:
        InvalidInputError: an unknown item, a missing required one, a value not allowed.
    """
    known = {item["id"]: item for item in items}
    for key in answers:
        if key not in known:
            raise InvalidInputError(
                f"answers.{key}: not an item of this questionnaire ({', '.join(known)})",
                field=f"answers.{key}",
            )
    out: dict[str, Any] = {}
    for key, item in known.items():
        value = answers.get(key)
        if value is None or value == "":
            if item["required"]:
                raise InvalidInputError(f"answers.{key} is required", field=f"answers.{key}")
            continue
        if item["kind"] == "likert":
            ok = isinstance(value, int) and not isinstance(value, bool)
            if not ok or not 1 <= value <= item["scale"]:
                raise InvalidInputError(
                    f"answers.{key} must be an integer from 1 to {item['scale']}, got {value!r}",
                    field=f"answers.{key}",
                )
        elif not isinstance(value, str) or len(value) > item["max_length"]:
            raise InvalidInputError(
                f"answers.{key} must be a text of at most {item['max_length']} characters",
                field=f"answers.{key}",
            )
        out[key] = value
    return out


def answer(db: Session, *, place: Place, answers: dict[str, Any]) -> Participation:
    """Keep the answers to the questionnaire of the condition just finished."""
    part = place.participation
    if place.stage != "questionnaire" or part is None:
        raise ConflictError(f"there is no questionnaire to answer now (the stage is {place.stage})")
    checked = check_answers(place.condition()[1]["questionnaire"]["items"], answers)
    assert part.id is not None
    return rows.answer_participation(db, participation_id=part.id, answers=checked)

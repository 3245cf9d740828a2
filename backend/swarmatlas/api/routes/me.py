"""A participant's own study (``/api/me``): where they are, begin and finish a condition,
answer its questionnaire. Only a participant's token reaches these (anything else: 404)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends

from swarmatlas.api.auth import CallerDep
from swarmatlas.api.deps import DbDep, StudiesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.study_schemas import AnswersCreate
from swarmatlas.errors import NotFoundError
from swarmatlas.studies.vocabulary import ParticipantState

router = APIRouter(prefix="/me", tags=["participants"])

NOT_A_PARTICIPANT = responses(404, e404="the request carries no participant's token")


def participant_id(caller: CallerDep) -> int:
    if not caller.is_participant or caller.participant_id is None:
        raise NotFoundError(
            "the request carries no participant's token (/api/me is a participant's own study)"
        )
    return caller.participant_id


MeDep = Annotated[int, Depends(participant_id)]


@router.get("", response_model=ParticipantState, responses=NOT_A_PARTICIPANT)
def read_me(me: MeDep, studies: StudiesDep, db: DbDep) -> ParticipantState:
    """The participant's study: the stage, the conditions in their order, the one in
    progress with its session and budget used (reads only: nothing is created here)."""
    return studies.state(db, participant_id=me)


@router.post(
    "/begin",
    response_model=ParticipantState,
    responses=responses(
        404,
        409,
        e404="the request carries no participant's token",
        e409="no condition waits to begin, or its representation cannot run here",
    ),
)
async def begin_condition(me: MeDep, studies: StudiesDep, db: DbDep) -> ParticipantState:
    """Begin the condition whose instructions are shown: its session is created now. Asking
    again while it is in progress changes nothing."""
    return await studies.begin(db, participant_id=me)


@router.post(
    "/finish",
    response_model=ParticipantState,
    responses=responses(
        404,
        409,
        e404="the request carries no participant's token",
        e409="no condition is in progress",
    ),
)
async def finish_condition(me: MeDep, studies: StudiesDep, db: DbDep) -> ParticipantState:
    """End the condition in progress (its ``end_reason`` says whether the budget or the time
    was used up, or the participant chose to move on); next: its questionnaire, if any."""
    return await studies.finish(db, participant_id=me)


@router.post(
    "/answers",
    response_model=ParticipantState,
    responses=responses(
        404,
        409,
        422,
        e404="the request carries no participant's token",
        e409="no questionnaire is waiting for answers",
        e422="an unknown item, a required one missing, or a value the item does not allow",
    ),
)
async def answer_questionnaire(
    me: MeDep, body: AnswersCreate, studies: StudiesDep, db: DbDep
) -> ParticipantState:
    """Answer the questionnaire of the condition just finished; then the next condition."""
    return await studies.answer(db, participant_id=me, answers=dict(body.answers))

"""Studies (researcher routes): define, add participants (their links), revoke, results, export.

Studies need an admin token: on a server without one, creating a study or adding participants
is a 409 naming the setting (a participant's link is only safe where every other route asks
for a token). Revoking works always.
"""

from __future__ import annotations

import json
from typing import Literal

from fastapi import APIRouter, Request, Response

from swarmatlas.api.deps import DbDep, ParticipantId, StateDep, StudiesDep, StudyId
from swarmatlas.api.errors import responses
from swarmatlas.api.study_schemas import ParticipantsCreate, StudyCreate, study_fields
from swarmatlas.errors import ConflictError
from swarmatlas.sessions.manager import check_options
from swarmatlas.sessions.mode_options import stored_options
from swarmatlas.store import studies as study_rows
from swarmatlas.studies import definition, participants
from swarmatlas.studies.export import answers_csv, decisions_csv
from swarmatlas.studies.progress import place_of
from swarmatlas.studies.results import study_results
from swarmatlas.studies.vocabulary import (
    ParticipantLink,
    ParticipantPublic,
    StudyPublic,
    StudyResults,
)

router = APIRouter(prefix="/studies", tags=["studies"])

NEEDS_TOKEN = (
    "studies need an admin token: set SWARMATLAS_ADMIN_TOKEN (or start the server with "
    "swarmatlas serve --admin-token-file PATH) and restart it; a participant's link is only "
    "safe on a server that asks every other request for a token"
)
NO_TOKEN = responses(404, 409, 422, e409="the server has no admin token (see detail)")


def _require_token(state: StateDep) -> None:
    if state.admin_secret is None:
        raise ConflictError(NEEDS_TOKEN)


def _base_url(request: Request, state: StateDep) -> str:
    """Where participants open their links: public_url, else the address of this request."""
    return state.services.settings.public_url or str(request.base_url)


@router.post(
    "",
    response_model=StudyPublic,
    status_code=201,
    responses=responses(
        409,
        422,
        e409="the server has no admin token, or a condition's representation cannot run here",
        e422="a value is not allowed, or two questionnaire items share an id",
    ),
)
async def create_study(body: StudyCreate, state: StateDep, db: DbDep) -> StudyPublic:
    """Define a study: instructions, conditions (mode, session options, budget,
    questionnaire), order, the labels participants start with."""
    _require_token(state)
    fields = study_fields(body)
    for cond in fields["conditions"]:  # what would stop a participant's session, said now
        await check_options(
            stored_options(cond["mode"], cond["options"]), weights=state.services.weights
        )
    study = definition.create_study(db, **fields)
    return participants.study_public(db, study)


@router.get("", response_model=list[StudyPublic])
def list_studies(db: DbDep) -> list[StudyPublic]:
    return [participants.study_public(db, s) for s in study_rows.list_studies(db)]


@router.get("/{study_id:int}", response_model=StudyPublic, responses=responses(404, 422))
def read_study(study_id: StudyId, db: DbDep) -> StudyPublic:
    return participants.study_public(db, study_rows.get_study(db, study_id=study_id))


@router.get(
    "/{study_id:int}/participants",
    response_model=list[ParticipantPublic],
    responses=responses(404, 422),
)
def list_study_participants(study_id: StudyId, db: DbDep) -> list[ParticipantPublic]:
    """Every participant with their progress (never their token)."""
    study = study_rows.get_study(db, study_id=study_id)
    return participants.list_participants_public(db, study=study)


@router.post(
    "/{study_id:int}/participants",
    response_model=list[ParticipantLink],
    status_code=201,
    responses=NO_TOKEN,
)
def add_study_participants(
    study_id: StudyId, body: ParticipantsCreate, request: Request, state: StateDep, db: DbDep
) -> list[ParticipantLink]:
    """New participants and their links (shown once: only the tokens' hashes are kept)."""
    _require_token(state)
    study = study_rows.get_study(db, study_id=study_id)
    return participants.add_participants(
        db, study=study, count=body.count, base_url=_base_url(request, state)
    )


def _participant(db: DbDep, study_id: int, participant_id: int) -> ParticipantPublic:
    study = study_rows.get_study(db, study_id=study_id)
    person = study_rows.get_participant(db, participant_id=participant_id, study_id=study_id)
    place = place_of(db, study=study, participant=person)
    return participants.participant_public(study, person, list(place.by_position.values()))


@router.post(
    "/{study_id:int}/participants/{participant_id:int}/revoke",
    response_model=ParticipantPublic,
    responses=responses(404, 422),
)
def revoke_study_participant(
    study_id: StudyId, participant_id: ParticipantId, db: DbDep
) -> ParticipantPublic:
    """Stop a participant's link from working at once (their work is kept)."""
    _participant(db, study_id, participant_id)
    study_rows.revoke(db, participant_id=participant_id)
    return _participant(db, study_id, participant_id)


@router.post(
    "/{study_id:int}/participants/{participant_id:int}/link",
    response_model=ParticipantLink,
    status_code=201,
    responses=NO_TOKEN,
)
def renew_study_participant_link(
    study_id: StudyId, participant_id: ParticipantId, request: Request, state: StateDep, db: DbDep
) -> ParticipantLink:
    """A new link for a participant (lost, or revoked): the old one stops working, their work
    continues where it was."""
    _require_token(state)
    study = study_rows.get_study(db, study_id=study_id)
    return participants.new_link(
        db, study=study, participant_id=participant_id, base_url=_base_url(request, state)
    )


@router.get("/{study_id:int}/results", response_model=StudyResults, responses=responses(404, 422))
def read_study_results(study_id: StudyId, db: DbDep) -> StudyResults:
    """Per condition: distinct behaviours, time on task, decisions per minute (mean, standard
    error over the participants who finished it) and agreement (labels, pairwise overlap)."""
    return study_results(db, study=study_rows.get_study(db, study_id=study_id))


@router.get(
    "/{study_id:int}/export",
    responses={
        200: {"content": {"application/json": {}, "text/csv": {}}},
        **responses(404, 422),
    },
)
async def export_study(
    study_id: StudyId,
    studies: StudiesDep,
    db: DbDep,
    format: Literal["json", "csv", "answers-csv"] = "json",
) -> Response:
    """Everything an analysis needs: ``json`` (the study, participants, every decision,
    answers, results), ``csv`` (one row per decision: participant, condition, order position,
    times, time since shown, genome, seed, label, that condition's answers) or
    ``answers-csv`` (one row per questionnaire answer)."""
    study = study_rows.get_study(db, study_id=study_id)
    data = await studies.export(db, study=study, now=study_rows.now())
    if format == "json":
        return Response(json.dumps(data, indent=1), media_type="application/json")
    text = decisions_csv(data) if format == "csv" else answers_csv(data)
    name = f"study-{study_id}-{'decisions' if format == 'csv' else 'answers'}.csv"
    return Response(
        text,
        media_type="text/csv",
        headers={"Content-Disposition": f'attachment; filename="{name}"'},
    )

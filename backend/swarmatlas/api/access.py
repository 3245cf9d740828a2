"""What a participant may reach: the one table of it, checked before every route runs.

The researcher (and the owner, in single-user mode) may call every route. A participant may
call only the routes of :data:`PARTICIPANT_RULES`, and only on what is theirs: their sessions,
their taxonomy and its discoveries, the renders their sessions show (and the gallery's, when
the study shows the gallery). Anything else answers exactly as something that does not exist
(404), so ids leak nothing. What changes a session is further limited to the condition in
progress and its budget (409, saying why): see :func:`swarmatlas.studies.progress.check_action`.

:func:`authorize` is a dependency of every HTTP route (``api/router.py``); the event WebSocket
checks the same in its handler (:func:`participant_may_read_session`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from fastapi import Request
from sqlmodel import Session

from swarmatlas.api.auth import Caller, optional_caller
from swarmatlas.api.deps import AppState
from swarmatlas.errors import ConflictError, NotFoundError
from swarmatlas.store import renders as render_rows
from swarmatlas.store import studies as study_rows
from swarmatlas.store import taxonomies
from swarmatlas.studies import progress
from swarmatlas.studies.progress import Action

Resource = Literal["none", "session", "taxonomy", "discovery", "render", "gallery", "me"]


@dataclass(frozen=True)
class Rule:
    """A route a participant may call: on which of their things, doing what."""

    resource: Resource
    action: Action | None = None


#: Every route a participant may call, by its name (the OpenAPI operation id). Not listed:
#: a 404, as for a path that does not exist.
PARTICIPANT_RULES: dict[str, Rule] = {
    # their own study state and moves (routes/me.py)
    "read_me": Rule("me"),
    "begin_condition": Rule("me"),
    "finish_condition": Rule("me"),
    "answer_questionnaire": Rule("me"),
    # public
    "read_health": Rule("none"),
    "read_auth": Rule("none"),
    "login": Rule("none"),
    "logout": Rule("none"),
    "read_options": Rule("none"),
    "read_models": Rule("none"),
    # their sessions
    "read_session": Rule("session"),
    "read_session_tree": Rule("session"),
    "read_session_archive": Rule("session"),
    "export_session_events": Rule("session"),
    "create_session_event": Rule("session", "log"),
    "advance_session": Rule("session", "generation"),
    "skip_session": Rule("session", "generation"),
    "next_session": Rule("session", "generation"),
    "more_session": Rule("session", "generation"),
    "back_session": Rule("session", "move"),
    "goto_session": Rule("session", "move"),
    "retry_session": Rule("session", "retry"),
    # their taxonomy and its discoveries (saving: tiles of the session in progress only)
    "read_taxonomy": Rule("taxonomy"),
    "export_taxonomy": Rule("taxonomy"),
    "add_taxonomy_label": Rule("taxonomy", "save"),
    "create_taxonomy_discovery": Rule("taxonomy", "save"),
    "read_discovery": Rule("discovery"),
    "update_discovery": Rule("discovery", "save"),
    "delete_discovery": Rule("discovery", "save"),
    "read_discovery_controllers": Rule("discovery"),
    "read_discovery_start_poses": Rule("discovery"),
    # what their sessions show; the behaviour map's simulations; the gallery if the study says
    "read_render": Rule("render"),
    "read_animation": Rule("render"),
    "create_simulation": Rule("none", "simulate"),
    "list_gallery": Rule("gallery"),
    "read_gallery_gif": Rule("gallery"),
}


def _int_param(request: Request, name: str) -> int:
    return int(request.path_params[name])


def own_sessions(db: Session, caller: Caller) -> list[int]:
    assert caller.participant_id is not None
    return study_rows.participant_sessions(db, participant_id=caller.participant_id)


def current_place(db: Session, caller: Caller) -> progress.Place:
    assert caller.participant_id is not None
    person = study_rows.get_participant(db, participant_id=caller.participant_id)
    study = study_rows.get_study(db, study_id=person.study_id)
    return progress.place_of(db, study=study, participant=person)


def current_session(db: Session, caller: Caller) -> int:
    """The session of the condition the participant is working on.

    Raises:
        ConflictError: no condition is in progress.
    """
    place = current_place(db, caller)
    if place.stage != "working" or place.participation is None:
        raise ConflictError(f"no part of the study is in progress (the stage is {place.stage})")
    return place.participation.session_id


def check_own_session(db: Session, caller: Caller, session_id: int, action: Action | None) -> None:
    """The session is the participant's (else 404) and, for ``action``, in progress (409)."""
    if session_id not in own_sessions(db, caller):
        raise NotFoundError(f"session {session_id} does not exist")
    if action is not None:
        place = current_place(db, caller)
        progress.check_action(
            db, place=place, session_id=session_id, action=action, now=study_rows.now()
        )


def _check(db: Session, state: AppState, request: Request, caller: Caller, rule: Rule) -> None:
    if rule.resource == "session":
        check_own_session(db, caller, _int_param(request, "session_id"), rule.action)
        return
    if rule.resource == "taxonomy":
        taxonomy_id = _int_param(request, "taxonomy_id")
        if taxonomy_id != caller.taxonomy_id:
            raise NotFoundError(f"taxonomy {taxonomy_id} does not exist")
    elif rule.resource == "discovery":
        discovery_id = _int_param(request, "discovery_id")
        disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
        if disc.taxonomy_id != caller.taxonomy_id:
            raise NotFoundError(f"discovery {discovery_id} does not exist")
        if rule.action is not None:
            if disc.session_id is None:
                raise ConflictError(f"discovery {discovery_id} is not of a part in progress")
            check_own_session(db, caller, disc.session_id, rule.action)
        return
    elif rule.resource == "render":
        key = str(request.path_params.get("key", ""))
        shown = render_rows.render_used_by(db, key=key, session_ids=own_sessions(db, caller))
        if not shown and not (caller.show_gallery and key in state.gallery_keys):
            raise NotFoundError(f"render {key} does not exist")
    elif rule.resource == "gallery" and not caller.show_gallery:
        raise NotFoundError("Not Found")
    if rule.action is not None:
        check_own_session(db, caller, current_session(db, caller), rule.action)


async def authorize(request: Request) -> None:
    """Limit a participant to :data:`PARTICIPANT_RULES` on their own things (404 otherwise)."""
    caller = optional_caller(request)
    if caller is None or not caller.is_participant:
        return
    route = request.scope.get("route")
    rule = PARTICIPANT_RULES.get(getattr(route, "name", ""))
    if rule is None:
        raise NotFoundError("Not Found")
    if rule.resource in {"none", "me"} and rule.action is None:
        return
    state: AppState = request.app.state.swarmatlas
    with state.services.db() as db:
        _check(db, state, request, caller, rule)


def participant_may_read_session(state: AppState, caller: Caller | None, session_id: int) -> bool:
    """The event WebSocket's check: a participant reads only their own sessions' events."""
    if caller is None or not caller.is_participant:
        return True
    with state.services.db() as db:
        return session_id in own_sessions(db, caller)


def check_tile_source(db: Session, caller: Caller, session_id: int | None) -> None:
    """A participant saves tiles of the session in progress only (a run given by its genome
    is not theirs to save).

    Raises:
        NotFoundError: a session that is not theirs.
        ConflictError: not a tile, or not of the session in progress.
    """
    if not caller.is_participant:
        return
    if session_id is None:
        raise ConflictError("a participant saves behaviours from the tiles of their session")
    check_own_session(db, caller, session_id, "save")

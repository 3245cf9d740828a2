"""FastAPI dependencies as ``Annotated`` aliases, and the id types of paths.

``DbDep`` is a database session (in SwarmAtlas "session" means a discovery session: those come
from ``SessionsDep``, the session manager). Ids are SQLite integers: a path id outside
``[1, 2**53 - 1]`` is refused with a 422 before it reaches the database.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Path, Request
from sqlmodel import Session

from swarmatlas.sessions.discoveries import Discoveries
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.services import Services
from swarmatlas.studies.service import Studies

#: The largest id a path may name: JSON and JavaScript numbers carry it exactly (2**53 - 1,
#: well inside SQLite's 64-bit integers).
MAX_ID = 2**53 - 1


@dataclass
class AppState:
    """What the app's lifespan builds: the services, the session manager, the decisions, the
    studies; the admin token (None: single-user mode) and the gallery's render keys."""

    services: Services
    sessions: SessionManager
    discoveries: Discoveries
    studies: Studies
    admin_secret: str | None = None
    gallery_keys: frozenset[str] = frozenset()


def _state(request: Request) -> AppState:
    state: AppState = request.app.state.swarmatlas
    return state


def get_db(request: Request) -> Iterator[Session]:
    with _state(request).services.db() as db:
        yield db


def get_services(request: Request) -> Services:
    return _state(request).services


def get_sessions(request: Request) -> SessionManager:
    return _state(request).sessions


def get_discoveries(request: Request) -> Discoveries:
    return _state(request).discoveries


def get_studies(request: Request) -> Studies:
    return _state(request).studies


def get_state(request: Request) -> AppState:
    return _state(request)


DbDep = Annotated[Session, Depends(get_db)]
ServicesDep = Annotated[Services, Depends(get_services)]
SessionsDep = Annotated[SessionManager, Depends(get_sessions)]
DiscoveriesDep = Annotated[Discoveries, Depends(get_discoveries)]
StudiesDep = Annotated[Studies, Depends(get_studies)]
StateDep = Annotated[AppState, Depends(get_state)]

SessionId = Annotated[int, Path(ge=1, le=MAX_ID, description="a session id")]
TaxonomyId = Annotated[int, Path(ge=1, le=MAX_ID, description="a taxonomy id")]
DiscoveryId = Annotated[int, Path(ge=1, le=MAX_ID, description="a discovery id")]
StudyId = Annotated[int, Path(ge=1, le=MAX_ID, description="a study id")]
ParticipantId = Annotated[int, Path(ge=1, le=MAX_ID, description="a participant id")]

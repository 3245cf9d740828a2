"""FastAPI dependencies as ``Annotated`` aliases (``SessionDep``, ``ServicesDep``)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Annotated

from fastapi import Depends, Request
from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.config import Settings

if TYPE_CHECKING:
    from swarmatlas.sessions.compute import Compute
    from swarmatlas.sessions.hub import EventHub
    from swarmatlas.sessions.manager import SessionManager
    from swarmatlas.sessions.renders import RenderStore


@dataclass
class Services:
    """Everything the lifespan builds: settings, database engine, pool, renders, sessions."""

    settings: Settings
    engine: Engine
    compute: Compute
    renders: RenderStore
    hub: EventHub
    sessions: SessionManager


def get_services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services


def get_db(request: Request) -> Iterator[Session]:
    with Session(request.app.state.services.engine) as db:
        yield db


ServicesDep = Annotated[Services, Depends(get_services)]
SessionDep = Annotated[Session, Depends(get_db)]

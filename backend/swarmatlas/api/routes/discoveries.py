"""Discoveries: read, relabel / annotate (PATCH), delete (logged as "unsaved")."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.api.routes.taxonomies import discovery_public
from swarmatlas.api.schemas import DiscoveryPublic, DiscoveryUpdate
from swarmatlas.store import repo

router = APIRouter(prefix="/discoveries", tags=["discoveries"])


@router.get("/{discovery_id}", response_model=DiscoveryPublic)
def read_discovery(discovery_id: int, services: ServicesDep, db: SessionDep) -> DiscoveryPublic:
    return discovery_public(db, services.renders, repo.get_discovery(db, discovery_id=discovery_id))


@router.patch("/{discovery_id}", response_model=DiscoveryPublic)
async def update_discovery(
    discovery_id: int, body: DiscoveryUpdate, services: ServicesDep, db: SessionDep
) -> DiscoveryPublic:
    """Change the label (logged as "labelled" or "relabelled") and/or the note."""
    disc = await services.sessions.update_discovery(
        db, discovery_id=discovery_id, label=body.label, note=body.note
    )
    return discovery_public(db, services.renders, disc)


@router.delete("/{discovery_id}", status_code=204)
async def delete_discovery(discovery_id: int, services: ServicesDep, db: SessionDep) -> None:
    await services.sessions.delete_discovery(db, discovery_id=discovery_id)

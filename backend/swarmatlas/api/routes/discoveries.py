"""Discoveries: read, relabel / annotate (PATCH), delete (logged as "unsaved")."""

from __future__ import annotations

from fastapi import APIRouter, Response

from swarmatlas.api.deps import DbDep, DiscoveriesDep, DiscoveryId, ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.routes.taxonomies import discovery_public
from swarmatlas.api.schemas import DiscoveryPublic, DiscoveryUpdate
from swarmatlas.store import taxonomies

router = APIRouter(prefix="/discoveries", tags=["discoveries"])


@router.get("/{discovery_id:int}", response_model=DiscoveryPublic, responses=responses(404, 422))
def read_discovery(discovery_id: DiscoveryId, services: ServicesDep, db: DbDep) -> DiscoveryPublic:
    disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
    return discovery_public(services.renders, disc, db=db)


@router.patch(
    "/{discovery_id:int}",
    response_model=DiscoveryPublic,
    responses=responses(
        404, 409, 422, e409="a new label, but the taxonomy holds as many labels as it may"
    ),
)
async def update_discovery(
    discovery_id: DiscoveryId,
    body: DiscoveryUpdate,
    services: ServicesDep,
    discoveries: DiscoveriesDep,
    db: DbDep,
) -> DiscoveryPublic:
    """Change the label (logged as "labelled" or "relabelled") and/or the note."""
    disc = discoveries.update(db, discovery_id=discovery_id, label=body.label, note=body.note)
    return discovery_public(services.renders, disc, db=db)


@router.delete(
    "/{discovery_id:int}", status_code=204, response_class=Response, responses=responses(404, 422)
)
async def delete_discovery(
    discovery_id: DiscoveryId, discoveries: DiscoveriesDep, db: DbDep
) -> Response:
    discoveries.delete(db, discovery_id=discovery_id)
    return Response(status_code=204)

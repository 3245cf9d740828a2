"""Robustness of a discovery: ``POST`` computes (or reads the stored) report, ``GET`` the
latest, ``/export`` downloads it as JSON or CSV."""

from __future__ import annotations

import json
from typing import Literal

from fastapi import APIRouter, Request, Response

from swarmatlas.api.deps import DiscoveryId
from swarmatlas.api.errors import responses
from swarmatlas.api.robustness_schemas import RobustnessCreate, RobustnessPublic
from swarmatlas.errors import NotFoundError
from swarmatlas.robustness.report import report_from_json
from swarmatlas.robustness.service import RobustnessService
from swarmatlas.sessions.manager import check_representation
from swarmatlas.store.robustness import RobustnessRow

router = APIRouter(prefix="/discoveries", tags=["robustness"])


def robustness_service(request: Request) -> RobustnessService:
    """The app's one service (made on first use, so the app's lifespan needs no change)."""
    state = request.app.state
    service = getattr(state, "robustness", None)
    if service is None or service.services is not state.swarmatlas.services:
        service = RobustnessService(state.swarmatlas.services)
        state.robustness = service
    return service


def public(row: RobustnessRow) -> RobustnessPublic:
    rep = row.report
    assert row.id is not None
    return RobustnessPublic(
        id=row.id,
        discovery_id=row.discovery_id,
        created_at=row.created_at,
        representation=rep["representation"],
        request=rep["request"],
        judge=rep["judge"],
        nominal_same=rep["nominal_same"],
        conditions=rep["conditions"],
        seconds=rep["seconds"],
    )


@router.post(
    "/{discovery_id:int}/robustness",
    response_model=RobustnessPublic,
    responses=responses(
        404,
        409,
        422,
        e404="no discovery has this id",
        e409="the representation cannot run on this server (e.g. resnet without its weights)",
    ),
)
async def create_robustness(
    discovery_id: DiscoveryId, body: RobustnessCreate, request: Request
) -> RobustnessPublic:
    """Re-run the discovery over the grid and judge each run by the taxonomy's label model;
    a report already computed (this grid, this taxonomy) is read, not computed again."""
    grid = body.to_request()
    service = robustness_service(request)
    if body.representation is not None:
        await check_representation(body.representation, weights=service.services.weights)
    target = service.target(discovery_id, body.representation)
    return public(await service.report(target, grid))


def _latest(request: Request, discovery_id: int) -> RobustnessRow:
    service = robustness_service(request)
    service.target(discovery_id, None)  # 404 when the discovery does not exist
    row = service.latest(discovery_id)
    if row is None:
        raise NotFoundError(f"discovery {discovery_id} has no robustness report yet")
    return row


@router.get(
    "/{discovery_id:int}/robustness",
    response_model=RobustnessPublic,
    responses=responses(404, 422, e404="no such discovery, or no report yet"),
)
def read_robustness(discovery_id: DiscoveryId, request: Request) -> RobustnessPublic:
    """The discovery's latest report."""
    return public(_latest(request, discovery_id))


@router.get(
    "/{discovery_id:int}/robustness/export",
    responses={
        200: {"content": {"application/json": {}, "text/csv": {}}},
        **responses(404, 422, e404="no such discovery, or no report yet"),
    },
)
def export_robustness(
    discovery_id: DiscoveryId, request: Request, format: Literal["json", "csv"] = "json"
) -> Response:
    """The latest report: JSON (with every run's behaviour vector) or CSV (a row a condition)."""
    row = _latest(request, discovery_id)
    name = f"robustness-{discovery_id}.{format}"
    headers = {"Content-Disposition": f'attachment; filename="{name}"'}
    if format == "csv":
        text = report_from_json(row.report).to_csv()
        return Response(text, media_type="text/csv", headers=headers)
    return Response(
        json.dumps(row.report, indent=1), media_type="application/json", headers=headers
    )

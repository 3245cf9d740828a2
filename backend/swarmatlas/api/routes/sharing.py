"""Sharing: one discovery's file (export, import into a taxonomy) and a taxonomy's static report
as a zip download (the folder ``swarmatlas report`` writes)."""

from __future__ import annotations

import asyncio
import json
import re
import shutil
import tempfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import FileResponse
from starlette.background import BackgroundTask

from swarmatlas.api.deps import DbDep, DiscoveriesDep, DiscoveryId, ServicesDep, TaxonomyId
from swarmatlas.api.errors import responses
from swarmatlas.api.routes.taxonomies import discovery_public
from swarmatlas.api.schemas import DiscoveryPublic
from swarmatlas.api.share_schemas import DiscoveryFile
from swarmatlas.capability.resolve import resolve_model
from swarmatlas.sessions.compute import Priority
from swarmatlas.share.extras import report_extras
from swarmatlas.share.report import write_report, zip_folder
from swarmatlas.store import exchange

router = APIRouter(tags=["sharing"])

LinkBase = Annotated[
    str | None,
    Query(
        max_length=500,
        pattern=r"^https?://[!-~]+$",
        description="the server the report's playground links open (default: this one)",
    ),
]


@router.get(
    "/discoveries/{discovery_id:int}/export",
    responses={200: {"content": {"application/json": {}}}, **responses(404, 422)},
)
def export_discovery(discovery_id: DiscoveryId, db: DbDep) -> Response:
    """One discovery as a file (format ``swarmatlas-discovery``) another taxonomy can import,
    with its provenance and lineage."""
    body = json.dumps(exchange.export_discovery(db, discovery_id=discovery_id), indent=1)
    name = f"discovery-{discovery_id}.json"
    headers = {"Content-Disposition": f'attachment; filename="{name}"'}
    return Response(body, media_type="application/json", headers=headers)


@router.post(
    "/taxonomies/{taxonomy_id:int}/import",
    response_model=DiscoveryPublic,
    status_code=201,
    responses=responses(
        404,
        409,
        422,
        e409="the discovery's label is new and the taxonomy holds as many labels as it may",
        e422="not a discovery file, a newer format version than this server reads, or a bad "
        "value (detail names it)",
    ),
)
async def import_discovery(
    taxonomy_id: TaxonomyId,
    body: DiscoveryFile,
    services: ServicesDep,
    discoveries: DiscoveriesDep,
    db: DbDep,
) -> DiscoveryPublic:
    """Add one discovery's file to this taxonomy, recording where it came from."""
    payload = body.model_dump(mode="json", exclude={"file"})
    disc = exchange.import_discovery(db, taxonomy_id=taxonomy_id, payload=payload, file=body.file)
    discoveries.register_imported(db, taxonomy_id=taxonomy_id)
    return discovery_public(services.renders, disc, db=db)


def _file_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", name).strip("-.")[:60] or "taxonomy"


@router.get(
    "/taxonomies/{taxonomy_id:int}/report",
    responses={200: {"content": {"application/zip": {}}}, **responses(404, 422)},
)
async def taxonomy_report(
    taxonomy_id: TaxonomyId,
    request: Request,
    services: ServicesDep,
    db: DbDep,
    link_base: LinkBase = None,
) -> Response:
    """The taxonomy as a self-contained static folder (index.html, a GIF per discovery, genome
    files, the JSON and CSV export, robustness files if computed), zipped. GIFs missing from
    the render cache are rendered first."""
    export = exchange.export_json(db, taxonomy_id=taxonomy_id)
    extras = {d["id"]: report_extras(db, d["id"]) for d in export["discoveries"]}
    db.close()  # rendering may take a while: hold no connection meanwhile
    renders = services.renders
    jobs = [
        renders.job(
            d["genome"], d["seed"], d["n_agents"], d["steps"], model=resolve_model(d["model"])
        )
        for d in export["discoveries"]
    ]
    renders.register(jobs)
    await asyncio.gather(*(renders.ensure(j, priority=Priority.INTERACTIVE) for j in jobs))
    gif_paths = {
        id(d): renders.path(j.key, "gif") for d, j in zip(export["discoveries"], jobs, strict=True)
    }
    base = link_base or services.settings.public_url or str(request.base_url)
    root = f"{_file_name(export['taxonomy']['name'])}-report"
    work = Path(tempfile.mkdtemp(prefix="swarmatlas-report-"))

    def build() -> Path:
        def gif_for(rec: dict[str, Any]) -> bytes:
            return gif_paths[id(rec)].read_bytes()

        write_report(work / root, export, gif_for, link_base=base, extras=extras)
        return zip_folder(work / root, work / f"{root}.zip", root=root)

    try:
        target = await asyncio.to_thread(build)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return FileResponse(
        target,
        media_type="application/zip",
        filename=f"{root}.zip",
        background=BackgroundTask(shutil.rmtree, work, ignore_errors=True),
    )

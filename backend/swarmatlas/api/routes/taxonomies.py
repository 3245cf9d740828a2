"""Taxonomies: create, list, read, labels (add, rename, merge, delete), export and import."""

from __future__ import annotations

import json
from typing import Any, Literal

from fastapi import APIRouter, Path, Response
from sqlmodel import Session

from swarmatlas.api.access import check_tile_source
from swarmatlas.api.auth import CallerDep
from swarmatlas.api.deps import DbDep, DiscoveriesDep, ServicesDep, TaxonomyId
from swarmatlas.api.errors import responses
from swarmatlas.api.model_requests import checked_run, summary
from swarmatlas.api.routes.simulations import suggestions_for
from swarmatlas.api.schemas import (
    DiscoveryCreate,
    DiscoveryPublic,
    LabelCreate,
    LabelMerge,
    LabelRename,
    SuggestionCreate,
    TaxonomyCreate,
    TaxonomyDetail,
    TaxonomyPublic,
    TileDiscoveryCreate,
)
from swarmatlas.api.share_schemas import TaxonomyImport
from swarmatlas.config import LIMITS
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.discoveries import RunSource, TileSource, discovery_job
from swarmatlas.sessions.knowledge import Run
from swarmatlas.sessions.manager import check_representation
from swarmatlas.sessions.renders import RenderStore
from swarmatlas.sessions.vocabulary import Suggestion
from swarmatlas.store import exchange, lineage, taxonomies
from swarmatlas.store.lineage import LineageStep
from swarmatlas.store.model_column import decode_model
from swarmatlas.store.models import Discovery, Taxonomy

router = APIRouter(prefix="/taxonomies", tags=["taxonomies"])

LabelPath = Path(max_length=LIMITS.label_length, description="a label of the taxonomy")


def taxonomy_public(db: Session, tax: Taxonomy) -> TaxonomyPublic:
    assert tax.id is not None
    count = len(taxonomies.list_discoveries(db, taxonomy_id=tax.id))
    return TaxonomyPublic(
        id=tax.id,
        name=tax.name,
        labels=list(tax.labels),
        created_at=tax.created_at,
        discovery_count=count,
        lineage=[
            LineageStep.model_validate(x) for x in lineage.taxonomy_lineage(db, taxonomy_id=tax.id)
        ],
    )


def discovery_public(
    renders: RenderStore, disc: Discovery, *, db: Session, steps: list[Any] | None = None
) -> DiscoveryPublic:
    """A discovery with its render links (registered when it was saved) and its lineage
    (``steps``; None: read here)."""
    key = discovery_job(renders, disc).key
    # attribute access (not model_dump) reloads a row expired by an earlier commit
    data: dict[str, Any] = {name: getattr(disc, name) for name in Discovery.model_fields}
    model = decode_model(data.pop("model"))
    if steps is None:
        found = lineage.discovery_lineages(db, discovery_ids=[disc.id] if disc.id else [])
        steps = found.get(disc.id or -1, [])
    return DiscoveryPublic(
        **{**data, **renders.links(key).model_dump()},
        lineage=steps,
        model=summary(model),
        model_definition=model.to_json(),
    )


@router.post("", response_model=TaxonomyPublic, status_code=201, responses=responses(422))
def create_taxonomy(body: TaxonomyCreate, db: DbDep) -> TaxonomyPublic:
    """A new taxonomy; without labels it starts with the paper's 23 behaviours plus Random."""
    return taxonomy_public(db, taxonomies.create_taxonomy(db, name=body.name, labels=body.labels))


@router.get("", response_model=list[TaxonomyPublic])
def list_taxonomies(db: DbDep) -> list[TaxonomyPublic]:
    return [taxonomy_public(db, t) for t in taxonomies.list_taxonomies(db)]


@router.post("/import", response_model=TaxonomyPublic, status_code=201, responses=responses(422))
async def import_taxonomy(
    body: TaxonomyImport, db: DbDep, discoveries: DiscoveriesDep
) -> TaxonomyPublic:
    """Create a taxonomy from a JSON export (any format version up to this server's; the export
    round-trips), recording where it came from on the taxonomy and each discovery (one
    transaction: a failed import leaves nothing behind)."""
    payload = body.model_dump(mode="json", exclude={"name", "file"})
    tax = exchange.import_json(db, payload=payload, name=body.name, file=body.file)
    assert tax.id is not None
    discoveries.register_imported(db, taxonomy_id=tax.id)
    return taxonomy_public(db, tax)


@router.get("/{taxonomy_id:int}", response_model=TaxonomyDetail, responses=responses(404, 422))
def read_taxonomy(taxonomy_id: TaxonomyId, services: ServicesDep, db: DbDep) -> TaxonomyDetail:
    tax = taxonomies.get_taxonomy(db, taxonomy_id=taxonomy_id)
    rows = taxonomies.list_discoveries(db, taxonomy_id=taxonomy_id)
    steps = lineage.discovery_lineages(db, discovery_ids=[d.id for d in rows if d.id])
    discs = [
        discovery_public(services.renders, d, db=db, steps=steps.get(d.id or -1, [])) for d in rows
    ]
    return TaxonomyDetail(**taxonomy_public(db, tax).model_dump(), discoveries=discs)


@router.post(
    "/{taxonomy_id:int}/labels",
    response_model=TaxonomyPublic,
    responses=responses(404, 409, 422, e409="the taxonomy holds as many labels as it may"),
)
def add_taxonomy_label(taxonomy_id: TaxonomyId, body: LabelCreate, db: DbDep) -> TaxonomyPublic:
    """Append a label (nothing changes when it is there already)."""
    tax = taxonomies.add_label(db, taxonomy_id=taxonomy_id, label=body.label)
    return taxonomy_public(db, tax)


@router.patch(
    "/{taxonomy_id:int}/labels/{label}",
    response_model=TaxonomyPublic,
    responses=responses(404, 409, 422, e409="the new name is a label already (merge instead)"),
)
def rename_taxonomy_label(
    taxonomy_id: TaxonomyId, body: LabelRename, db: DbDep, label: str = LabelPath
) -> TaxonomyPublic:
    """Rename a label, here and on every discovery that carries it."""
    tax = taxonomies.rename_label(db, taxonomy_id=taxonomy_id, old=label, new=body.name)
    return taxonomy_public(db, tax)


@router.delete(
    "/{taxonomy_id:int}/labels/{label}",
    response_model=TaxonomyPublic,
    responses=responses(404, 409, 422, e409="discoveries carry the label (merge it instead)"),
)
def delete_taxonomy_label(
    taxonomy_id: TaxonomyId, db: DbDep, label: str = LabelPath
) -> TaxonomyPublic:
    """Remove a label no discovery carries."""
    tax = taxonomies.delete_label(db, taxonomy_id=taxonomy_id, label=label)
    return taxonomy_public(db, tax)


@router.post(
    "/{taxonomy_id:int}/labels/merge",
    response_model=TaxonomyPublic,
    responses=responses(
        404, 409, 422, e404="the taxonomy does not exist", e409="a source is not a label of it"
    ),
)
def merge_taxonomy_labels(taxonomy_id: TaxonomyId, body: LabelMerge, db: DbDep) -> TaxonomyPublic:
    """Relabel every discovery of ``sources`` as ``into``; the sources leave the label set."""
    tax = taxonomies.merge_labels(db, taxonomy_id=taxonomy_id, sources=body.sources, into=body.into)
    return taxonomy_public(db, tax)


@router.post(
    "/{taxonomy_id:int}/discoveries",
    response_model=DiscoveryPublic,
    status_code=201,
    responses=responses(
        404,
        409,
        422,
        e404="the taxonomy does not exist",
        e409="the session, generation or tile named does not exist, or a new label but the "
        "taxonomy holds as many labels as it may",
    ),
)
async def create_taxonomy_discovery(
    taxonomy_id: TaxonomyId,
    body: DiscoveryCreate,
    services: ServicesDep,
    discoveries: DiscoveriesDep,
    db: DbDep,
    caller: CallerDep,
) -> DiscoveryPublic:
    """Save a behaviour: a session's tile (copied, and logged as "saved"), or a genome + seed.
    A participant saves tiles of the session in progress only."""
    source: TileSource | RunSource
    check_tile_source(db, caller, getattr(body, "session_id", None))
    if isinstance(body, TileDiscoveryCreate):
        source = TileSource(session_id=body.session_id, generation=body.generation, tile=body.tile)
    else:
        run = checked_run(body)
        source = RunSource(
            genome=run.genome,
            seed=body.seed,
            n_agents=run.n_agents,
            steps=body.steps,
            generation=body.generation,
            tile=body.tile,
            model=run.model,
        )
    disc = await discoveries.save(
        db, taxonomy_id=taxonomy_id, source=source, label=body.label, note=body.note
    )
    return discovery_public(services.renders, disc, db=db)


@router.post(
    "/{taxonomy_id:int}/suggestions",
    response_model=list[Suggestion],
    responses=responses(
        404,
        409,
        422,
        e404="the taxonomy does not exist",
        e409="the representation cannot run on this server",
    ),
)
async def suggest_taxonomy_labels(
    taxonomy_id: TaxonomyId, body: SuggestionCreate, services: ServicesDep, db: DbDep
) -> list[Suggestion]:
    """Up to 3 labels of this taxonomy a run may deserve (its nearest labelled discoveries in
    the representation, with calibrated confidence; gallery behaviours stand in for labels
    without discoveries unless ``suggestions`` is "own")."""
    taxonomies.get_taxonomy(db, taxonomy_id=taxonomy_id)
    db.close()
    await check_representation(body.representation, weights=services.weights)
    run = Run(tuple(body.genome), body.seed, body.n_agents, body.steps)
    vector = await services.knowledge.vectors(
        [run], body.representation, priority=Priority.INTERACTIVE
    )
    return await suggestions_for(
        services, taxonomy_id, body.representation, vector, body.suggestions
    )


@router.get(
    "/{taxonomy_id:int}/export",
    responses={
        200: {"content": {"application/json": {}, "text/csv": {}}},
        **responses(404, 422),
    },
)
def export_taxonomy(
    taxonomy_id: TaxonomyId, db: DbDep, format: Literal["json", "csv"] = "json"
) -> Response:
    """Every discovery with label, genome (9 numbers), seed, counts, mode, session, generation."""
    if format == "csv":
        text = exchange.export_csv(db, taxonomy_id=taxonomy_id)
        return Response(
            text,
            media_type="text/csv",
            headers={"Content-Disposition": f'attachment; filename="taxonomy-{taxonomy_id}.csv"'},
        )
    body = json.dumps(exchange.export_json(db, taxonomy_id=taxonomy_id), indent=1)
    return Response(body, media_type="application/json")

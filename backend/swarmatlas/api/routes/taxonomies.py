"""Taxonomies: create, list, read, labels (add, rename, merge, delete), export and import."""

from __future__ import annotations

import json
from typing import Any, Literal

from fastapi import APIRouter, Response
from sqlmodel import Session

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.api.links import register_render
from swarmatlas.api.schemas import (
    DiscoveryCreate,
    DiscoveryPublic,
    LabelCreate,
    LabelMerge,
    LabelRename,
    TaxonomyCreate,
    TaxonomyDetail,
    TaxonomyImport,
    TaxonomyPublic,
)
from swarmatlas.sessions.renders import RenderStore
from swarmatlas.store import exchange, repo
from swarmatlas.store.models import Discovery, Taxonomy

router = APIRouter(prefix="/taxonomies", tags=["taxonomies"])


def taxonomy_public(db: Session, tax: Taxonomy) -> TaxonomyPublic:
    assert tax.id is not None
    count = len(repo.list_discoveries(db, taxonomy_id=tax.id))
    return TaxonomyPublic(
        id=tax.id,
        name=tax.name,
        labels=list(tax.labels),
        created_at=tax.created_at,
        discovery_count=count,
    )


def discovery_public(db: Session, renders: RenderStore, disc: Discovery) -> DiscoveryPublic:
    _, links = register_render(
        db, renders, genome=disc.genome, seed=disc.seed, n_agents=disc.n_agents, steps=disc.steps
    )
    # attribute access (not model_dump) reloads a row expired by an earlier commit
    data: dict[str, Any] = {name: getattr(disc, name) for name in Discovery.model_fields}
    return DiscoveryPublic(**{**data, **links})


@router.post("", response_model=TaxonomyPublic, status_code=201)
def create_taxonomy(body: TaxonomyCreate, db: SessionDep) -> TaxonomyPublic:
    """A new taxonomy; without labels it starts with the paper's 23 behaviours plus Random."""
    return taxonomy_public(db, repo.create_taxonomy(db, name=body.name, labels=body.labels))


@router.get("", response_model=list[TaxonomyPublic])
def list_taxonomies(db: SessionDep) -> list[TaxonomyPublic]:
    return [taxonomy_public(db, t) for t in repo.list_taxonomies(db)]


@router.post("/import", response_model=TaxonomyPublic, status_code=201)
def import_taxonomy(body: TaxonomyImport, db: SessionDep) -> TaxonomyPublic:
    """Create a taxonomy from a JSON export (the export round-trips)."""
    payload = body.model_dump(exclude={"name"})
    return taxonomy_public(db, exchange.import_json(db, payload=payload, name=body.name))


@router.get("/{taxonomy_id}", response_model=TaxonomyDetail)
def read_taxonomy(taxonomy_id: int, services: ServicesDep, db: SessionDep) -> TaxonomyDetail:
    tax = repo.get_taxonomy(db, taxonomy_id=taxonomy_id)
    discs = [
        discovery_public(db, services.renders, d)
        for d in repo.list_discoveries(db, taxonomy_id=taxonomy_id)
    ]
    return TaxonomyDetail(**taxonomy_public(db, tax).model_dump(), discoveries=discs)


@router.post("/{taxonomy_id}/labels", response_model=TaxonomyPublic)
def add_taxonomy_label(taxonomy_id: int, body: LabelCreate, db: SessionDep) -> TaxonomyPublic:
    return taxonomy_public(db, repo.add_label(db, taxonomy_id=taxonomy_id, label=body.label))


@router.patch("/{taxonomy_id}/labels/{label}", response_model=TaxonomyPublic)
def rename_taxonomy_label(
    taxonomy_id: int, label: str, body: LabelRename, db: SessionDep
) -> TaxonomyPublic:
    """Rename a label, here and on every discovery that carries it."""
    tax = repo.rename_label(db, taxonomy_id=taxonomy_id, old=label, new=body.name)
    return taxonomy_public(db, tax)


@router.delete("/{taxonomy_id}/labels/{label}", response_model=TaxonomyPublic)
def delete_taxonomy_label(taxonomy_id: int, label: str, db: SessionDep) -> TaxonomyPublic:
    return taxonomy_public(db, repo.delete_label(db, taxonomy_id=taxonomy_id, label=label))


@router.post("/{taxonomy_id}/labels/merge", response_model=TaxonomyPublic)
def merge_taxonomy_labels(taxonomy_id: int, body: LabelMerge, db: SessionDep) -> TaxonomyPublic:
    """Relabel every discovery of ``sources`` as ``into``; the sources leave the label set."""
    tax = repo.merge_labels(db, taxonomy_id=taxonomy_id, sources=body.sources, into=body.into)
    return taxonomy_public(db, tax)


@router.post("/{taxonomy_id}/discoveries", response_model=DiscoveryPublic, status_code=201)
async def create_taxonomy_discovery(
    taxonomy_id: int, body: DiscoveryCreate, services: ServicesDep, db: SessionDep
) -> DiscoveryPublic:
    """Save a behaviour: a genome + seed, or a session's tile (copied, and logged as "saved")."""
    disc = await services.sessions.save_discovery(db, taxonomy_id=taxonomy_id, body=body)
    return discovery_public(db, services.renders, disc)


@router.get(
    "/{taxonomy_id}/export",
    responses={200: {"content": {"application/json": {}, "text/csv": {}}}},
)
def export_taxonomy(
    taxonomy_id: int, db: SessionDep, format: Literal["json", "csv"] = "json"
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

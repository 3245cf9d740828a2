"""``GET /api/gallery``: the paper's 23 behaviours with render URLs."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.api.links import register_render
from swarmatlas.api.schemas import GalleryItem
from swarmatlas.gallery import gallery
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS

router = APIRouter(tags=["gallery"])

GALLERY_SEED = 1  # the reference's viewing seed (spec §1.4)


@router.get("/gallery", response_model=list[GalleryItem])
def list_gallery(services: ServicesDep, db: SessionDep) -> list[GalleryItem]:
    """The 23 behaviours of the paper's appendix (renders are made on first request)."""
    items = []
    for b in gallery():
        _, links = register_render(
            db,
            services.renders,
            genome=b.genome,
            seed=GALLERY_SEED,
            n_agents=DEFAULT_AGENTS,
            steps=DEFAULT_STEPS,
        )
        items.append(
            GalleryItem(
                slug=b.slug,
                name=b.name,
                description=b.description,
                genome=list(b.genome),
                seed=GALLERY_SEED,
                n_agents=DEFAULT_AGENTS,
                steps=DEFAULT_STEPS,
                **links,
            )
        )
    return items

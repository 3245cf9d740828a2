"""``GET /api/gallery``: the paper's 23 behaviours with render URLs."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.schemas import GalleryItem
from swarmatlas.defaults import PAPER
from swarmatlas.gallery import gallery
from swarmatlas.sessions.renders import RenderJob, RenderStore

router = APIRouter(tags=["gallery"])

GALLERY_SEED = 1  # the reference's viewing seed (spec §1.4)


def gallery_jobs(renders: RenderStore) -> list[RenderJob]:
    """The gallery's render jobs (the app registers them at start-up)."""
    return [renders.job(b.genome, GALLERY_SEED, PAPER.n_agents, PAPER.steps) for b in gallery()]


@router.get("/gallery", response_model=list[GalleryItem])
def list_gallery(services: ServicesDep) -> list[GalleryItem]:
    """The 23 behaviours of the paper's appendix (renders are made on first request)."""
    renders = services.renders
    return [
        GalleryItem(
            slug=b.slug,
            name=b.name,
            description=b.description,
            genome=list(b.genome),
            seed=GALLERY_SEED,
            n_agents=PAPER.n_agents,
            steps=PAPER.steps,
            **renders.links(job.key).model_dump(),
        )
        for b, job in zip(gallery(), gallery_jobs(renders), strict=True)
    ]

"""``GET /api/gallery``: the paper's 23 behaviours with render URLs; ``?model=NAME`` the
gallery of a capability model (docs/beyond-two-types.md); ``GET /api/gallery/{model}/{slug}.gif``
the stored GIF of one of a model's behaviours."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Path, Query
from fastapi.responses import Response
from pydantic import BaseModel, Field

from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import GalleryItem
from swarmatlas.capability import CapabilityModel, get_model
from swarmatlas.capability.resolve import model_summary
from swarmatlas.defaults import PAPER
from swarmatlas.errors import NotFoundError
from swarmatlas.gallery import (
    PAPER_GALLERY,
    ModelBehaviour,
    gallery,
    gallery_models,
    model_gallery,
)
from swarmatlas.sessions.renders import RenderJob, RenderStore

router = APIRouter(tags=["gallery"])

GALLERY_SEED = 1  # the reference's viewing seed (spec §1.4)
API_PREFIX = "/api"  # router.py's (importing it here would be circular)
GIF_SIZE = 240  # small: a gallery shows many at once (and docs/ stores the same files)
GIF_EVERY = 40  # ticks between frames: 31 frames of a 1200-tick run (small files)


def run_gif(model: CapabilityModel, genome: Sequence[float], seed: int) -> bytes:
    """The GIF of one run under ``model`` (genome ``(L,)``), in the model's type colours with
    its legend: 240 px, a frame every 40 ticks (same run, same bytes)."""
    from swarmatlas.render.gif import render_gif
    from swarmatlas.workers.tasks import model_trajectory

    traj = model_trajectory(np.asarray(genome), int(seed), steps=PAPER.steps, model=model)
    return render_gif(traj, size=GIF_SIZE, frame_every=GIF_EVERY, model=model)


def behaviour_gif(b: ModelBehaviour) -> bytes:
    """The GIF of one behaviour of a model's gallery: its run on its seed."""
    return run_gif(get_model(b.model), b.genome, b.seed)


@lru_cache(maxsize=32)
def _gif(model: str, slug: str) -> bytes:
    for b in model_gallery(model):
        if b.slug == slug:
            return behaviour_gif(b)
    raise KeyError(f"model {model!r} has no behaviour {slug!r}")


class ModelGalleryItem(BaseModel):
    """One behaviour of a model's gallery (the paper's, or one found under another model)."""

    slug: str
    name: str
    description: str
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    gif_url: str
    png_url: str | None = Field(default=None, description="the paper's entries only")
    other_seeds: list[int] = Field(default_factory=list, description="seeds it was checked on")
    robustness: str | None = Field(default=None, description="what those seeds showed")


class ModelGalleryPublic(BaseModel):
    """A model's gallery; a model without one has no entries and a ``note`` that says so."""

    model: dict[str, Any] = Field(description="model_summary: name, n_types, type_colours, ...")
    entries: list[ModelGalleryItem]
    note: str | None = None
    models: list[str] = Field(description="the models that have a gallery, the paper's first")


def gallery_jobs(renders: RenderStore) -> list[RenderJob]:
    """The gallery's render jobs (the app registers them at start-up)."""
    return [renders.job(b.genome, GALLERY_SEED, PAPER.n_agents, PAPER.steps) for b in gallery()]


def paper_items(renders: RenderStore) -> list[GalleryItem]:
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


def model_items(name: str) -> list[ModelGalleryItem]:
    """The entries of a non-paper model's gallery ([] when it has none)."""
    if name not in gallery_models():
        return []
    n = get_model(name).n_agents
    return [
        ModelGalleryItem(
            slug=b.slug,
            name=b.name,
            description=b.description,
            genome=list(b.genome),
            seed=b.seed,
            n_agents=n,
            steps=PAPER.steps,
            gif_url=f"{API_PREFIX}/gallery/{name}/{b.slug}.gif",
            other_seeds=list(b.other_seeds),
            robustness=b.robustness,
        )
        for b in model_gallery(name)
    ]


@router.get(
    "/gallery",
    response_model=list[GalleryItem] | ModelGalleryPublic,
    responses=responses(422, e422="an unknown model (field model)"),
)
def list_gallery(
    services: ServicesDep,
    model: Annotated[
        str | None,
        Query(description="a preset name; without it, the paper's 23 as a plain list"),
    ] = None,
) -> list[GalleryItem] | ModelGalleryPublic:
    """The paper's 23 behaviours (renders are made on first request); with ``model``, that
    model's gallery with its summary (the legend's data)."""
    if model is None:
        return paper_items(services.renders)
    chosen = get_model(model)  # InvalidInputError(field="model") -> 422 listing the presets
    if model == PAPER_GALLERY:
        entries = [
            ModelGalleryItem(**item.model_dump(exclude={"key"}))
            for item in paper_items(services.renders)
        ]
    else:
        entries = model_items(model)
    note = None
    if not entries:
        note = (
            f"no behaviours have been collected for the model {model!r} yet; models with a "
            f"gallery: {', '.join(gallery_models())}"
        )
    return ModelGalleryPublic(
        model=model_summary(chosen), entries=entries, note=note, models=list(gallery_models())
    )


@router.get(
    "/gallery/{model}/{slug}.gif",
    response_class=Response,
    responses={
        200: {"content": {"image/gif": {}}},
        **responses(404, 422, e422="a model or slug that is not a lowercase name"),
    },
)
def read_gallery_gif(
    model: Annotated[str, Path(pattern="^[a-z0-9-]+$")],
    slug: Annotated[str, Path(pattern="^[a-z0-9-]+$")],
) -> Response:
    """The stored GIF of one behaviour of a model's gallery."""
    try:
        data = _gif(model, slug)
    except KeyError as exc:
        raise NotFoundError(str(exc.args[0])) from None
    return Response(
        data, media_type="image/gif", headers={"Cache-Control": "public, max-age=86400"}
    )

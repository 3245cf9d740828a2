"""``GET /api/renders/{key}.gif|png``: content-addressed files, re-rendered when missing."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter
from fastapi.responses import FileResponse

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.sessions.renders import KEY_LENGTH, KEY_PATTERN, RenderJob
from swarmatlas.store import records
from swarmatlas.store.repo import NotFoundError

router = APIRouter(tags=["renders"])

_MEDIA = {"gif": "image/gif", "png": "image/png"}


@router.get(
    "/renders/{key}.{kind}",
    response_class=FileResponse,
    responses={200: {"content": {"image/gif": {}, "image/png": {}}}, 404: {}},
)
async def read_render(
    key: str, kind: Literal["gif", "png"], services: ServicesDep, db: SessionDep
) -> FileResponse:
    """A render file; waits for an in-flight render and re-renders a missing file on demand."""
    if not KEY_PATTERN.match(key):
        raise NotFoundError(f"render key must be {KEY_LENGTH} lowercase hex digits, got {key!r}")
    store = services.renders
    if not store.exists(key):
        spec = records.get_render_spec(db, key=key)
        job = RenderJob(
            genome=tuple(spec.genome),
            seed=spec.seed,
            n_agents=spec.n_agents,
            steps=spec.steps,
            settings=tuple(sorted(spec.settings.items())),
        )
        db.close()  # hold no connection while the render runs
        await store.ensure(job)
    return FileResponse(
        store.path(key, kind),
        media_type=_MEDIA[kind],
        headers={"Cache-Control": "public, max-age=31536000, immutable"},
    )

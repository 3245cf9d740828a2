"""``GET /api/renders/{key}.gif|png``: content-addressed files, re-rendered when missing."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Path
from fastapi.responses import FileResponse

from swarmatlas.api.deps import DbDep, ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.sessions.renders import KEY_LENGTH, RenderJob
from swarmatlas.store import renders as render_rows

router = APIRouter(tags=["renders"])

_MEDIA = {"gif": "image/gif", "png": "image/png"}
RenderKey = Path(
    pattern=f"^[0-9a-f]{{{KEY_LENGTH}}}$", description=f"{KEY_LENGTH} lowercase hex digits"
)


@router.get(
    "/renders/{key}.{kind}",
    response_class=FileResponse,
    responses={
        200: {"content": {"image/gif": {}, "image/png": {}}},
        **responses(404, 422, e404="no render has this key"),
    },
)
async def read_render(
    services: ServicesDep, db: DbDep, kind: Literal["gif", "png"], key: str = RenderKey
) -> FileResponse:
    """A render file; waits for an in-flight render and re-renders a missing file on demand."""
    store = services.renders
    if not store.exists(key):
        job = RenderJob.from_spec(render_rows.get_render_spec(db, key=key))
        db.close()  # hold no connection while the render runs
        await store.ensure(job)
    return FileResponse(
        store.path(key, kind),
        media_type=_MEDIA[kind],
        headers={"Cache-Control": "public, max-age=31536000, immutable"},
    )

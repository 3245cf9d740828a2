"""``GET /api/renders/{key}.gif|png``: content-addressed files, re-rendered when missing;
``GET /api/renders/{key}/animation``: the same run as GIF, MP4 or WebM with frame rate and size."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Path, Query
from fastapi.responses import FileResponse

from swarmatlas.api.deps import DbDep, ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.render.gif import DEFAULT_FPS, MIN_SIZE
from swarmatlas.render.video import MAX_VIDEO_FPS, MEDIA_TYPES, ffmpeg_module
from swarmatlas.sessions.animations import AnimationOptions, animation_store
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


AnimationFormat = Literal["gif", "mp4", "webm"]


@router.get(
    "/renders/{key}/animation",
    response_class=FileResponse,
    responses={
        200: {"content": {"image/gif": {}, "video/mp4": {}, "video/webm": {}}},
        **responses(
            404,
            422,
            e404="no render has this key",
            e422="a bad format, fps or size, or mp4/webm on an install without the video extra",
        ),
    },
)
async def read_animation(
    services: ServicesDep,
    db: DbDep,
    key: str = RenderKey,
    format: Annotated[
        AnimationFormat, Query(description="gif (the default), mp4 (H.264) or webm (VP9)")
    ] = "gif",
    fps: Annotated[
        float, Query(ge=1, le=MAX_VIDEO_FPS, description="frames per second (gif: up to 50)")
    ] = DEFAULT_FPS,
    size: Annotated[
        int | None, Query(ge=MIN_SIZE, le=1000, description="pixels (default: the render's)")
    ] = None,
) -> FileResponse:
    """The render's run as an animation: the GIF by default (the render's own file for the
    default options), MP4 or WebM (the ``video`` extra); made once per options, kept."""
    job = RenderJob.from_spec(render_rows.get_render_spec(db, key=key))
    db.close()  # hold no connection while the animation renders
    default_size = int(dict(job.settings).get("size", 300))
    options = AnimationOptions(format, fps, default_size if size is None else size).checked()
    if options.format != "gif":
        ffmpeg_module()  # a clear 422 naming the extra before any work
    headers = {"Cache-Control": "public, max-age=31536000, immutable"}
    store = animation_store(services.renders, services.compute)
    if store.is_default(job, options):
        await services.renders.ensure(job)
        path = services.renders.path(key, "gif")
    else:
        path = await store.ensure(job, options)
    return FileResponse(
        path,
        media_type=MEDIA_TYPES[options.format],
        headers=headers,
        filename=f"swarm-{key}.{options.format}",
        content_disposition_type="inline",
    )

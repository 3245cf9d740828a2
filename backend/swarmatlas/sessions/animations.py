"""Animations with their own options (MP4, WebM, or a GIF at another frame rate or size):
content-addressed files ``<renders_dir>/animations/<key>.<format>`` beside the renders.

An animation's key is :func:`~swarmatlas.sessions.renders.render_key` of its render's run and
settings plus the animation options, so it is cached as the renders are: made once, and made
again from the render's spec row (the base key and the options are in the request) when the
file is missing. The GIF of the default options *is* the render's own GIF (same bytes), so
:meth:`AnimationStore.is_default` sends those to the render store instead.
"""

from __future__ import annotations

import asyncio
import os
import uuid
import weakref
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from swarmatlas.render.gif import DEFAULT_FPS
from swarmatlas.render.video import check_animation_options
from swarmatlas.sessions.compute import Compute
from swarmatlas.sessions.renders import KEY_PATTERN, RenderJob, RenderStore, render_key
from swarmatlas.workers.animation import render_animation
from swarmatlas.workers.scheduler import Priority


@dataclass(frozen=True)
class AnimationOptions:
    """What to encode: ``format`` gif/mp4/webm, ``fps`` frames per second, ``size`` pixels."""

    format: str = "gif"
    fps: float = DEFAULT_FPS
    size: int = 300

    def checked(self) -> AnimationOptions:
        """The options validated (InvalidInputError names the field)."""
        fmt, fps, size = check_animation_options(self.format, self.fps, self.size)
        return AnimationOptions(fmt, fps, size)


def animation_key(job: RenderJob, options: AnimationOptions) -> str:
    """The content address of ``job``'s run encoded with ``options``."""
    settings = dict(job.settings)
    settings["animation"] = {"format": options.format, "fps": repr(float(options.fps))}
    settings["size"] = int(options.size)
    return render_key(job.genome, job.seed, job.n_agents, job.steps, settings)


class AnimationStore:
    """Animation files of one render store, rendered in its workers, one render per key."""

    def __init__(self, renders: RenderStore, compute: Compute) -> None:
        self.renders = renders
        self.compute = compute
        self.root = renders.root / "animations"
        self._inflight: dict[str, asyncio.Future[None]] = {}

    def is_default(self, job: RenderJob, options: AnimationOptions) -> bool:
        """Whether ``options`` ask for exactly the render's own GIF."""
        size = dict(job.settings).get("size")
        return options.format == "gif" and options.fps == DEFAULT_FPS and options.size == size

    def path(self, key: str, fmt: str) -> Path:
        if not KEY_PATTERN.match(key) or fmt not in ("gif", "mp4", "webm"):
            raise ValueError("animation key must be hex digits and format gif, mp4 or webm")
        return self.root / f"{key}.{fmt}"

    async def ensure(self, job: RenderJob, options: AnimationOptions) -> Path:
        """The file of ``job`` with ``options``, rendered (interactive) unless it exists."""
        key = animation_key(job, options)
        target = self.path(key, options.format)
        if target.is_file():
            return target
        running = self._inflight.get(key)
        if running is not None:
            await asyncio.shield(running)
            return target
        # A task of its own, shielded: a request that goes away does not stop the render, so
        # its file still lands (and no worker writes a temporary file nobody removes).
        task = asyncio.ensure_future(self._render(job, options, target))
        self._inflight[key] = task
        task.add_done_callback(lambda t: self._done(key, t))
        await asyncio.shield(task)
        return target

    def _done(self, key: str, task: asyncio.Future[None]) -> None:
        self._inflight.pop(key, None)
        if not task.cancelled():
            task.exception()  # retrieved: the waiters (if any) re-raise it

    async def _render(self, job: RenderJob, options: AnimationOptions, target: Path) -> None:
        self.root.mkdir(parents=True, exist_ok=True)
        tmp = self.root / f".{target.stem}.{uuid.uuid4().hex}.{options.format}"
        settings = {k: v for k, v in dict(job.settings).items() if k != "size"}
        try:
            fut = self.compute.pool.submit_task(
                render_animation,
                np.asarray(job.genome),
                job.seed,
                job.n_agents,
                job.steps,
                str(tmp),
                format=options.format,
                fps=options.fps,
                size=options.size,
                priority=Priority.INTERACTIVE,
                group=f"animation:{target.stem}",
                **settings,
            )
            await asyncio.wrap_future(fut)
            os.replace(tmp, target)  # a crash never leaves half a file under a real key
        finally:
            tmp.unlink(missing_ok=True)


_STORES: weakref.WeakKeyDictionary[RenderStore, AnimationStore] = weakref.WeakKeyDictionary()


def animation_store(renders: RenderStore, compute: Compute) -> AnimationStore:
    """The one :class:`AnimationStore` of a render store (made on first use)."""
    store = _STORES.get(renders)
    if store is None:
        store = _STORES[renders] = AnimationStore(renders, compute)
    return store

"""Content-addressed render files: ``<renders_dir>/<key>.gif`` and ``<key>.png``.

The key is a truncated sha256 of (genome floats' repr, seed, agents, steps, render settings), so
the same behaviour is never rendered twice and a missing file can always be re-rendered from the
:class:`~swarmatlas.store.models.RenderSpec` row. A worker writes temporary files that are then
renamed into place, so a crash never leaves a half-written GIF under a real key.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import os
import re
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

KEY_LENGTH = 32
KEY_PATTERN = re.compile(rf"^[0-9a-f]{{{KEY_LENGTH}}}$")
RENDER_KINDS = ("gif", "png")


@dataclass(frozen=True)
class RenderJob:
    """What to render: one run and the picture settings."""

    genome: tuple[float, ...]
    seed: int
    n_agents: int
    steps: int
    settings: tuple[tuple[str, Any], ...]

    @property
    def key(self) -> str:
        return render_key(self.genome, self.seed, self.n_agents, self.steps, dict(self.settings))


class Renderer(Protocol):
    """Anything that writes a :class:`RenderJob`'s GIF and PNG to two paths, off the loop."""

    async def render(self, job: RenderJob, gif_path: Path, png_path: Path) -> None: ...


def render_key(
    genome: Sequence[float], seed: int, n_agents: int, steps: int, settings: dict[str, Any]
) -> str:
    """The content address of a render (hex, KEY_LENGTH characters)."""
    blob = json.dumps(
        {
            "genome": [repr(float(x)) for x in genome],
            "seed": int(seed),
            "agents": int(n_agents),
            "steps": int(steps),
            "render": {k: settings[k] for k in sorted(settings)},
        },
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:KEY_LENGTH]


def render_urls(key: str) -> dict[str, str]:
    """The API paths of a render's GIF and PNG."""
    return {"gif_url": f"/api/renders/{key}.gif", "png_url": f"/api/renders/{key}.png"}


class RenderStore:
    """Render files under one folder, with in-flight de-duplication of identical jobs."""

    def __init__(self, root: Path, renderer: Renderer, settings: dict[str, Any]) -> None:
        self.root = Path(root)
        self.root.mkdir(parents=True, exist_ok=True)
        self.renderer = renderer
        self.settings = dict(settings)
        self._inflight: dict[str, asyncio.Future[None]] = {}
        self._tasks: set[asyncio.Task[str]] = set()
        #: keys whose RenderSpec row is known to exist (saves a query per tile per view)
        self.registered: set[str] = set()

    def job(self, genome: Sequence[float], seed: int, n_agents: int, steps: int) -> RenderJob:
        return RenderJob(
            genome=tuple(float(x) for x in genome),
            seed=int(seed),
            n_agents=int(n_agents),
            steps=int(steps),
            settings=tuple(sorted(self.settings.items())),
        )

    def path(self, key: str, kind: str) -> Path:
        """The file of a key; refuses anything that is not a plain key (never leaves root)."""
        if not KEY_PATTERN.match(key) or kind not in RENDER_KINDS:
            raise ValueError(f"render key must be {KEY_LENGTH} hex digits and kind gif or png")
        return self.root / f"{key}.{kind}"

    def exists(self, key: str) -> bool:
        return all(self.path(key, k).is_file() for k in RENDER_KINDS)

    async def ensure(self, job: RenderJob) -> str:
        """Render ``job`` unless its files exist; concurrent calls share one render."""
        key = job.key
        if self.exists(key):
            return key
        running = self._inflight.get(key)
        if running is not None:
            await asyncio.shield(running)
            return key
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        self._inflight[key] = fut
        try:
            tmp = {k: self.root / f".{key}.{uuid.uuid4().hex}.{k}" for k in RENDER_KINDS}
            try:
                await self.renderer.render(job, tmp["gif"], tmp["png"])
                for kind in ("png", "gif"):  # the GIF last: exists() tests both
                    os.replace(tmp[kind], self.path(key, kind))
            finally:
                for path in tmp.values():
                    path.unlink(missing_ok=True)
            fut.set_result(None)
        except BaseException as exc:
            fut.set_exception(exc)
            fut.exception()  # mark retrieved; waiters re-raise it
            raise
        finally:
            self._inflight.pop(key, None)
        return key

    def ensure_soon(self, job: RenderJob) -> asyncio.Task[str]:
        """Start rendering in the background; the task is kept until done."""
        task = asyncio.create_task(self.ensure(job))
        self._tasks.add(task)
        task.add_done_callback(self._done)
        return task

    def _done(self, task: asyncio.Task[str]) -> None:
        self._tasks.discard(task)
        if not task.cancelled():
            task.exception()

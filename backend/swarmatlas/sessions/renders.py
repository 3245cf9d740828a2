"""Content-addressed render files: ``<renders_dir>/<key>.gif`` and ``<key>.png``.

The key is a truncated sha256 of (genome floats' repr, seed, agents, steps, render settings and,
for a capability model other than the paper's, the model's digest; the paper's keys are exactly
those made before models existed), so
the same behaviour is never rendered twice and a missing file can always be re-rendered from the
:class:`~swarmatlas.store.models.RenderSpec` row. :meth:`RenderStore.register` is the one place
that writes those rows: whatever shows a render (a tile, a discovery, the gallery, the
playground) registers it when it is created, never when it is read. A worker writes temporary
files that are then renamed into place, so a crash never leaves a half-written GIF under a real
key. The URL of a render is ``<url_prefix>/<key>.gif``; the API says what the prefix is.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import os
import re
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.sessions.vocabulary import RenderLinks
from swarmatlas.store.model_column import decode_model, encode_model
from swarmatlas.store.renders import RenderSpecFields
from swarmatlas.workers.scheduler import Priority


def render_group(key: str) -> str:
    """The dispatch group of one render (so a GET for it can promote just that render)."""
    return f"render:{key}"


KEY_LENGTH = 32
KEY_PATTERN = re.compile(rf"^[0-9a-f]{{{KEY_LENGTH}}}$")
RENDER_KINDS = ("gif", "png")


@dataclass(frozen=True)
class RenderJob:
    """What to render: one run (under its capability model) and the picture settings."""

    genome: tuple[float, ...]
    seed: int
    n_agents: int
    steps: int
    settings: tuple[tuple[str, Any], ...]
    model: CapabilityModel = PAPER_MODEL

    @property
    def key(self) -> str:
        return render_key(
            self.genome, self.seed, self.n_agents, self.steps, dict(self.settings), self.model
        )

    def spec(self) -> RenderSpecFields:
        """The spec row that lets the render be made again from its key (``model``: only for a
        model other than the paper's, whose specs are as they were)."""
        spec: RenderSpecFields = {
            "key": self.key,
            "genome": list(self.genome),
            "seed": self.seed,
            "n_agents": self.n_agents,
            "steps": self.steps,
            "settings": dict(self.settings),
        }
        text = encode_model(self.model)
        if text is not None:
            spec["model"] = text
        return spec

    @classmethod
    def from_spec(cls, spec: Any) -> RenderJob:
        """From a stored spec (anything with genome, seed, n_agents, steps, settings and
        optionally ``model``, the column text: None is the paper's)."""
        return cls(
            genome=tuple(float(x) for x in spec.genome),
            seed=int(spec.seed),
            n_agents=int(spec.n_agents),
            steps=int(spec.steps),
            settings=tuple(sorted(dict(spec.settings).items())),
            model=decode_model(getattr(spec, "model", None)),
        )


class Renderer(Protocol):
    """Anything that writes a :class:`RenderJob`'s GIF and PNG to two paths, off the loop, and
    can run a queued render sooner (``promote(render_group(key), to=...)``)."""

    async def render(
        self, job: RenderJob, gif_path: Path, png_path: Path, *, priority: Priority
    ) -> None: ...

    def promote(self, group: Any, to: Priority = ...) -> None: ...


def render_key(
    genome: Sequence[float],
    seed: int,
    n_agents: int,
    steps: int,
    settings: dict[str, Any],
    model: CapabilityModel = PAPER_MODEL,
) -> str:
    """The content address of a render (hex, KEY_LENGTH characters); a model other than the
    paper's adds its digest (the paper's keys keep every byte)."""
    body: dict[str, Any] = {
        "genome": [repr(float(x)) for x in genome],
        "seed": int(seed),
        "agents": int(n_agents),
        "steps": int(steps),
        "render": {k: settings[k] for k in sorted(settings)},
    }
    if not model.is_paper:
        body["model"] = model.digest()
    blob = json.dumps(body, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:KEY_LENGTH]


SaveSpecs = Callable[[list[RenderSpecFields]], object]


class RenderStore:
    """Render files under one folder, with in-flight de-duplication of identical jobs.

    Args:
        root: the folder of the files.
        renderer: writes a job's GIF and PNG (None: this store only registers, e.g. offline).
        settings: the picture settings every job gets (``size``, ``frame_every``).
        save_specs: writes spec rows (one transaction); :meth:`register` calls it for new keys.
        url_prefix: the URL path the files are served under.
    """

    def __init__(
        self,
        root: Path,
        renderer: Renderer | None,
        settings: dict[str, Any],
        *,
        save_specs: SaveSpecs,
        url_prefix: str = "/renders",
    ) -> None:
        self.root = Path(root)
        if renderer is not None:
            self.root.mkdir(parents=True, exist_ok=True)
        self.renderer = renderer
        self.settings = dict(settings)
        self.url_prefix = url_prefix.rstrip("/")
        self._save_specs = save_specs
        self._inflight: dict[str, asyncio.Future[None]] = {}
        self._urgency: dict[str, Priority] = {}  # in-flight key -> the priority it runs at
        self._tasks: set[asyncio.Task[str]] = set()
        self._registered: set[str] = set()  # keys whose spec row exists (saves a query each)

    def job(
        self,
        genome: Sequence[float],
        seed: int,
        n_agents: int,
        steps: int,
        *,
        model: CapabilityModel = PAPER_MODEL,
    ) -> RenderJob:
        return RenderJob(
            genome=tuple(float(x) for x in genome),
            seed=int(seed),
            n_agents=int(n_agents),
            steps=int(steps),
            settings=tuple(sorted(self.settings.items())),
            model=model,
        )

    def register(self, jobs: Sequence[RenderJob]) -> None:
        """Save the specs of jobs not registered yet, in one transaction: the one place that
        makes a render's key re-renderable."""
        new = {job.key: job for job in jobs if job.key not in self._registered}
        if new:
            self._save_specs([job.spec() for job in new.values()])
            self._registered.update(new)

    def links(self, key: str) -> RenderLinks:
        """The render's key and the URLs of its GIF and PNG."""
        base = f"{self.url_prefix}/{key}"
        return RenderLinks(key=key, gif_url=f"{base}.gif", png_url=f"{base}.png")

    def path(self, key: str, kind: str) -> Path:
        """The file of a key; refuses anything that is not a plain key (never leaves root)."""
        if not KEY_PATTERN.match(key) or kind not in RENDER_KINDS:
            raise ValueError(f"render key must be {KEY_LENGTH} hex digits and kind gif or png")
        return self.root / f"{key}.{kind}"

    def exists(self, key: str) -> bool:
        return all(self.path(key, k).is_file() for k in RENDER_KINDS)

    async def ensure(self, job: RenderJob, *, priority: Priority = Priority.INTERACTIVE) -> str:
        """Render ``job`` unless its files exist; concurrent calls share one render.

        ``priority``: interactive when someone waits for the file now (a GET): a render already
        queued at a lower priority is promoted.
        """
        key = job.key
        if self.exists(key):
            return key
        running = self._inflight.get(key)
        if running is not None:
            if priority < self._urgency.get(key, priority) and self.renderer is not None:
                self._urgency[key] = priority
                self.renderer.promote(render_group(key), priority)
            await asyncio.shield(running)
            return key
        if self.renderer is None:
            raise RuntimeError("this render store has no renderer")
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        self._inflight[key] = fut
        self._urgency[key] = priority
        try:
            tmp = {k: self.root / f".{key}.{uuid.uuid4().hex}.{k}" for k in RENDER_KINDS}
            try:
                await self.renderer.render(job, tmp["gif"], tmp["png"], priority=priority)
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
            self._urgency.pop(key, None)
        return key

    def ensure_soon(
        self, job: RenderJob, *, priority: Priority = Priority.SOON
    ) -> asyncio.Task[str]:
        """Render ahead of being asked (at ``SOON``: the GET that then asks for the file promotes
        it); the task is kept until done."""
        task = asyncio.create_task(self.ensure(job, priority=priority))
        self._tasks.add(task)
        task.add_done_callback(self._done)
        return task

    def _done(self, task: asyncio.Task[str]) -> None:
        self._tasks.discard(task)
        if not task.cancelled():
            task.exception()

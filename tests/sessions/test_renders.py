"""RenderStore: content addresses, one render per key even when asked concurrently, safety."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest

from swarmatlas.sessions.renders import RenderJob, RenderStore, render_key
from swarmatlas.store.renders import RenderSpecFields
from swarmatlas.workers.scheduler import Priority
from tests.support import eventually


class SpecLog:
    """A ``save_specs`` that remembers what it was asked to save."""

    def __init__(self) -> None:
        self.saved: list[list[RenderSpecFields]] = []

    def __call__(self, specs: list[RenderSpecFields]) -> int:
        self.saved.append(specs)
        return len(specs)


class CountingRenderer:
    """Counts renders; with a ``gate``, a render waits for it (is in flight until it is set)."""

    def __init__(self, fail: bool = False) -> None:
        self.calls = 0
        self.fail = fail
        self.gate: asyncio.Event | None = None

    async def render(
        self, job: RenderJob, gif_path: Path, png_path: Path, *, priority: Priority
    ) -> None:
        self.calls += 1
        if self.gate is not None:
            await self.gate.wait()
        if self.fail:
            raise RuntimeError("renderer broke")
        gif_path.write_bytes(b"GIF89a" + job.key.encode())
        png_path.write_bytes(b"\x89PNG" + job.key.encode())


GENOME = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.5]


def test_key_depends_on_every_input() -> None:
    base = render_key(GENOME, 1, 24, 100, {"size": 300})
    assert len(base) == 32
    assert render_key(GENOME, 1, 24, 100, {"size": 300}) == base
    assert render_key([*GENOME[:8], 0.25], 1, 24, 100, {"size": 300}) != base
    assert render_key(GENOME, 2, 24, 100, {"size": 300}) != base
    assert render_key(GENOME, 1, 30, 100, {"size": 300}) != base
    assert render_key(GENOME, 1, 24, 101, {"size": 300}) != base
    assert render_key(GENOME, 1, 24, 100, {"size": 301}) != base


def test_concurrent_requests_share_one_render(tmp_path: Path) -> None:
    renderer = CountingRenderer()
    store = RenderStore(tmp_path, renderer, {"size": 64}, save_specs=SpecLog())
    job = store.job(GENOME, 1, 24, 100)

    async def go() -> list[str]:
        renderer.gate = asyncio.Event()
        calls = [asyncio.create_task(store.ensure(job)) for _ in range(10)]
        # every call has run up to its first wait: one render in flight, nine waiting for it
        await eventually(lambda: renderer.calls == 1, what="the first render starts")
        assert not any(c.done() for c in calls)
        renderer.gate.set()
        return await asyncio.gather(*calls)

    keys = asyncio.run(go())
    assert set(keys) == {job.key}
    assert renderer.calls == 1
    assert store.path(job.key, "gif").read_bytes().startswith(b"GIF89a")
    asyncio.run(go())
    assert renderer.calls == 1  # files exist: nothing re-rendered
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"{job.key}.gif", f"{job.key}.png"]


def test_a_failed_render_leaves_no_file_and_can_be_retried(tmp_path: Path) -> None:
    renderer = CountingRenderer(fail=True)
    store = RenderStore(tmp_path, renderer, {"size": 64}, save_specs=SpecLog())
    job = store.job(GENOME, 1, 24, 100)
    with pytest.raises(RuntimeError, match="renderer broke"):
        asyncio.run(store.ensure(job))
    assert list(tmp_path.iterdir()) == []
    renderer.fail = False
    asyncio.run(store.ensure(job))
    assert store.exists(job.key)


@pytest.mark.parametrize("key", ["../etc/passwd", "a" * 31, "A" * 32, "g" * 32, ""])
def test_paths_never_leave_the_render_folder(tmp_path: Path, key: str) -> None:
    store = RenderStore(tmp_path, CountingRenderer(), {}, save_specs=SpecLog())
    with pytest.raises(ValueError, match="hex"):
        store.path(key, "gif")
    with pytest.raises(ValueError):
        store.path("a" * 32, "exe")


def test_register_saves_each_new_spec_once_and_links_use_the_prefix(tmp_path: Path) -> None:
    log = SpecLog()
    store = RenderStore(tmp_path, None, {"size": 64}, save_specs=log, url_prefix="/x/renders/")
    a, b = store.job(GENOME, 1, 24, 100), store.job(GENOME, 2, 24, 100)
    store.register([a, b, a])
    store.register([b])
    assert [[s["key"] for s in batch] for batch in log.saved] == [[a.key, b.key]]
    assert log.saved[0][0] == {
        "key": a.key,
        "genome": GENOME,
        "seed": 1,
        "n_agents": 24,
        "steps": 100,
        "settings": {"size": 64},
    }
    links = store.links(a.key)
    assert links.gif_url == f"/x/renders/{a.key}.gif" and links.png_url.endswith(".png")
    assert RenderJob.from_spec(type("Row", (), log.saved[0][0])()) == a  # the row remakes it
    assert not tmp_path.joinpath("nothing").exists()

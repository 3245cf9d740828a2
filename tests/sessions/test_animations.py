"""AnimationStore: one render per (run, options) even when asked concurrently; kept; safe."""

from __future__ import annotations

import asyncio
from concurrent.futures import Future
from pathlib import Path
from typing import Any

import pytest

from swarmatlas.sessions.animations import AnimationOptions, AnimationStore, animation_key
from swarmatlas.sessions.renders import RenderStore
from tests.support import eventually

GENOME = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.5]


class HeldPool:
    """``submit_task`` that records each call and leaves it pending until :meth:`finish`."""

    def __init__(self) -> None:
        self.calls: list[tuple[tuple[Any, ...], dict[str, Any], Future[bytes]]] = []

    def submit_task(self, fn: Any, *args: Any, **kwargs: Any) -> Future[bytes]:
        fut: Future[bytes] = Future()
        self.calls.append((args, kwargs, fut))
        return fut

    def finish(self, k: int, fail: bool = False) -> None:
        args, kwargs, fut = self.calls[k]
        if fail:
            fut.set_exception(RuntimeError("encoder broke"))
            return
        data = f"{kwargs['format']}-{kwargs['fps']}-{kwargs['size']}".encode()
        Path(args[4]).write_bytes(data)  # the worker writes the temporary path
        fut.set_result(data)


class FakeCompute:
    def __init__(self) -> None:
        self.pool = HeldPool()


def _store(tmp_path: Path) -> tuple[AnimationStore, HeldPool]:
    compute = FakeCompute()
    renders = RenderStore(tmp_path, None, {"size": 64, "frame_every": 10}, save_specs=len)
    return AnimationStore(renders, compute), compute.pool  # type: ignore[arg-type]


def test_concurrent_requests_share_one_render_and_the_file_is_kept(tmp_path: Path) -> None:
    store, pool = _store(tmp_path)
    job = store.renders.job(GENOME, 1, 24, 100)
    mp4 = AnimationOptions("mp4", 25.0, 64)

    async def main() -> None:
        a = asyncio.ensure_future(store.ensure(job, mp4))
        b = asyncio.ensure_future(store.ensure(job, mp4))
        await eventually(lambda: len(pool.calls) == 1)
        await asyncio.sleep(0)  # one more turn of the loop for b: no clock involved
        assert len(pool.calls) == 1
        pool.finish(0)
        pa, pb = await asyncio.gather(a, b)
        assert pa == pb and pa.read_bytes() == b"mp4-25.0-64"
        assert await store.ensure(job, mp4) == pa  # kept: no second render
        assert len(pool.calls) == 1

    asyncio.run(main())
    assert not [p for p in store.root.iterdir() if p.name.startswith(".")]


def test_the_key_depends_on_every_option() -> None:
    renders = RenderStore(Path("/nonexistent"), None, {"size": 64}, save_specs=len)
    job = renders.job(GENOME, 1, 24, 100)
    keys = {
        animation_key(job, AnimationOptions(f, fps, size))
        for f in ("gif", "mp4", "webm")
        for fps in (10.0, 25.0)
        for size in (64, 128)
    }
    assert len(keys) == 12


def test_a_failed_render_leaves_no_file_and_is_tried_again(tmp_path: Path) -> None:
    store, pool = _store(tmp_path)
    job = store.renders.job(GENOME, 2, 24, 100)
    webm = AnimationOptions("webm", 10.0, 64)

    async def main() -> None:
        first = asyncio.ensure_future(store.ensure(job, webm))
        await eventually(lambda: len(pool.calls) == 1)
        pool.finish(0, fail=True)
        with pytest.raises(RuntimeError, match="encoder broke"):
            await first
        again = asyncio.ensure_future(store.ensure(job, webm))
        await eventually(lambda: len(pool.calls) == 2)
        pool.finish(1)
        assert (await again).read_bytes() == b"webm-10.0-64"

    asyncio.run(main())
    assert [p.name for p in store.root.iterdir() if p.name.startswith(".")] == []


def test_a_request_that_goes_away_does_not_stop_the_render(tmp_path: Path) -> None:
    store, pool = _store(tmp_path)
    job = store.renders.job(GENOME, 3, 24, 100)
    gif = AnimationOptions("gif", 5.0, 64)
    target = store.path(animation_key(job, gif), "gif")

    async def main() -> None:
        asker = asyncio.ensure_future(store.ensure(job, gif))
        await eventually(lambda: len(pool.calls) == 1)
        asker.cancel()
        await asyncio.sleep(0)  # lets the cancellation reach the task (a loop turn, no clock)
        pool.finish(0)
        await eventually(target.is_file)

    asyncio.run(main())
    assert target.read_bytes() == b"gif-5.0-64"

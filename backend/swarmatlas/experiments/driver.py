"""The whole automated sweep on one pool, every run at once.

Each run (novelty search or random archive) is driven by a thread of its own: its generations go
to the pool one after another (a search needs its last generation to breed the next), but all
runs are in flight together, so a pool of W workers has work for all of them and the sweep
takes about 1/W of the work. As soon as a run's archive is complete its clusterings go to the
pool as tasks, then the renders of their representatives. Everything a step finishes is written
at once (the run folders per generation, each taxonomy, each render), so an interrupted sweep
resumes where it stopped and the results are the same bytes as one run after another.

With ``runs_at_once=1`` the runs go one after another, for a pool that runs in the calling
thread (``SerialPool``: numba already uses every core within one batch).
"""

from __future__ import annotations

import functools
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import FIRST_EXCEPTION, Future, ThreadPoolExecutor, wait
from pathlib import Path
from typing import Any

from swarmatlas.experiments.plan import RunSpec, SweepConfig
from swarmatlas.experiments.sweep import (
    SweepTimes,
    prepare,
    run_archive,
    saved_taxonomy,
    taxonomy_json,
    write_json,
)
from swarmatlas.search.archive import Archive
from swarmatlas.sessions.renders import render_key
from swarmatlas.workers import tasks
from swarmatlas.workers.base import EvaluationPool
from swarmatlas.workers.scheduler import Priority

Progress = Callable[[str, int], None]  # (the run that moved, simulations finished in the sweep)


class _StoppedError(Exception):
    """Another run failed: this one stops after its last finished generation."""


#: Renders per task: about 0.3 s of work at the paper's size, so per-task costs stay small.
RENDERS_PER_TASK = 5


class Renders:
    """The representatives' renders of one sweep: each key rendered once (a few per task, on
    the pool's workers, the bytes written here), written atomically (a temporary file renamed,
    the GIF last: a key is done when both files exist)."""

    def __init__(self, pool: EvaluationPool, config: SweepConfig, renders_dir: Path) -> None:
        self.pool, self.config, self.dir = pool, config, renders_dir
        self.rendered = 0
        self.first: float | None = None
        self.last: float | None = None
        self._lock = threading.Lock()
        self._pending: dict[str, tuple[Future[list[dict[str, Any]]], int]] = {}
        self._done: set[str] = set()
        renders_dir.mkdir(parents=True, exist_ok=True)

    def submit(self, taxonomy: dict[str, Any], group: str) -> list[str]:
        """Queue the renders a taxonomy's representatives still need; their keys."""
        settings = self.config.render_settings()
        keys: list[str] = []
        todo: dict[str, tuple[list[float], int]] = {}
        with self._lock:
            for member in taxonomy["representatives"]:
                genome, seed = [float(x) for x in member["genome"]], int(member["seed"])
                key = self._key(genome, seed, settings)
                if key in self._pending or key in todo:
                    keys.append(key)
                elif (
                    not (self.dir / f"{key}.gif").is_file()
                    or not (self.dir / f"{key}.png").is_file()
                ):
                    todo[key] = (genome, seed)
                    keys.append(key)
            names = list(todo)
            for a in range(0, len(names), RENDERS_PER_TASK):
                batch = names[a : a + RENDERS_PER_TASK]
                fut = self.pool.submit_task(
                    tasks.render_many,
                    [todo[k] for k in batch],
                    self.config.n_agents,
                    self.config.steps,
                    priority=Priority.BACKGROUND,
                    group=group,
                    **settings,
                    **self._model,
                )
                for i, key in enumerate(batch):
                    self._pending[key] = (fut, i)
                self.first = self.first or time.perf_counter()
        return keys

    @property
    def _model(self) -> dict[str, Any]:
        """``{"model": ...}`` for a model other than the paper's (whose calls stay as they were)."""
        return {} if self.config.model.is_paper else {"model": self.config.model}

    def _key(self, genome: list[float], seed: int, settings: dict[str, Any]) -> str:
        """The server's render key (another model's keys also hash its digest)."""
        n, steps = self.config.n_agents, self.config.steps
        return render_key(genome, seed, n, steps, settings, **self._model)

    def wait(self, keys: list[str]) -> None:
        """Wait for these renders and put each in place (once, whoever waits first)."""
        for key in keys:
            fut, i = self._pending[key]
            data = fut.result()[i]
            with self._lock:
                if key in self._done:
                    continue
                tmp_gif, tmp_png = self.dir / f".{key}.tmp.gif", self.dir / f".{key}.tmp.png"
                tasks.write_render(data, str(tmp_gif), str(tmp_png))
                os.replace(tmp_png, self.dir / f"{key}.png")
                os.replace(tmp_gif, self.dir / f"{key}.gif")
                self._done.add(key)
                self.rendered += 1
                self.last = time.perf_counter()


class _Sweep:
    """The shared state of one sweep's run threads."""

    def __init__(
        self,
        out: Path,
        config: SweepConfig,
        pool: EvaluationPool,
        renders: Renders | None,
        progress: Progress | None,
    ) -> None:
        self.out, self.config, self.pool, self.renders = out, config, pool, renders
        self.progress = progress
        self.times = SweepTimes()
        self.stop = threading.Event()
        self._lock = threading.Lock()
        self._finished: dict[str, int] = {}

    def _moved(self, slug: str, done: int) -> None:
        with self._lock:
            self._finished[slug] = done
            total = sum(self._finished.values())
            if self.progress is not None:
                self.progress(slug, total)
        if self.stop.is_set():
            raise _StoppedError(slug)

    def run(self, spec: RunSpec) -> list[dict[str, Any]]:
        """One run from its archive to its renders; its taxonomies in ``config.methods`` order."""
        if self.stop.is_set():
            raise _StoppedError(spec.slug)
        start = time.perf_counter()
        evaluate = functools.partial(
            self.pool.evaluate,
            priority=Priority.BACKGROUND,
            group=spec.slug,
            model=self.config.model,
        )
        on_block = functools.partial(self._moved, spec.slug)
        archive = run_archive(spec, self.config, self.out, evaluate, on_block=on_block)
        self.times.runs[spec.slug] = round(time.perf_counter() - start, 3)
        self._moved(spec.slug, self.config.run_size(spec.source))
        taxonomies = self._cluster(spec, archive)
        if self.renders is not None:
            keys = [k for tax in taxonomies for k in self.renders.submit(tax, spec.slug)]
            self.renders.wait(keys)
        return taxonomies

    def _cluster(self, spec: RunSpec, archive: Archive) -> list[dict[str, Any]]:
        start = time.perf_counter()
        saved = {m: saved_taxonomy(spec, self.out, m) for m in self.config.methods}
        futures = {
            m: self.pool.submit_task(taxonomy_json, spec, self.config, archive, m, group=spec.slug)
            for m, data in saved.items()
            if data is None
        }
        taxonomies = []
        for method, data in saved.items():
            if data is None:
                data = futures[method].result()
                write_json(spec.taxonomy_path(self.out, method), data)
            self.times.clustering[spec.key(method)] = round(time.perf_counter() - start, 3)
            taxonomies.append(data)
        return taxonomies


def run_sweep(
    root: str | os.PathLike[str],
    config: SweepConfig,
    pool: EvaluationPool,
    *,
    renders: bool = True,
    renders_dir: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
    runs_at_once: int | None = None,
) -> tuple[list[dict[str, Any]], SweepTimes]:
    """Run the whole sweep (resuming); every taxonomy's JSON in plan order, and the timings.

    Args:
        pool: where the simulations, clusterings and renders run (any ``EvaluationPool``).
        renders: render the representatives (GIF + PNG each).
        renders_dir: where renders go (default ``<root>/renders``); pass the server's
            ``<data-dir>/renders`` so sessions find them.
        progress: called with (run slug, simulations finished in the whole sweep).
        runs_at_once: runs in flight together (default: all of them).

    A run that fails stops the others after their current generation; the first error is
    raised once every run has stopped, and everything finished is on disk.
    """
    out = prepare(root, config)
    rdir = Path(renders_dir) if renders_dir is not None else out / "renders"
    render_store = Renders(pool, config, rdir) if renders else None
    sweep = _Sweep(out, config, pool, render_store, progress)
    specs = config.runs()
    threads = len(specs) if runs_at_once is None else max(1, min(runs_at_once, len(specs)))
    with ThreadPoolExecutor(max_workers=threads, thread_name_prefix="swarmatlas-run") as ex:
        futures = [ex.submit(sweep.run, spec) for spec in specs]
        try:
            done, _ = wait(futures, return_when=FIRST_EXCEPTION)
            if any(f.exception() is not None for f in done):
                sweep.stop.set()
            wait(futures)
        except BaseException:
            sweep.stop.set()  # e.g. Ctrl-C: each run stops after its current generation
            for fut in futures:
                fut.cancel()
            raise
    errors = [f.exception() for f in futures if f.exception() is not None]
    first = next((e for e in errors if not isinstance(e, _StoppedError)), None)
    if first is not None:
        raise first
    if render_store is not None:
        sweep.times.rendered = render_store.rendered
        if render_store.first is not None and render_store.last is not None:
            sweep.times.renders = round(render_store.last - render_store.first, 3)
    return [tax for fut in futures for tax in fut.result()], sweep.times

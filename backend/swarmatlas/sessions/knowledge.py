"""What the server knows from the person's labels: behaviour vectors, suggestions, the metric.

For each (taxonomy, representation) in use it keeps the labelled discoveries' behaviour vectors
(computed once per run and stored, :mod:`swarmatlas.store.vectors`), and from them

- label **suggestions** for any shown behaviour (:meth:`Knowledge.suggest`, synchronous and read
  only, so a view can call it): the nearest saved discoveries in the representation,
  standardised, with a confidence calibrated on the taxonomy itself; while a label has no
  discovery yet, the paper's 23 gallery behaviours (seeds 0-4) stand in for it, marked
  ``source: "gallery"``;
- the **learned metric** (:meth:`Knowledge.metric`) of ``learn_from_labels`` sessions.

Every representation is standardised by its gallery vectors' scale (fixed, so distances do not
drift as discoveries are added). :meth:`Knowledge.refresh` re-reads a taxonomy (after a save,
when a session starts); everything it computes runs off the event loop at ``Priority.SOON``.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.defaults import PAPER
from swarmatlas.gallery import gallery
from swarmatlas.learning import LabelModel, Metric, Scale, fit_label_model, fit_metric
from swarmatlas.sessions.compute import Compute, Priority
from swarmatlas.sessions.vocabulary import Suggestion
from swarmatlas.store import taxonomies
from swarmatlas.store import vectors as vector_rows

log = logging.getLogger(__name__)

#: Seeds of the gallery prior (the benchmark asks about seeds 5-9).
PRIOR_SEEDS = tuple(range(5))
SuggestionMode = Literal["prior", "own", "off"]


@dataclass(frozen=True)
class Run:
    """A run whose vector is wanted."""

    genome: tuple[float, ...]
    seed: int
    n_agents: int
    steps: int


@dataclass(frozen=True)
class Examples:
    """Labelled vectors ``(N, D)``; ``version`` changes whenever they do."""

    vectors: np.ndarray
    labels: tuple[str, ...]
    version: tuple[tuple[int, str], ...]


class Knowledge:
    """Vectors, suggestion models and metrics, kept per (taxonomy, representation)."""

    def __init__(self, engine: Engine, compute: Compute) -> None:
        self.engine = engine
        self.compute = compute
        self._prior: dict[str, tuple[Scale, Examples]] = {}
        self._examples: dict[tuple[int, str], Examples] = {}
        #: every (taxonomy, representation) asked for, its first refresh maybe still running
        self._followed: set[tuple[int, str]] = set()
        self._models: dict[tuple[int, str, str, object], LabelModel | None] = {}
        self._metrics: dict[tuple[int, str, int, object, object], Metric | None] = {}
        self._locks: dict[object, asyncio.Lock] = {}
        self._tasks: set[asyncio.Task[None]] = set()

    def _lock(self, key: object) -> asyncio.Lock:
        return self._locks.setdefault(key, asyncio.Lock())

    # --- vectors -----------------------------------------------------------------------------
    async def vectors(
        self, runs: Sequence[Run], representation: str, *, priority: Priority = Priority.SOON
    ) -> np.ndarray:
        """``(R, D)`` vectors of the runs: stored ones read, the others computed and stored."""
        keys = [
            vector_rows.vector_key(r.genome, r.seed, r.n_agents, r.steps, representation)
            for r in runs
        ]
        known = await asyncio.to_thread(self._read, keys)
        missing: dict[tuple[int, int], list[int]] = {}
        for i, (run, key) in enumerate(zip(runs, keys, strict=True)):
            if key not in known:
                missing.setdefault((run.n_agents, run.steps), []).append(i)
        for (n_agents, steps), idx in missing.items():
            out = await self.compute.evaluate(
                np.asarray([runs[i].genome for i in idx], dtype=np.float64),
                np.asarray([runs[i].seed for i in idx], dtype=np.int64),
                n_agents=n_agents,
                steps=steps,
                representation=representation,
                priority=priority,
                group="knowledge",
            )
            new = {keys[i]: out[j].tolist() for j, i in enumerate(idx)}
            await asyncio.to_thread(self._write, representation, new)
            known.update(new)
        if not runs:
            return np.zeros((0, 0))
        return np.asarray([known[k] for k in keys], dtype=np.float64)

    def _read(self, keys: list[str]) -> dict[str, list[float]]:
        with Session(self.engine) as db:
            return vector_rows.get_vectors(db, keys=keys)

    def _write(self, representation: str, new: dict[str, list[float]]) -> None:
        with Session(self.engine) as db:
            vector_rows.save_vectors(db, representation=representation, vectors=new)

    # --- the gallery prior and the scale -------------------------------------------------------
    async def prior(self, representation: str) -> tuple[Scale, Examples]:
        """The representation's scale and the gallery examples (computed once)."""
        if representation in self._prior:
            return self._prior[representation]
        async with self._lock(("prior", representation)):
            if representation not in self._prior:
                items = gallery()
                runs = [
                    Run(tuple(b.genome), s, PAPER.n_agents, PAPER.steps)
                    for b in items
                    for s in PRIOR_SEEDS
                ]
                v = await self.vectors(runs, representation)
                labels = tuple(b.name for b in items for _ in PRIOR_SEEDS)
                self._prior[representation] = (Scale.of(v), Examples(v, labels, ()))
        return self._prior[representation]

    def scale(self, representation: str) -> Scale | None:
        """The representation's scale, once :meth:`prior` has run (None before)."""
        found = self._prior.get(representation)
        return None if found is None else found[0]

    # --- a taxonomy's labelled discoveries ------------------------------------------------------
    async def refresh(self, taxonomy_id: int, representation: str) -> Examples:
        """Re-read the taxonomy's labelled discoveries and their vectors in ``representation``."""
        self._followed.add((taxonomy_id, representation))  # later changes refresh it again
        await self.prior(representation)
        async with self._lock(("taxonomy", taxonomy_id, representation)):
            rows = await asyncio.to_thread(self._labelled, taxonomy_id)
            runs = [Run(tuple(g), s, n, t) for _, _, g, s, n, t in rows]
            v = await self.vectors(runs, representation) if runs else np.zeros((0, 0))
            version = tuple((i, label) for i, label, *_ in rows)
            ex = Examples(v, tuple(label for _, label, *_ in rows), version)
            self._examples[(taxonomy_id, representation)] = ex
            return ex

    def _labelled(self, taxonomy_id: int) -> list[tuple[int, str, list[float], int, int, int]]:
        with Session(self.engine) as db:
            return [
                (int(d.id or 0), d.label, list(d.genome), d.seed, d.n_agents, d.steps)
                for d in taxonomies.list_discoveries(db, taxonomy_id=taxonomy_id)
                if d.label
            ]

    def examples(self, taxonomy_id: int, representation: str) -> Examples | None:
        return self._examples.get((taxonomy_id, representation))

    def refresh_soon(self, taxonomy_id: int) -> None:
        """After the taxonomy changed: refresh every representation known for it, off the
        request (a failure is logged; the old knowledge stays). That includes representations
        whose first refresh is still running: it may have read the discoveries before this
        change, and refreshes of one pair run one after another, each reading them anew."""
        for tax, rep in sorted(self._followed):  # every key of _examples is followed
            if tax == taxonomy_id:
                self.refresh_later(tax, rep)

    def refresh_later(self, taxonomy_id: int, representation: str) -> None:
        """:meth:`refresh` in the background (a session starts: its first views want it)."""
        task = asyncio.create_task(self._refresh_logged(taxonomy_id, representation))
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def close(self) -> None:
        """Stop the refreshes still running (the server is stopping)."""
        for task in list(self._tasks):
            task.cancel()
        for task in list(self._tasks):
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task

    async def _refresh_logged(self, taxonomy_id: int, representation: str) -> None:
        try:
            await self.refresh(taxonomy_id, representation)
        except Exception as exc:  # knowledge is an aid: never fail the person's request
            log.warning("refreshing taxonomy %s (%s) failed: %r", taxonomy_id, representation, exc)

    # --- suggestions ---------------------------------------------------------------------------
    def suggest(
        self,
        taxonomy_id: int,
        representation: str,
        vectors: np.ndarray,
        mode: SuggestionMode,
        *,
        k: int = 3,
    ) -> list[list[Suggestion]]:
        """Up to ``k`` suggestions for each of ``vectors (T, D)`` (read only; empty lists when
        nothing is known yet or ``mode`` is off)."""
        v = np.atleast_2d(np.asarray(vectors, dtype=np.float64))
        empty: list[list[Suggestion]] = [[] for _ in range(v.shape[0])]
        if mode == "off" or v.size == 0 or representation not in self._prior:
            return empty
        model = self._model(taxonomy_id, representation, mode)
        if model is None:
            return empty
        own = set(self._own_labels(taxonomy_id, representation))
        return [
            [
                Suggestion(label=label, confidence=round(p, 4), source=source_of(label, own))
                for label, p in row
            ]
            for row in model.suggest(v, k)
        ]

    def _own_labels(self, taxonomy_id: int, representation: str) -> tuple[str, ...]:
        ex = self._examples.get((taxonomy_id, representation))
        return () if ex is None else ex.labels

    def _model(self, taxonomy_id: int, representation: str, mode: str) -> LabelModel | None:
        scale, prior = self._prior[representation]
        ex = self._examples.get((taxonomy_id, representation))
        key = (taxonomy_id, representation, mode, None if ex is None else ex.version)
        if key not in self._models:
            vectors: list[np.ndarray] = []
            labels: list[str] = []
            if ex is not None and ex.labels:
                vectors.append(ex.vectors)
                labels.extend(ex.labels)
            if mode == "prior":
                keep = [i for i, label in enumerate(prior.labels) if label not in labels]
                vectors.append(prior.vectors[keep])
                labels.extend(prior.labels[i] for i in keep)
            for old in [k for k in self._models if k[:3] == key[:3]]:
                del self._models[old]  # only the latest version of the examples is asked for
            self._models[key] = (
                fit_label_model(np.concatenate(vectors), labels, scale=scale) if labels else None
            )
        return self._models[key]

    # --- the learned metric --------------------------------------------------------------------
    def metric(
        self, taxonomy_id: int, representation: str, *, seed: int, scale: Scale | None = None
    ) -> Metric | None:
        """NCA on the taxonomy's labelled discoveries (None until 2 labels have 2 each), in
        ``scale`` (default: the representation's gallery scale; Guided passes its own); fitted
        once per version of the examples and scale. Call it off the event loop (it fits)."""
        ex = self._examples.get((taxonomy_id, representation))
        own = scale is not None
        scale = scale if own else self.scale(representation)
        if ex is None or scale is None or not ex.labels:
            return None
        which = (scale.mean.tobytes(), scale.std.tobytes()) if own else None
        key = (taxonomy_id, representation, seed, which, ex.version)
        if key not in self._metrics:
            for old in [k for k in self._metrics if k[:4] == key[:4]]:
                del self._metrics[old]  # only the latest version is asked for
            self._metrics[key] = fit_metric(scale.apply(ex.vectors), ex.labels, seed=seed)
        return self._metrics[key]


def source_of(label: str, own: set[str]) -> Literal["taxonomy", "gallery"]:
    return "taxonomy" if label in own else "gallery"

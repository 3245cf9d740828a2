"""What a Guided session explores and how it picks a round from it (no store, no event loop).

The pool is built in blocks of ``block`` swarms: even blocks come from a seeded random reservoir
(genomes uniform on the discrete domain: the random archive's sequence,
:func:`~swarmatlas.search.random_archive.random_samples`), odd blocks are the generations of a
novelty search in the session's representation, as it is (never in a learned metric: a block
must not depend on when the person labelled something). Every block is a pure function of the
seed and the blocks before it, so the pool's first ``k`` blocks are the same however fast they
were explored, and a stored block is replayed exactly (:meth:`GuidedPool.absorb`).
"""

from __future__ import annotations

import json
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, get_args

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.learning.guided import (
    InterestModel,
    Pick,
    PreparedPool,
    choose_round,
    fit_interest,
    prepare_pool,
)
from swarmatlas.learning.guided_cover import cover_round
from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch
from swarmatlas.search.random_archive import random_samples
from swarmatlas.sessions.guided_options import Chooser

RANDOM, NOVELTY = "random", "novelty"


class GuidedPool:
    """The explored pool: ``total`` blocks of ``block`` members, reservoir and novelty in turn.

    Members are numbered in block order: member ``i`` is row ``i % block`` of block
    ``i // block``.
    """

    def __init__(
        self,
        seed: int,
        *,
        block: int,
        total: int,
        representation: str,
        n_agents: int,
        steps: int,
        model: CapabilityModel = PAPER_MODEL,
    ) -> None:
        self.block, self.total = block, total
        n_random, n_novelty = -(-total // 2), total // 2
        # a model other than the paper's is passed on; the paper's calls stay as they were
        extra: dict[str, Any] = {} if model.is_paper else {"model": model}
        self._reservoir = random_samples(seed, n_random * block, **extra)
        self._novelty: NoveltySearch | None = None
        if n_novelty:
            config = NoveltyConfig(
                population=block,
                generations=n_novelty,
                representation=representation,
                n_agents=n_agents,
                steps=steps,
                top=1,
                **extra,
            )
            self._novelty = NoveltySearch(config, seed)
        self._genomes: list[np.ndarray] = []
        self._seeds: list[np.ndarray] = []
        self._vectors: list[np.ndarray] = []
        self._joined: tuple[int, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None

    @property
    def blocks(self) -> int:
        """Blocks explored so far."""
        return len(self._vectors)

    @property
    def members(self) -> int:
        return self.blocks * self.block

    @property
    def done(self) -> bool:
        return self.blocks >= self.total

    @staticmethod
    def source(index: int) -> str:
        return RANDOM if index % 2 == 0 else NOVELTY

    def ask(self) -> tuple[np.ndarray, np.ndarray]:
        """The next block's genomes ``(block, 9)`` and seeds ``(block,)``."""
        b = self.blocks
        if b >= self.total:
            raise ValueError(f"the pool already holds all {self.total} blocks")
        if self.source(b) == RANDOM:
            sl = slice((b // 2) * self.block, (b // 2 + 1) * self.block)
            return self._reservoir[0][sl].copy(), self._reservoir[1][sl].copy()
        assert self._novelty is not None
        return self._novelty.ask()

    def tell(self, vectors: np.ndarray) -> dict[str, Any]:
        """Absorb the next block's vectors ``(block, D)``; returns its record payload
        (``source``, ``genomes``, ``seeds``, ``vectors`` and, for novelty, ``novelty``)."""
        genomes, seeds = self.ask()
        v = np.asarray(vectors, dtype=np.float64)
        payload: dict[str, Any] = {
            "source": self.source(self.blocks),
            "genomes": genomes.tolist(),
            "seeds": seeds.tolist(),
            "vectors": v.tolist(),
        }
        if payload["source"] == NOVELTY:
            assert self._novelty is not None
            report = self._novelty.tell(v)
            assert report.novelty is not None
            payload["novelty"] = report.novelty.tolist()
        self._genomes.append(genomes)
        self._seeds.append(seeds)
        self._vectors.append(v)
        return payload

    def absorb(self, payload: dict[str, Any]) -> None:
        """Replay a stored block: it must be exactly the block the pool asks for next.

        Raises:
            ValueError: the stored block is not this pool's next block.
        """
        genomes, seeds = self.ask()
        same = np.array_equal(np.asarray(payload["genomes"], dtype=np.float64), genomes)
        if not same or not np.array_equal(np.asarray(payload["seeds"], dtype=np.int64), seeds):
            raise ValueError(f"stored block {self.blocks} is not the block this pool explores")
        self.tell(np.asarray(payload["vectors"], dtype=np.float64))

    def first(self, n_blocks: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Genomes ``(N, 9)``, seeds ``(N,)`` and vectors ``(N, D)`` of the first ``n_blocks``
        blocks (N = n_blocks * block)."""
        if n_blocks > self.blocks:
            raise ValueError(f"{n_blocks} blocks asked for, {self.blocks} explored")
        joined = self._joined  # one read: a round and a guess may ask from two threads
        if joined is None or joined[0] != n_blocks:
            arrays = (
                np.concatenate(self._genomes[:n_blocks]),
                np.concatenate(self._seeds[:n_blocks]),
                np.concatenate(self._vectors[:n_blocks]),
            )
            joined = self._joined = (n_blocks, arrays)
        return joined[1]


@dataclass(frozen=True)
class RoundPlan:
    """What a round was chosen from: the picks and the interest model (None: not enough
    judged yet)."""

    picks: list[Pick]
    interest: InterestModel | None


def plan_round(
    points: np.ndarray,
    *,
    shown: Sequence[int],
    judged: Sequence[tuple[int, bool]],
    focus: int | None,
    n: int,
    seed: int,
    chooser: Chooser,
    round_index: int,
    prepared: PreparedPool | None = None,
) -> RoundPlan:
    """Choose a round among the pool's ``points (N, D)`` (already in the session's space).

    Args:
        shown: pool members shown before (seen, and never shown again).
        judged: ``(member, interesting)`` of what the person judged (saved with a real label:
            True; saved as "Random", passed over: False).
        focus: the member "more like this" asked about, or None.
        n: tiles to pick.
        seed: the session's seed (the coverage draws, the density subsample).
        chooser: see :data:`Chooser`.
        round_index: the round (its coverage draws are ``derive_rng(seed, GUIDED_COVERAGE,
            round_index)``).
        prepared: the pool's per-member quantities (``prepare_pool(points, seed=seed)``); only
            ``typical`` and a focus need them (computed here when None).
    """
    if chooser not in get_args(Chooser):
        choosers = ", ".join(get_args(Chooser))
        raise ValueError(f"chooser must be one of {choosers}, got {chooser!r}")
    p = np.asarray(points, dtype=np.float64)
    allowed = np.ones(len(p), dtype=bool)
    shown_idx = np.asarray(sorted(set(shown)), dtype=np.int64)
    allowed[shown_idx] = False
    model = None
    if judged:
        rows = np.asarray([m for m, _ in judged], dtype=np.int64)
        model = fit_interest(p[rows], np.asarray([y for _, y in judged]), seed=seed)
    interest = None if model is None else model.predict(p)
    if chooser == "coverage" and focus is None:
        rng = derive_rng(seed, Purpose.GUIDED_COVERAGE, round_index)
        picks = cover_round(p, p[shown_idx], n=n, rng=rng, weight=interest, allowed=allowed)
        return RoundPlan(picks, model)
    picks = choose_round(
        p,
        p[shown_idx],
        n=n,
        interest=interest,
        focus=None if focus is None else p[[focus]],
        allowed=allowed,
        seed=seed,
        prepared=prepared,
    )
    return RoundPlan(picks, model)


def judged_members(
    rounds: Sequence[Sequence[int]],
    saves: dict[tuple[int, int], list[str]],
    focus: dict[int, int],
    *,
    random_label: str,
) -> list[tuple[int, bool]]:
    """What the person judged in the rounds they have left, as ``(member, interesting)``.

    Args:
        rounds: each left round's pool members, tile by tile.
        saves: ``(round, tile) -> labels`` of this session's saved discoveries.
        focus: ``round -> tile`` the person asked "more like this" of when leaving it.
        random_label: the label that marks a swarm uninteresting ("Random").

    A tile saved with any label but ``random_label`` (or asked more of) is interesting; one
    saved only as ``random_label``, or passed over, is not. In round then tile order.
    """
    out = []
    for r, members in enumerate(rounds):
        for t, member in enumerate(members):
            labels = saves.get((r, t), [])
            real = [x for x in labels if x.strip().lower() != random_label.lower()]
            out.append((int(member), bool(real) or focus.get(r) == t))
    return out


class PreparedCache:
    """A session's pool densities (:func:`~swarmatlas.learning.guided.prepare_pool`) by space
    and blocks: a pure function of both, so caching them changes no round. Computed once and
    shared by the round chosen ahead and the round the person asks for (both run in threads);
    the current space and the one before it are kept."""

    def __init__(self, seed: int) -> None:
        self.seed = seed
        self._by: dict[tuple[str, int], PreparedPool] = {}
        self._lock = threading.Lock()

    def get(self, space: Any, n_blocks: int, points: np.ndarray) -> PreparedPool:
        """``points``: the pool's first ``n_blocks`` blocks in the space whose JSON (``Space.
        to_json()``) is ``space``."""
        key = (json.dumps(space, sort_keys=True), n_blocks)
        with self._lock:
            if key not in self._by:
                if len(self._by) >= 2:
                    self._by.pop(next(iter(self._by)))
                self._by[key] = prepare_pool(points, seed=self.seed)
            return self._by[key]

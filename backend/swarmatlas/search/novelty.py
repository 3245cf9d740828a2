"""Novelty search as ask/tell (spec §7 and the decisions table).

The search never simulates: ``ask()`` proposes a generation's genomes and their evaluation
seeds, something else evaluates them, and ``tell(vectors)`` absorbs the behaviour vectors,
scores novelty and breeds the next generation.

Determinism by construction: every random draw of generation g comes from
``np.random.default_rng([seed, g, purpose])`` (purposes: initial population, evaluation seeds,
breeding), so a search is a pure function of (config, seed, the vectors it was told), and
:meth:`NoveltySearch.from_archive` rebuilds it exactly from a saved archive.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from swarmatlas.genome import (
    DEFAULT_AGENTS,
    DEFAULT_STEPS,
    ETA_DOMAIN,
    MAX_AGENTS,
    MAX_STEPS,
    VELOCITY_DOMAIN,
    random_genomes,
)
from swarmatlas.representations import DEFAULT_REPRESENTATION, representation_names
from swarmatlas.search.archive import Archive, ArchiveEntry
from swarmatlas.search.knn import novelty_scores
from swarmatlas.search.operators import from_indices, next_population, to_indices

PURPOSE_INIT = 0
PURPOSE_SEEDS = 1
PURPOSE_BREED = 2
#: Evaluation seeds are drawn from [0, SEED_BOUND): safe as JSON numbers in every language.
SEED_BOUND = 2**31


class ConfigError(ValueError):
    """A search setting out of range; the message names the field and what is allowed."""


def check_seed(seed: object, name: str = "seed") -> int:
    """Return ``seed`` as an int, or raise ConfigError unless it is an integer >= 0."""
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ConfigError(f"{name} must be an integer >= 0, got {seed!r}")
    return int(seed)


def derive_rng(seed: int, *keys: int) -> np.random.Generator:
    """The generator for one purpose of one step: ``default_rng([seed, *keys])``."""
    return np.random.default_rng([seed, *keys])


def derive_seeds(seed: int, *keys: int, n: int) -> np.ndarray:
    """``(n,) int64`` evaluation seeds in [0, 2**31) derived from (seed, *keys)."""
    return derive_rng(seed, *keys).integers(0, SEED_BOUND, size=n, dtype=np.int64)


def _int_in(name: str, value: object, lo: int, hi: int | None = None) -> None:
    ok = (
        isinstance(value, int)
        and not isinstance(value, bool)
        and value >= lo
        and (hi is None or value <= hi)
    )
    if not ok:
        allowed = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ConfigError(f"{name} must be an integer {allowed}, got {value!r}")


def _prob(name: str, value: object, *, open_low: bool = False) -> None:
    ok = (
        isinstance(value, int | float)
        and not isinstance(value, bool)
        and (value > 0.0 if open_low else value >= 0.0)
        and value <= 1.0
    )
    if not ok:
        allowed = "(0, 1]" if open_low else "[0, 1]"
        raise ConfigError(f"{name} must be a probability in {allowed}, got {value!r}")


@dataclass(frozen=True)
class NoveltyConfig:
    """Settings of a novelty search; the defaults are the paper's (see spec §7, decisions)."""

    population: int = 100
    generations: int = 50
    crossover_rate: float = 0.7
    mutation_rate: float = 0.15
    k: int = 14
    tournament_size: int = 10
    tournament_p: float = 0.9
    velocity_step_bound: int = 4
    eta_step_bound: int = 2
    top: int = 3
    representation: str = DEFAULT_REPRESENTATION
    n_agents: int = DEFAULT_AGENTS
    steps: int = DEFAULT_STEPS

    def __post_init__(self) -> None:
        _int_in("population", self.population, 2)
        _int_in("generations", self.generations, 1)
        _prob("crossover_rate", self.crossover_rate)
        _prob("mutation_rate", self.mutation_rate)
        _int_in("k", self.k, 1)
        _int_in("tournament_size", self.tournament_size, 1)
        _prob("tournament_p", self.tournament_p, open_low=True)
        _int_in("velocity_step_bound", self.velocity_step_bound, 1, VELOCITY_DOMAIN.size - 1)
        _int_in("eta_step_bound", self.eta_step_bound, 1, ETA_DOMAIN.size - 1)
        _int_in("top", self.top, 1, self.population)
        if self.representation not in representation_names():
            raise ConfigError(
                f"representation must be one of {', '.join(representation_names())}, "
                f"got {self.representation!r}"
            )
        _int_in("n_agents", self.n_agents, 2, MAX_AGENTS)
        _int_in("steps", self.steps, 1, MAX_STEPS)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> NoveltyConfig:
        """Build from a dict (e.g. JSON); unknown keys are an error naming the allowed ones."""
        names = [f.name for f in dataclasses.fields(cls)]
        unknown = sorted(set(data) - set(names))
        if unknown:
            raise ConfigError(f"unknown novelty setting(s) {unknown}; allowed: {names}")
        return cls(**data)


@dataclass(frozen=True)
class GenerationReport:
    """What one finished generation produced.

    Attributes:
        generation: its index, 0-based.
        novelty: ``(P,) float64`` each member's novelty, scored against the archive including
            this generation.
        top: ``(top,) int64`` positions in this generation (0..P-1) of the most novel members,
            most novel first (ties: lower position first).
        indices: ``(P,) int64`` archive indices of the members.
        entries: the P archive entries, in member order.
    """

    generation: int
    novelty: np.ndarray
    top: np.ndarray
    indices: np.ndarray
    entries: list[ArchiveEntry] = field(repr=False)

    @property
    def top_entries(self) -> list[ArchiveEntry]:
        return [self.entries[int(i)] for i in self.top]

    def top_json(self) -> dict[str, Any]:
        """The ``top3.jsonl`` line: ``{"generation": g, "members": [archive-form objects]}``."""
        return {"generation": self.generation, "members": [e.to_json() for e in self.top_entries]}


def top_members(novelty: np.ndarray, n: int) -> np.ndarray:
    """Positions of the ``n`` highest scores, highest first, ties to the lower position."""
    return np.argsort(-np.asarray(novelty), kind="stable")[:n].astype(np.int64)


class SearchError(ValueError):
    """Misuse of a search: telling the wrong vectors, asking after the end, foreign archives."""


class NoveltySearch:
    """Ask/tell novelty search.

    Usage::

        search = NoveltySearch(NoveltyConfig(), seed=0)
        while not search.done:
            genomes, seeds = search.ask()          # (P, 9) float64, (P,) int64
            report = search.tell(evaluate(genomes, seeds))  # vectors (P, D)
    """

    def __init__(self, config: NoveltyConfig, seed: int) -> None:
        self.config = config
        self.seed = check_seed(seed)
        self.archive = Archive()
        self.reports: list[GenerationReport] = []
        self._generation = 0
        init = random_genomes(derive_rng(self.seed, 0, PURPOSE_INIT), config.population)
        self._population = to_indices(init)

    @property
    def generation(self) -> int:
        """Index of the generation ``ask()`` proposes (= number of finished generations)."""
        return self._generation

    @property
    def done(self) -> bool:
        return self._generation >= self.config.generations

    def ask(self) -> tuple[np.ndarray, np.ndarray]:
        """The current generation: genomes ``(P, 9) float64`` and seeds ``(P,) int64``.

        Calling it again before ``tell`` returns the same arrays.
        """
        if self.done:
            raise SearchError(f"the search finished all {self.config.generations} generations")
        seeds = derive_seeds(self.seed, self._generation, PURPOSE_SEEDS, n=self.config.population)
        return from_indices(self._population), seeds

    def tell(self, vectors: np.ndarray) -> GenerationReport:
        """Absorb the behaviour vectors ``(P, D)`` of the genomes ``ask()`` returned, in order."""
        genomes, seeds = self.ask()
        v = np.asarray(vectors, dtype=np.float64)
        p = self.config.population
        if v.ndim != 2 or v.shape[0] != p:
            raise SearchError(f"tell() needs vectors of shape ({p}, D), got {v.shape}")
        g = self._generation
        idx = self.archive.append(genomes=genomes, seeds=seeds, vectors=v, generation=g)
        nov = novelty_scores(self.archive.vectors, idx, self.config.k)
        self.archive.set_novelty(idx, nov)
        report = GenerationReport(
            generation=g,
            novelty=nov,
            top=top_members(nov, self.config.top),
            indices=idx,
            entries=self.archive.entries(int(idx[0]), int(idx[-1]) + 1),
        )
        self.reports.append(report)
        self._population = next_population(
            derive_rng(self.seed, g, PURPOSE_BREED),
            self._population,
            nov,
            crossover_rate=self.config.crossover_rate,
            mutation_rate=self.config.mutation_rate,
            tournament_size=self.config.tournament_size,
            tournament_p=self.config.tournament_p,
            velocity_bound=self.config.velocity_step_bound,
            eta_bound=self.config.eta_step_bound,
        )
        self._generation = g + 1
        return report

    @classmethod
    def from_archive(
        cls,
        config: NoveltyConfig,
        seed: int,
        archive: Archive,
        *,
        drop_incomplete: bool = False,
    ) -> NoveltySearch:
        """Rebuild a search from its config, seed and saved archive, exactly.

        The archive's generations are replayed through ``tell`` with their saved vectors; each
        generation's genomes and seeds must be the ones this (config, seed) asks for, so a
        foreign or edited archive is refused. The result equals the uninterrupted search after
        the same generations, byte for byte (novelty is recomputed and must match the saved one).

        Args:
            drop_incomplete: ignore a trailing generation with fewer than P entries (a crash in
                the middle of one); otherwise such an archive is an error.

        Raises:
            SearchError: the archive does not belong to this config and seed.
        """
        search = cls(config, seed)
        p = config.population
        n_full, rest = divmod(len(archive), p)
        if rest and not drop_incomplete:
            raise SearchError(
                f"the archive has {len(archive)} entries, not a whole number of generations of "
                f"{p}; pass drop_incomplete=True to ignore the last {rest}"
            )
        if n_full > config.generations:
            raise SearchError(
                f"the archive holds {n_full} generations, the config allows {config.generations}"
            )
        for g in range(n_full):
            sl = slice(g * p, (g + 1) * p)
            genomes, seeds = search.ask()
            if not (
                np.all(archive.generations[sl] == g)
                and np.array_equal(archive.genomes[sl], genomes)
                and np.array_equal(archive.seeds[sl], seeds)
            ):
                raise SearchError(
                    f"archive generation {g} does not match what this config and seed {seed} "
                    "propose: it belongs to another run"
                )
            report = search.tell(archive.vectors[sl])
            saved = archive.novelty[sl]
            if not np.isnan(saved).all() and not np.array_equal(saved, report.novelty):
                raise SearchError(f"archive generation {g}: saved novelty differs from a rescore")
        return search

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
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref, resolve_model
from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import (
    DEFAULT_AGENTS,
    DEFAULT_STEPS,
    ETA_DOMAIN,
    MAX_AGENTS,
    MAX_STEPS,
    VELOCITY_DOMAIN,
    random_genomes,
)
from swarmatlas.representations import representation_names
from swarmatlas.rng import SEED_BOUND, Purpose, derive_rng, derive_seeds
from swarmatlas.search.archive import Archive
from swarmatlas.search.base import (
    ConfigError,
    Embed,
    GenerationReport,
    SearchError,
    archive_generations,
    check_seed,
    replay,
)
from swarmatlas.search.knn import novelty_scores
from swarmatlas.search.operators import next_population
from swarmatlas.search.space import IndexSpace

__all__ = [
    "SEED_BOUND",
    "ConfigError",
    "GenerationReport",
    "NoveltyConfig",
    "NoveltySearch",
    "SearchError",
    "check_seed",
    "derive_rng",
    "derive_seeds",
    "top_members",
]


def _int_in(name: str, value: object, lo: int, hi: int | None = None) -> None:
    ok = (
        isinstance(value, int)
        and not isinstance(value, bool)
        and value >= lo
        and (hi is None or value <= hi)
    )
    if not ok:
        allowed = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ConfigError(f"{name} must be an integer {allowed}, got {value!r}", field=name)


def _prob(name: str, value: object, *, open_low: bool = False) -> None:
    ok = (
        isinstance(value, int | float)
        and not isinstance(value, bool)
        and (value > 0.0 if open_low else value >= 0.0)
        and value <= 1.0
    )
    if not ok:
        allowed = "(0, 1]" if open_low else "[0, 1]"
        raise ConfigError(f"{name} must be a probability in {allowed}, got {value!r}", field=name)


@dataclass(frozen=True)
class NoveltyConfig:
    """Settings of a novelty search; the defaults are the paper's (see spec §7, decisions).

    ``model`` is the capability model searched (a model, a preset name or a model's JSON; the
    paper's by default): genomes are its genomes, the initial population its random genomes,
    mutation steps over its ``wheel_values`` (at most ``velocity_step_bound``), its ``splits``
    (at most ``eta_step_bound``) and its ``angle_values``. For any model but the paper's,
    ``n_agents`` is the model's N: the default 24 becomes it, another value is an error.
    """

    population: int = PAPER.population
    generations: int = PAPER.generations
    crossover_rate: float = PAPER.crossover_rate
    mutation_rate: float = PAPER.mutation_rate
    k: int = PAPER.novelty_k
    tournament_size: int = PAPER.tournament_size
    tournament_p: float = PAPER.tournament_p
    velocity_step_bound: int = 4
    eta_step_bound: int = 2
    top: int = PAPER.top
    representation: str = PAPER.representation
    n_agents: int = DEFAULT_AGENTS
    steps: int = DEFAULT_STEPS
    model: CapabilityModel = PAPER_MODEL

    def __post_init__(self) -> None:
        self._set_model()
        _int_in("population", self.population, 2)
        _int_in("generations", self.generations, 1)
        _prob("crossover_rate", self.crossover_rate)
        _prob("mutation_rate", self.mutation_rate)
        _int_in("k", self.k, 1)
        _int_in("tournament_size", self.tournament_size, 1)
        _prob("tournament_p", self.tournament_p, open_low=True)
        if self.model.is_paper:
            wheel_hi, split_hi = VELOCITY_DOMAIN.size - 1, ETA_DOMAIN.size - 1
        else:  # a step is clamped to its domain's size - 1 (IndexSpace.bounds), so the
            # defaults stay valid for a model with few splits (M = 1 has one)
            wheel_hi = max(len(self.model.wheel_values) - 1, 4)
            split_hi = max(len(self.model.splits) - 1, 2)
        _int_in("velocity_step_bound", self.velocity_step_bound, 1, wheel_hi)
        _int_in("eta_step_bound", self.eta_step_bound, 1, split_hi)
        _int_in("top", self.top, 1, self.population)
        if self.representation not in representation_names():
            raise ConfigError(
                f"representation must be one of {', '.join(representation_names())}, "
                f"got {self.representation!r}"
            )
        if not self.model.is_paper:
            from swarmatlas.representations.models import check_usable

            try:
                check_usable(self.representation, self.model)
            except InvalidInputError as exc:
                raise ConfigError(str(exc), field="representation") from None
        _int_in("n_agents", self.n_agents, 2, MAX_AGENTS)
        _int_in("steps", self.steps, 1, MAX_STEPS)

    def _set_model(self) -> None:
        """Read ``model`` (a name or JSON becomes the model) and fix N to the model's."""
        try:
            model = resolve_model(self.model)
        except InvalidInputError as exc:
            raise ConfigError(str(exc), field=exc.field or "model") from None
        object.__setattr__(self, "model", model)
        if model.is_paper or self.n_agents == model.n_agents:
            return
        if self.n_agents != DEFAULT_AGENTS:
            raise ConfigError(
                f"n_agents is set by the capability model {model.name!r} (N = "
                f"{model.n_agents}); got {self.n_agents!r}: leave it out or give {model.n_agents}",
                field="n_agents",
            )
        object.__setattr__(self, "n_agents", model.n_agents)

    def to_dict(self) -> dict[str, Any]:
        """The settings as JSON; ``model`` as its reference (``model_ref``), left out for the
        paper's model so that stored configs keep their bytes."""
        out = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        model = out.pop("model")
        if not model.is_paper:
            out["model"] = model_ref(model)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> NoveltyConfig:
        """Build from a dict (e.g. JSON); unknown keys are an error naming the allowed ones.
        ``model`` may be a preset name or a model's JSON (absent: the paper's)."""
        names = [f.name for f in dataclasses.fields(cls)]
        unknown = sorted(set(data) - set(names))
        if unknown:
            raise ConfigError(f"unknown novelty setting(s) {unknown}; allowed: {names}")
        return cls(**data)

    @property
    def space(self) -> IndexSpace:
        """The index space the search breeds in (``search.space``)."""
        return IndexSpace(self.model)


def check_archive_model(archive: Archive, model: CapabilityModel) -> None:
    """Raise SearchError (field ``model``) unless ``archive`` holds genomes of ``model``."""
    if archive.model.digest() != model.digest():
        raise SearchError(
            f"the archive holds genomes of the model {archive.model.name!r}, the search is of "
            f"{model.name!r}",
            field="model",
        )


def top_members(novelty: np.ndarray, n: int) -> np.ndarray:
    """Positions of the ``n`` highest scores, highest first, ties to the lower position."""
    return np.argsort(-np.asarray(novelty), kind="stable")[:n].astype(np.int64)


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
        self._space = config.space
        rng = derive_rng(self.seed, 0, Purpose.NOVELTY_INIT)
        if config.model.is_paper:
            init = random_genomes(rng, config.population)
        else:
            self.archive = Archive(model=config.model)
            init = config.model.random_genomes(rng, config.population)
        self._population = self._space.to_indices(init)

    @property
    def generation(self) -> int:
        """Index of the generation ``ask()`` proposes (= number of finished generations)."""
        return self._generation

    @property
    def total(self) -> int:
        """Generations of the whole search (``config.generations``)."""
        return self.config.generations

    @property
    def done(self) -> bool:
        return self._generation >= self.config.generations

    def ask(self) -> tuple[np.ndarray, np.ndarray]:
        """The current generation: genomes ``(P, L) float64`` (the paper: L = 9) and seeds
        ``(P,) int64``.

        Calling it again before ``tell`` returns the same arrays.
        """
        if self.done:
            raise SearchError(f"the search finished all {self.config.generations} generations")
        g, p = self._generation, self.config.population
        seeds = derive_seeds(self.seed, g, Purpose.NOVELTY_SEEDS, n=p)
        return self._space.from_indices(self._population), seeds

    def tell(self, vectors: np.ndarray, *, embed: Embed | None = None) -> GenerationReport:
        """Absorb the behaviour vectors ``(P, D)`` of the genomes ``ask()`` returned, in order.

        ``embed`` maps archive vectors ``(n, D)`` into the space novelty is measured in (a
        learned metric); None: the vectors as they are (the paper). The archive keeps the raw
        vectors, so a later metric re-embeds all of it.
        """
        genomes, seeds = self.ask()
        v = np.asarray(vectors, dtype=np.float64)
        p = self.config.population
        if v.ndim != 2 or v.shape[0] != p:
            raise SearchError(f"tell() needs vectors of shape ({p}, D), got {v.shape}")
        g = self._generation
        idx = self.archive.append(genomes=genomes, seeds=seeds, vectors=v, generation=g)
        space = self.archive.vectors if embed is None else embed(self.archive.vectors)
        nov = novelty_scores(space, idx, self.config.k)
        self.archive.set_novelty(idx, nov)
        report = GenerationReport(
            generation=g,
            novelty=nov,
            top=top_members(nov, self.config.top),
            indices=idx,
            entries=self.archive.entries(int(idx[0]), int(idx[-1]) + 1),
        )
        self.reports.append(report)
        self._population = self._breed(g, nov)
        self._generation = g + 1
        return report

    def _breed(self, g: int, nov: np.ndarray) -> np.ndarray:
        """The next population's indices; the paper's calls unchanged, other models' with
        their domain sizes and step bounds."""
        extra: dict[str, Any] = {}
        if not self.config.model.is_paper:
            extra["sizes"] = self._space.sizes
            extra["bounds"] = self._space.bounds(
                self.config.velocity_step_bound, self.config.eta_step_bound
            )
        return next_population(
            derive_rng(self.seed, g, Purpose.NOVELTY_BREED),
            self._population,
            nov,
            crossover_rate=self.config.crossover_rate,
            mutation_rate=self.config.mutation_rate,
            tournament_size=self.config.tournament_size,
            tournament_p=self.config.tournament_p,
            velocity_bound=self.config.velocity_step_bound,
            eta_bound=self.config.eta_step_bound,
            **extra,
        )

    @classmethod
    def from_archive(
        cls,
        config: NoveltyConfig,
        seed: int,
        archive: Archive,
        *,
        drop_incomplete: bool = False,
    ) -> NoveltySearch:
        """Rebuild a search from its config, seed and saved archive, exactly (see
        :func:`~swarmatlas.search.base.replay`, whose checks and errors apply; an archive of
        another capability model is a SearchError on ``model``)."""
        check_archive_model(archive, config.model)
        search = cls(config, seed)
        replay(search, archive_generations(archive), drop_incomplete=drop_incomplete)
        return search

"""Archives: ``novelty_search`` and ``random_archive`` on top of ``search.novelty`` and
``search.random_archive``, evaluated in this process (``workers.tasks.evaluate``).

Both return a :class:`Search` whose iteration runs the search one generation (a random
archive: one block of 100) at a time and yields each finished :class:`Generation`;
:meth:`Search.run` runs what is left and gives the :class:`Archive`.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.pyapi.inputs import ModelLike, check_int, check_model, check_model_size, check_seed

if TYPE_CHECKING:
    from swarmatlas.capability.model import CapabilityModel
    from swarmatlas.pyapi.run import Runs
    from swarmatlas.search import archive as search_archive
    from swarmatlas.search.base import Search as SearchProtocol


@dataclass(frozen=True)
class Generation:
    """One finished generation of a search (a block of 100 of a random archive).

    Attributes:
        generation: its index, 0-based.
        genomes: ``(P, 9) float64`` the generation's genomes.
        seeds: ``(P,) int64`` their evaluation seeds.
        vectors: ``(P, D) float64`` behaviour vectors in the search's representation.
        novelty: ``(P,) float64`` each member's novelty (None for a random archive).
        indices: ``(P,) int64`` the members' indices in the archive.
        archive_size: members in the archive once this generation was added.
    """

    generation: int
    genomes: np.ndarray
    seeds: np.ndarray
    vectors: np.ndarray
    novelty: np.ndarray | None
    indices: np.ndarray
    archive_size: int


class Archive:
    """Every evaluated genome of a search, with its behaviour vector.

    Attributes:
        representation: the representation the vectors are in.
        steps: ticks every member was simulated for.
        agents: swarm size N of every member.
        model: the capability model of its genomes (``raw.model``).
        genomes: ``(n, 9) float64`` the members' genomes (another model: ``(n, L)``).
        seeds: ``(n,) int64`` their evaluation seeds.
        vectors: ``(n, D) float64`` their behaviour vectors.
        generations: ``(n,) int64`` the generation (block) of each member.
        novelty: ``(n,) float64`` novelty when it was added (NaN in a random archive).
        raw: the search package's :class:`swarmatlas.search.archive.Archive` (JSON lines).
    """

    def __init__(
        self, archive: search_archive.Archive, *, representation: str, steps: int, agents: int
    ) -> None:
        self.raw = archive  # the search package's own archive (JSON lines, clustering input)
        self.representation = representation
        self.steps = steps
        self.agents = agents
        self.model = archive.model
        self.genomes: np.ndarray = archive.genomes.copy()
        self.seeds: np.ndarray = archive.seeds.copy()
        self.vectors: np.ndarray = archive.vectors.copy()
        self.generations: np.ndarray = archive.generations.copy()
        self.novelty: np.ndarray = archive.novelty.copy()

    def __len__(self) -> int:
        return int(self.genomes.shape[0])

    def runs(self, indices: object) -> Runs:
        """Simulate some members again (with their own seeds and the archive's size).

        Args:
            indices: archive indices, e.g. ``clusters.medoids``.
        """
        from swarmatlas.pyapi.run import simulate_many

        idx = np.asarray(indices, dtype=np.int64).reshape(-1)
        if idx.size == 0 or idx.min() < 0 or idx.max() >= len(self):
            raise ValueError(f"indices must be archive indices in [0, {len(self)})")
        return simulate_many(
            self.genomes[idx],
            seeds=self.seeds[idx],
            steps=self.steps,
            agents=self.agents,
            model=self.model,
        )

    def save(self, path: str) -> None:
        """Write the archive as JSON lines (the format of ``swarmatlas search``'s archive.jsonl)."""
        self.raw.save(path)

    def _repr_html_(self) -> str:
        from swarmatlas.pyapi.html import behaviour_map_svg

        title = f"{len(self)} members, {self.representation}, coloured by generation"
        svg = behaviour_map_svg(self.vectors, self.generations, categorical=False, title=title)
        return f"<div>{svg}<p style='font-size:11px'>Behaviour map: {title}</p></div>"


class Search:
    """A running search: iterate it for each finished :class:`Generation`, or :meth:`run` it.

    Attributes:
        representation: the representation the vectors are in.
        steps: ticks of every evaluation.
        agents: swarm size N of every evaluation.
    """

    def __init__(
        self, search: SearchProtocol, *, representation: str, steps: int, agents: int
    ) -> None:
        self._search = search
        self.representation = representation
        self.steps = steps
        self.agents = agents

    @property
    def total(self) -> int:
        """Generations (blocks of a random archive) of the whole search."""
        return self._search.total

    @property
    def generation(self) -> int:
        """Index of the next generation (= generations finished)."""
        return self._search.generation

    @property
    def done(self) -> bool:
        """Whether every generation has run."""
        return self._search.done

    def __iter__(self) -> Iterator[Generation]:
        from swarmatlas.representations.weights import WeightFiles
        from swarmatlas.workers.tasks import evaluate

        weights = WeightFiles.from_environ()
        model = self._search.archive.model  # the paper's runs exactly as before
        while not self._search.done:
            genomes, seeds = self._search.ask()
            vectors = evaluate(
                genomes,
                seeds,
                self.representation,
                self.agents,
                self.steps,
                weights=weights,
                model=model,
            )
            report = self._search.tell(vectors)
            yield Generation(
                generation=report.generation,
                genomes=genomes,
                seeds=seeds,
                vectors=vectors,
                novelty=report.novelty,
                indices=report.indices,
                archive_size=len(self._search.archive),
            )

    @property
    def archive(self) -> Archive:
        """The archive of the generations finished so far (a copy)."""
        return Archive(
            self._search.archive.copy(),
            representation=self.representation,
            steps=self.steps,
            agents=self.agents,
        )

    def run(self) -> Archive:
        """Run every generation left; the finished :class:`Archive`."""
        for _ in self:
            pass
        return self.archive


def _representation(name: object, model: CapabilityModel | None = None) -> str:
    from swarmatlas.representations.registry import check_name

    if not isinstance(name, str):
        raise TypeError(f"representation must be a registered name, got {name!r}")
    check_name(name)
    if model is not None and not model.is_paper:
        from swarmatlas.representations.models import check_usable

        check_usable(name, model)  # InvalidInputError on representation, naming what fits
    return name


def novelty_search(
    *,
    seed: int = 0,
    population: int = PAPER.population,
    generations: int = PAPER.generations,
    representation: str = PAPER.representation,
    steps: int = PAPER.steps,
    agents: int | None = None,
    k: int = PAPER.novelty_k,
    model: ModelLike = None,
) -> Search:
    """A novelty search (the paper's settings by default), run as you iterate it.

    Args:
        seed: the search's seed (an integer >= 0): same seed, same archive.
        population: genomes per generation (>= 2; the paper: 100).
        generations: generations (>= 1; the paper: 50).
        representation: the behaviour space novelty is measured in.
        steps: ticks of every evaluation, in [1, 20000] (the paper: 1200).
        agents: swarm size N of every evaluation, in [2, 200] (the paper: 24); any model but
            the paper's fixes its own N.
        k: neighbours of the novelty score.
        model: the capability model searched: None (the paper's), a preset name, a model's
            JSON or a model; genomes, mutation and crossover are in its domain.

    Returns:
        A :class:`Search`; ``for g in search`` yields each :class:`Generation`, and
        ``search.run()`` the :class:`Archive` (``vectors (population * generations, D)``).

    Raises:
        ValueError, TypeError: a setting out of range; the message names it.
    """
    from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch

    m = check_model(model)
    n, t = check_model_size(m, agents, steps)
    config = NoveltyConfig(
        population=population,
        generations=generations,
        representation=_representation(representation),
        n_agents=n,
        steps=t,
        k=k,
        top=min(PAPER.top, population) if isinstance(population, int) else PAPER.top,
        model=m,
    )
    return Search(
        NoveltySearch(config, check_seed(seed)), representation=representation, steps=t, agents=n
    )


def random_archive(
    *,
    samples: int = PAPER.random_samples,
    seed: int = 0,
    representation: str = PAPER.representation,
    steps: int = PAPER.steps,
    agents: int | None = None,
    model: ModelLike = None,
) -> Search:
    """A random archive: ``samples`` genomes drawn uniformly from the discrete domain.

    Args:
        samples: archive size, an integer in [1, 100000] (the paper: 5000).
        seed: its seed; any prefix of an archive is the same for every ``samples``.
        representation: the behaviour space of the vectors.
        steps: ticks of every evaluation.
        agents: swarm size N of every evaluation (the paper's model: default 24).
        model: the capability model whose genomes are drawn (as :func:`novelty_search`).

    Returns:
        A :class:`Search` over blocks of 100 genomes.
    """
    from swarmatlas.search.random_archive import RandomSearch

    m = check_model(model)
    n, t = check_model_size(m, agents, steps)
    size = check_int(samples, argument="samples", lo=1, hi=100_000)
    rep = _representation(representation, m)
    search = RandomSearch(check_seed(seed), size, model=m)
    return Search(search, representation=rep, steps=t, agents=n)

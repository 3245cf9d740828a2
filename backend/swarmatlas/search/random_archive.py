"""Random archives (the paper's 5000-sample baseline) and the HIL-Rand sequence.

Genomes are drawn uniformly from the discrete domain in blocks of :data:`RANDOM_BLOCK`: block b
comes from ``default_rng([seed, b, purpose])``, so any prefix of a sequence is the same whatever
its total length (the first 150 of 5000 are the 150 of a 150-long sequence with that seed), and
a random archive can be built, persisted and resumed block by block. In a random archive the
``generation`` of an entry is its block index and ``novelty`` is null.

Under a capability model other than the paper's (``model=``), the genomes are the model's
``random_genomes`` from the same generators (the paper's draws are unchanged).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.defaults import PAPER
from swarmatlas.genome import GENOME_LENGTH, random_genomes
from swarmatlas.rng import Purpose, derive_rng, derive_seeds
from swarmatlas.search.archive import Archive
from swarmatlas.search.base import (
    Embed,
    GenerationReport,
    SearchError,
    archive_generations,
    check_seed,
    replay,
)

RANDOM_BLOCK = 100
PAPER_RANDOM_SAMPLES = PAPER.random_samples
HIL_RAND_SIZE = PAPER.hil_rand_samples


def random_sequence(
    seed: int,
    n: int,
    *,
    genome_purpose: Purpose,
    seed_purpose: Purpose,
    model: CapabilityModel = PAPER_MODEL,
) -> tuple[np.ndarray, np.ndarray]:
    """``n`` uniform discrete genomes ``(n, L)`` of ``model`` (the paper: L = 9) and
    evaluation seeds ``(n,) int64``."""
    check_seed(seed)
    if not isinstance(n, int) or n < 0:
        raise ValueError(f"the number of samples must be an integer >= 0, got {n!r}")
    n_blocks = -(-n // RANDOM_BLOCK)
    length = GENOME_LENGTH if model.is_paper else model.genome_length
    genomes = np.empty((n_blocks * RANDOM_BLOCK, length))
    seeds = np.empty(n_blocks * RANDOM_BLOCK, dtype=np.int64)
    for b in range(n_blocks):
        sl = slice(b * RANDOM_BLOCK, (b + 1) * RANDOM_BLOCK)
        rng = derive_rng(seed, b, genome_purpose)
        if model.is_paper:
            genomes[sl] = random_genomes(rng, RANDOM_BLOCK)
        else:
            genomes[sl] = model.random_genomes(rng, RANDOM_BLOCK)
        seeds[sl] = derive_seeds(seed, b, seed_purpose, n=RANDOM_BLOCK)
    return genomes[:n], seeds[:n]


def random_samples(
    seed: int, n: int, *, model: CapabilityModel = PAPER_MODEL
) -> tuple[np.ndarray, np.ndarray]:
    """The random-archive sequence: genomes ``(n, L)`` of ``model`` and seeds ``(n,)``."""
    return random_sequence(
        seed,
        n,
        genome_purpose=Purpose.RANDOM_GENOMES,
        seed_purpose=Purpose.RANDOM_SEEDS,
        model=model,
    )


def hil_rand_sequence(
    seed: int, size: int = HIL_RAND_SIZE, *, model: CapabilityModel = PAPER_MODEL
) -> tuple[np.ndarray, np.ndarray]:
    """HIL-Rand: ``size`` (150 in the paper) uniform random genomes ``(size, L)`` of ``model``
    and their seeds ``(size,)``."""
    return random_sequence(
        seed,
        size,
        genome_purpose=Purpose.HIL_RAND_GENOMES,
        seed_purpose=Purpose.HIL_RAND_SEEDS,
        model=model,
    )


class RandomSearch:
    """A random archive built block by block: a :class:`~swarmatlas.search.base.Search`.

    ``ask()`` returns the next block (at most :data:`RANDOM_BLOCK` genomes and seeds);
    ``tell(vectors)`` appends it to ``archive`` with generation = block index and reports it
    (no novelty: ``report.novelty`` is None and ``report.top`` empty). ``model``: the
    capability model whose genomes it draws (the archive is of that model).
    """

    def __init__(
        self,
        seed: int,
        samples: int = PAPER_RANDOM_SAMPLES,
        *,
        model: CapabilityModel = PAPER_MODEL,
    ) -> None:
        self.seed = check_seed(seed)
        if not isinstance(samples, int) or samples < 1:
            raise ValueError(f"samples must be an integer >= 1, got {samples!r}")
        self.samples = samples
        self.model = model
        self.archive = Archive() if model.is_paper else Archive(model=model)
        self._genomes, self._seeds = random_samples(self.seed, samples, model=model)

    @property
    def generation(self) -> int:
        """Index of the next block."""
        return -(-len(self.archive) // RANDOM_BLOCK)

    @property
    def total(self) -> int:
        """Blocks of the whole archive."""
        return -(-self.samples // RANDOM_BLOCK)

    @property
    def done(self) -> bool:
        return len(self.archive) >= self.samples

    def ask(self) -> tuple[np.ndarray, np.ndarray]:
        if self.done:
            raise SearchError(f"the random archive already holds all {self.samples} samples")
        sl = slice(len(self.archive), min(len(self.archive) + RANDOM_BLOCK, self.samples))
        return self._genomes[sl].copy(), self._seeds[sl].copy()

    def tell(self, vectors: np.ndarray, *, embed: Embed | None = None) -> GenerationReport:
        """Append the block's vectors ``(m, D)``; the report holds their archive indices
        (``embed`` is ignored: nothing is scored)."""
        genomes, seeds = self.ask()
        v = np.asarray(vectors, dtype=np.float64)
        if v.ndim != 2 or v.shape[0] != genomes.shape[0]:
            raise SearchError(
                f"tell() needs vectors of shape ({genomes.shape[0]}, D), got {v.shape}"
            )
        block = self.generation
        idx = self.archive.append(genomes=genomes, seeds=seeds, vectors=v, generation=block)
        return GenerationReport(
            generation=block,
            novelty=None,
            top=np.zeros(0, dtype=np.int64),
            indices=idx,
            entries=self.archive.entries(int(idx[0]), int(idx[-1]) + 1),
        )

    @classmethod
    def from_archive(
        cls,
        seed: int,
        samples: int,
        archive: Archive,
        *,
        drop_incomplete: bool = False,
        model: CapabilityModel | None = None,
    ) -> RandomSearch:
        """Resume from a saved random archive, exactly (see
        :func:`~swarmatlas.search.base.replay`, whose checks and errors apply). ``model``: the
        model expected (None: the archive's own); an archive of another is a SearchError."""
        if model is None:
            model = archive.model
        elif archive.model.digest() != model.digest():
            raise SearchError(
                f"the archive holds genomes of the model {archive.model.name!r}, not of "
                f"{model.name!r}",
                field="model",
            )
        search = cls(seed, samples, model=model)
        replay(search, archive_generations(archive), drop_incomplete=drop_incomplete)
        return search


def build_random_archive(
    seed: int,
    samples: int,
    evaluate: Callable[[np.ndarray, np.ndarray], np.ndarray],
    *,
    on_block: Callable[[RandomSearch], None] | None = None,
    model: CapabilityModel = PAPER_MODEL,
) -> Archive:
    """Evaluate ``samples`` random genomes of ``model`` block by block.

    ``evaluate(genomes (m, L), seeds (m,)) -> (m, D)`` (evaluating under ``model``);
    ``on_block`` is called after each block.
    """
    search = RandomSearch(seed, samples, model=model)
    while not search.done:
        search.tell(evaluate(*search.ask()))
        if on_block is not None:
            on_block(search)
    return search.archive

"""Random archives (the paper's 5000-sample baseline) and the HIL-Rand sequence.

Genomes are drawn uniformly from the discrete domain in blocks of :data:`RANDOM_BLOCK`: block b
comes from ``default_rng([seed, b, purpose])``, so any prefix of a sequence is the same whatever
its total length (the first 150 of 5000 are the 150 of a 150-long sequence with that seed), and
a random archive can be built, persisted and resumed block by block. In a random archive the
``generation`` of an entry is its block index and ``novelty`` is null.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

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
    seed: int, n: int, *, genome_purpose: Purpose, seed_purpose: Purpose
) -> tuple[np.ndarray, np.ndarray]:
    """``n`` uniform discrete genomes ``(n, 9)`` and evaluation seeds ``(n,) int64``."""
    check_seed(seed)
    if not isinstance(n, int) or n < 0:
        raise ValueError(f"the number of samples must be an integer >= 0, got {n!r}")
    n_blocks = -(-n // RANDOM_BLOCK)
    genomes = np.empty((n_blocks * RANDOM_BLOCK, GENOME_LENGTH))
    seeds = np.empty(n_blocks * RANDOM_BLOCK, dtype=np.int64)
    for b in range(n_blocks):
        sl = slice(b * RANDOM_BLOCK, (b + 1) * RANDOM_BLOCK)
        genomes[sl] = random_genomes(derive_rng(seed, b, genome_purpose), RANDOM_BLOCK)
        seeds[sl] = derive_seeds(seed, b, seed_purpose, n=RANDOM_BLOCK)
    return genomes[:n], seeds[:n]


def random_samples(seed: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The random-archive sequence: genomes ``(n, 9)`` and seeds ``(n,)``."""
    return random_sequence(
        seed, n, genome_purpose=Purpose.RANDOM_GENOMES, seed_purpose=Purpose.RANDOM_SEEDS
    )


def hil_rand_sequence(seed: int, size: int = HIL_RAND_SIZE) -> tuple[np.ndarray, np.ndarray]:
    """HIL-Rand: ``size`` (150 in the paper) uniform random genomes ``(size, 9)`` and seeds."""
    return random_sequence(
        seed, size, genome_purpose=Purpose.HIL_RAND_GENOMES, seed_purpose=Purpose.HIL_RAND_SEEDS
    )


class RandomSearch:
    """A random archive built block by block: a :class:`~swarmatlas.search.base.Search`.

    ``ask()`` returns the next block (at most :data:`RANDOM_BLOCK` genomes and seeds);
    ``tell(vectors)`` appends it to ``archive`` with generation = block index and reports it
    (no novelty: ``report.novelty`` is None and ``report.top`` empty).
    """

    def __init__(self, seed: int, samples: int = PAPER_RANDOM_SAMPLES) -> None:
        self.seed = check_seed(seed)
        if not isinstance(samples, int) or samples < 1:
            raise ValueError(f"samples must be an integer >= 1, got {samples!r}")
        self.samples = samples
        self.archive = Archive()
        self._genomes, self._seeds = random_samples(self.seed, samples)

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
        cls, seed: int, samples: int, archive: Archive, *, drop_incomplete: bool = False
    ) -> RandomSearch:
        """Resume from a saved random archive, exactly (see
        :func:`~swarmatlas.search.base.replay`, whose checks and errors apply)."""
        search = cls(seed, samples)
        replay(search, archive_generations(archive), drop_incomplete=drop_incomplete)
        return search


def build_random_archive(
    seed: int,
    samples: int,
    evaluate: Callable[[np.ndarray, np.ndarray], np.ndarray],
    *,
    on_block: Callable[[RandomSearch], None] | None = None,
) -> Archive:
    """Evaluate ``samples`` random genomes block by block.

    ``evaluate(genomes (m, 9), seeds (m,)) -> (m, D)``; ``on_block`` is called after each block.
    """
    search = RandomSearch(seed, samples)
    while not search.done:
        search.tell(evaluate(*search.ask()))
        if on_block is not None:
            on_block(search)
    return search.archive

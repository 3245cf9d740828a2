"""Genetic operators of novelty search (spec §7.2), as pure functions taking a Generator.

The discrete operators work in *index space*: a genome is held as ``(9,) int64`` indices into
its gene domains (``VELOCITY_DOMAIN`` for genes 0-7, the ordered ``ETA_DOMAIN`` for gene 8), so
mutation is integer arithmetic with wrap-around and nothing drifts off the grid.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from swarmatlas.genome import (
    ETA_DOMAIN,
    ETA_INDEX,
    ETA_STEP_BOUND,
    GENE_NAMES,
    GENOME_LENGTH,
    N_VELOCITY_GENES,
    VELOCITY_DOMAIN,
    VELOCITY_STEP_BOUND,
    GenomeError,
)

#: Size of each gene's domain, ``(9,) int64``.
DOMAIN_SIZES: np.ndarray = np.array(
    [VELOCITY_DOMAIN.size] * N_VELOCITY_GENES + [ETA_DOMAIN.size], dtype=np.int64
)
_TOL = 1e-4


def to_indices(genomes: np.ndarray) -> np.ndarray:
    """Domain indices of discrete genomes: ``(B, 9) float64 -> (B, 9) int64``.

    Raises:
        GenomeError: a gene is not within 1e-4 of a value of its discrete domain.
    """
    g = np.asarray(genomes, dtype=np.float64)
    if g.ndim != 2 or g.shape[1] != GENOME_LENGTH:
        raise GenomeError(f"genomes must have shape (B, {GENOME_LENGTH}), got {g.shape}")
    out = np.empty(g.shape, dtype=np.int64)
    for col in range(GENOME_LENGTH):
        domain = ETA_DOMAIN if col == ETA_INDEX else VELOCITY_DOMAIN
        diff = np.abs(g[:, col, None] - domain[None, :])
        idx = np.argmin(diff, axis=1)
        bad = diff[np.arange(g.shape[0]), idx] > _TOL
        if np.any(bad):
            row = int(np.nonzero(bad)[0][0])
            raise GenomeError(
                f"genome {row}: gene {col} ({GENE_NAMES[col]}) = {g[row, col]:g} is not in the "
                f"discrete search domain {np.round(domain, 4).tolist()}"
            )
        out[:, col] = idx
    return out


def from_indices(indices: np.ndarray) -> np.ndarray:
    """Genomes from domain indices: ``(B, 9) int64 -> (B, 9) float64``."""
    idx = np.asarray(indices, dtype=np.int64)
    out = np.empty(idx.shape, dtype=np.float64)
    out[:, :N_VELOCITY_GENES] = VELOCITY_DOMAIN[idx[:, :N_VELOCITY_GENES]]
    out[:, ETA_INDEX] = ETA_DOMAIN[idx[:, ETA_INDEX]]
    return out


def _step_bounds(velocity_bound: int, eta_bound: int) -> np.ndarray:
    return np.array([velocity_bound] * N_VELOCITY_GENES + [eta_bound], dtype=np.int64)


def mutate(
    rng: np.random.Generator,
    indices: np.ndarray,
    rate: float,
    *,
    velocity_bound: int = VELOCITY_STEP_BOUND,
    eta_bound: int = ETA_STEP_BOUND,
    sizes: np.ndarray | None = None,
    bounds: np.ndarray | None = None,
) -> np.ndarray:
    """Per-gene discrete-step mutation with wrap-around (spec §7.2 step 6).

    Each gene mutates with probability ``rate``: its index moves by an offset drawn uniformly
    from {-b, ..., b} minus {0} (b = ``velocity_bound`` for genes 0-7, ``eta_bound`` for eta)
    and wraps modulo the domain size, so -1.0 and +1.0 are neighbours. The random draws per
    genome are fixed (a uniform and an offset for each of the 9 genes) whatever the outcome.

    Args:
        rng: the generator; consumed in a fixed amount per genome.
        indices: ``(9,)`` or ``(B, 9) int64`` domain indices (another model: ``(L',)`` or
            ``(B, L')`` with its ``sizes`` and ``bounds``, both ``(L',) int64``, given).
        rate: per-gene mutation probability in [0, 1].

    Returns:
        New indices, same shape; the input is not modified.
    """
    idx = np.asarray(indices, dtype=np.int64)
    if sizes is None or bounds is None:  # the paper's domains
        sizes, bounds = DOMAIN_SIZES, _step_bounds(velocity_bound, eta_bound)
    flat = idx.reshape(-1, sizes.size)
    hit = rng.random(flat.shape) < rate
    # j uniform in {0, ..., 2b - 1} maps onto {-b, ..., -1, 1, ..., b}.
    j = rng.integers(0, 2 * bounds, size=flat.shape)
    offset = np.where(j < bounds, j - bounds, j - bounds + 1)
    out = np.where(hit, (flat + offset) % sizes, flat)
    return out.reshape(idx.shape)


def crossover(
    rng: np.random.Generator, a: np.ndarray, b: np.ndarray, rate: float
) -> tuple[np.ndarray, np.ndarray]:
    """Single-point crossover of one pair with probability ``rate`` (spec §7.2 step 5).

    The cut is uniform in {1, ..., L - 2} (the paper: {1, ..., 7}); child 1 = a[:cut] + b[cut:],
    child 2 the mirror, so the last gene (eta) always comes from the other parent when crossover
    happens. Otherwise the children are copies.

    Args:
        a, b: ``(L,)`` genomes (indices or values; the paper: L = 9).

    Returns:
        ``(child1, child2)``, new arrays.
    """
    c1, c2 = np.array(a, copy=True), np.array(b, copy=True)
    if rng.random() < rate:
        cut = int(rng.integers(1, len(a) - 1))
        c1[cut:], c2[cut:] = b[cut:], a[cut:]
    return c1, c2


def tournament(
    rng: np.random.Generator,
    scores: np.ndarray,
    n_select: int,
    *,
    size: int = 10,
    p: float = 0.9,
) -> np.ndarray:
    """Tournament selection with the intended geometric rule (spec §7.2 step 4).

    Each of ``n_select`` tournaments draws ``size`` participants with replacement and ranks them
    by (score, index), descending. A uniform roll picks rank i with probability p(1-p)^i; the
    remaining tail goes to the worst rank.

    Args:
        scores: ``(P,) float64`` fitness (novelty) of each candidate.

    Returns:
        ``(n_select,) int64`` indices into ``scores``.
    """
    s = np.asarray(scores, dtype=np.float64)
    participants = rng.integers(0, s.size, size=(n_select, size))
    rolls = rng.random(n_select)
    thresholds = 1.0 - (1.0 - p) ** np.arange(1, size)
    ranks = np.searchsorted(thresholds, rolls, side="right")
    winners = np.empty(n_select, dtype=np.int64)
    for t in range(n_select):
        part = participants[t]
        order = np.lexsort((-part, -s[part]))  # primary: score desc, then index desc
        winners[t] = part[order[ranks[t]]]
    return winners


def next_population(
    rng: np.random.Generator,
    indices: np.ndarray,
    scores: np.ndarray,
    *,
    crossover_rate: float,
    mutation_rate: float,
    tournament_size: int = 10,
    tournament_p: float = 0.9,
    velocity_bound: int = VELOCITY_STEP_BOUND,
    eta_bound: int = ETA_STEP_BOUND,
    sizes: np.ndarray | None = None,
    bounds: np.ndarray | None = None,
) -> np.ndarray:
    """One generation of breeding (spec §7.2 steps 4-8); no elitism.

    Tournaments pick 2 * ceil(P / 2) parents; consecutive pairs cross over, both children
    mutate, and two identical children are each re-mutated until each differs from itself
    (skipped when ``mutation_rate`` is 0, where it could never end). An odd P drops the last
    child.

    Args:
        indices: ``(P, 9) int64`` domain indices of the current population (another model:
            ``(P, L')``, with its ``sizes`` and ``bounds`` as :func:`mutate`).
        scores: ``(P,) float64`` novelty of each member.

    Returns:
        ``(P, 9) int64`` (``(P, L')``) indices of the next population.
    """
    idx = np.asarray(indices, dtype=np.int64)
    n = idx.shape[0]
    n_pairs = (n + 1) // 2
    parents = tournament(rng, scores, 2 * n_pairs, size=tournament_size, p=tournament_p)
    children = np.empty((2 * n_pairs, idx.shape[1]), dtype=np.int64)
    kw: dict[str, Any] = {"velocity_bound": velocity_bound, "eta_bound": eta_bound}
    if sizes is not None and bounds is not None:
        kw = {**kw, "sizes": sizes, "bounds": bounds}
    for pair in range(n_pairs):
        a, b = idx[parents[2 * pair]], idx[parents[2 * pair + 1]]
        c1, c2 = crossover(rng, a, b, crossover_rate)
        c1, c2 = mutate(rng, c1, mutation_rate, **kw), mutate(rng, c2, mutation_rate, **kw)
        if mutation_rate > 0 and np.array_equal(c1, c2):
            c1 = _mutate_until_changed(rng, c1, mutation_rate, **kw)
            c2 = _mutate_until_changed(rng, c2, mutation_rate, **kw)
        children[2 * pair], children[2 * pair + 1] = c1, c2
    return children[:n]


def _mutate_until_changed(
    rng: np.random.Generator, genome: np.ndarray, rate: float, **kw: Any
) -> np.ndarray:
    while True:
        out = mutate(rng, genome, rate, **kw)
        if not np.array_equal(out, genome):
            return out

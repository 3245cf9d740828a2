"""What the Python API accepts: genomes given as arrays, gallery names or gallery behaviours.

Every check here raises a :class:`~swarmatlas.errors.InvalidInputError` (a ``ValueError``) or a
``TypeError`` whose message names the argument and what is allowed, reusing the genome's own
validation (:func:`swarmatlas.genome.validate_genome`) for the genes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from swarmatlas.capability.model import CapabilityModel
from swarmatlas.errors import InvalidInputError
from swarmatlas.gallery import GalleryBehaviour, find_behaviour, gallery
from swarmatlas.genome import DEFAULT_AGENTS, MAX_AGENTS, MAX_STEPS, GenomeError, validate_genome
from swarmatlas.rng import SEED_BOUND

#: A genome as the API takes it: 9 numbers, a gallery behaviour's name or slug, or the behaviour.
GenomeLike = str | GalleryBehaviour | Sequence[float] | np.ndarray
#: A capability model as the API takes it: None (the paper's), a preset name, JSON, a model.
ModelLike = CapabilityModel | str | dict[str, Any] | None


def behaviours() -> tuple[GalleryBehaviour, ...]:
    """The paper's 23 appendix behaviours, in the appendix's order.

    Returns:
        23 :class:`~swarmatlas.gallery.GalleryBehaviour` values (``slug``, ``name``,
        ``description``, ``genome``: a tuple of 9 floats).
    """
    return gallery()


def behaviour(name: str) -> GalleryBehaviour:
    """One appendix behaviour by name or slug, case-insensitive (``"Snake"``, ``"snake"``).

    Raises:
        ValueError: an unknown name; the message lists every slug.
        TypeError: ``name`` is not a string.
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a gallery behaviour's name or slug, got {name!r}")
    try:
        return find_behaviour(name)
    except KeyError as exc:
        raise InvalidInputError(str(exc.args[0]), field="name") from None


def resolve_genome(
    genome: GenomeLike, *, argument: str = "genome"
) -> tuple[np.ndarray, str | None]:
    """A genome and its gallery name (None when given as numbers).

    Returns:
        ``((9,) float64 genome, name or None)``.

    Raises:
        ValueError: an unknown behaviour name or an invalid genome; the message starts with
            ``argument`` and says what is allowed.
    """
    if isinstance(genome, GalleryBehaviour):
        return genome.genome_array(), genome.name
    if isinstance(genome, str):
        try:
            found = find_behaviour(genome)
        except KeyError as exc:
            raise InvalidInputError(f"{argument}: {exc.args[0]}", field=argument) from None
        return found.genome_array(), found.name
    try:
        return validate_genome(genome), None
    except GenomeError as exc:
        raise GenomeError(
            f"{argument}: {exc} (or give a gallery behaviour's name, e.g. 'Snake')",
            field=argument,
        ) from None


def resolve_model_genome(
    genome: GenomeLike, model: CapabilityModel, *, argument: str = "genome"
) -> tuple[np.ndarray, str | None]:
    """:func:`resolve_genome` under a capability model: the paper's model as before; any other
    model takes its own numbers only (``(L,) float64``; the gallery's behaviours are genomes
    of the paper's model, so a name is an error saying so)."""
    if model.is_paper:
        return resolve_genome(genome, argument=argument)
    if isinstance(genome, str | GalleryBehaviour):
        raise InvalidInputError(
            f"{argument}: the gallery's behaviours are genomes of the paper's model; give "
            f"{model.genome_length} numbers [{', '.join(model.gene_names)}] of the model "
            f"{model.name!r}",
            field=argument,
        )
    try:
        return model.validate_genome(genome), None
    except GenomeError as exc:
        raise GenomeError(f"{argument}: {exc}", field=argument) from None


def check_model(model: object) -> CapabilityModel:
    """A capability model from None (the paper's), a preset name, a JSON dict or a model;
    InvalidInputError on ``model`` otherwise."""
    from swarmatlas.capability.resolve import resolve_model

    return resolve_model(model)


def check_model_size(model: CapabilityModel, agents: object, steps: object) -> tuple[int, int]:
    """``(agents, steps)`` under ``model``: the paper's takes any N (None: 24), every other
    model its own N (None or that N; another is an error on ``agents``)."""
    from swarmatlas.capability.resolve import run_agents

    if model.is_paper:
        return check_size(DEFAULT_AGENTS if agents is None else agents, steps)
    if agents is not None:
        check_int(agents, argument="agents", lo=2, hi=MAX_AGENTS)
    try:
        n = run_agents(model, agents)  # type: ignore[arg-type]
    except InvalidInputError as exc:
        raise InvalidInputError(str(exc).replace("n_agents", "agents", 1), field="agents") from None
    return n, check_int(steps, argument="steps", lo=1, hi=MAX_STEPS)


def is_single_genome(genomes: object) -> bool:
    """Whether ``genomes`` is one genome (a name, a behaviour, or a flat row of numbers)."""
    if isinstance(genomes, str | GalleryBehaviour):
        return True
    if isinstance(genomes, np.ndarray):
        return genomes.ndim == 1
    if isinstance(genomes, Sequence) and len(genomes) > 0:
        return all(isinstance(g, int | float | np.number) for g in genomes)
    return False


def check_seed(seed: object, *, argument: str = "seed") -> int:
    """``seed`` as an int in ``[0, 2**31)``.

    Raises:
        TypeError: not an integer (a float or a bool too).
        ValueError: out of range.
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer):
        raise TypeError(f"{argument} must be an integer in [0, {SEED_BOUND}), got {seed!r}")
    if not 0 <= int(seed) < SEED_BOUND:
        raise InvalidInputError(
            f"{argument} must be an integer in [0, {SEED_BOUND}), got {seed}", field=argument
        )
    return int(seed)


def check_seeds(seeds: object, n: int | None) -> np.ndarray:
    """``(B,) int64`` seeds from one int (broadcast to ``n``) or a sequence of ints.

    Args:
        seeds: one seed or a sequence of seeds, each an integer in ``[0, 2**31)``.
        n: how many genomes there are (None: one genome, run once per seed).

    Raises:
        TypeError, ValueError: a seed that is not an allowed integer, or a length mismatch.
    """
    if isinstance(seeds, int | np.integer) and not isinstance(seeds, bool):
        return np.full(1 if n is None else n, check_seed(seeds, argument="seeds"), dtype=np.int64)
    if isinstance(seeds, str) or not isinstance(seeds, Iterable):
        raise TypeError(f"seeds must be an integer or a sequence of integers, got {seeds!r}")
    out = np.array(
        [check_seed(s, argument=f"seeds[{i}]") for i, s in enumerate(seeds)], dtype=np.int64
    )
    if out.size == 0:
        raise InvalidInputError("seeds must hold at least one seed", field="seeds")
    if n is not None and out.size != n:
        raise InvalidInputError(f"got {n} genomes but {out.size} seeds", field="seeds")
    return out


def check_int(value: object, *, argument: str, lo: int, hi: int) -> int:
    """``value`` as an int in ``[lo, hi]``; TypeError or ValueError naming ``argument``."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise TypeError(f"{argument} must be an integer in [{lo}, {hi}], got {value!r}")
    if not lo <= int(value) <= hi:
        raise InvalidInputError(
            f"{argument} must be an integer in [{lo}, {hi}], got {value}", field=argument
        )
    return int(value)


def check_size(agents: object, steps: object) -> tuple[int, int]:
    """``(agents, steps)`` checked: ``2 <= agents <= MAX_AGENTS``, ``1 <= steps <= MAX_STEPS``."""
    return (
        check_int(agents, argument="agents", lo=2, hi=MAX_AGENTS),
        check_int(steps, argument="steps", lo=1, hi=MAX_STEPS),
    )

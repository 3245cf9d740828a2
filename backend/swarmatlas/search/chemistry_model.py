"""Swarm Chemistry's operators over any capability model's genome layout, and the sibling
models a type is added to or removed from.

The paper's model keeps :mod:`swarmatlas.search.chemistry`'s own operators (every draw as
before); these are the same operators for the layout of :mod:`swarmatlas.capability`
(``M`` blocks of ``S * 2`` wheel genes, ``M - 1`` split genes, the angle genes):

- a random genome: the wheel genes ~ U(-1, 1) scaled so the largest magnitude is 1, then onto
  the model's wheel range; a split and each angle drawn from their lists;
- a mutation: every wheel gene += N(0, 0.2 (hi - lo) / 2), redrawn until strictly inside the
  range; the split one step along ``model.splits`` and each angle one step along
  ``angle_values`` (50/50 up or down, reflected at the ends; a one-entry list stays);
- breeding: §10.4 with a type's block of ``S * 2`` wheel genes as the species block;
- adding or removing a type (Swarm Chemistry's species duplication and deletion): a new type is
  a copy of a random type, taking half of its agents; a removed type's agents go to the others;
  the counts are then the sibling model's nearest split (least total difference, first in its
  list on a tie).

A type can be added or removed only when no sensor sees one type only (those sensors name a type
index, which adding or removing types would change) and the new count is 1 to 4.
"""

from __future__ import annotations

import re

import numpy as np

from swarmatlas.capability import MAX_TYPES, PRESETS, CapabilityModel
from swarmatlas.capability.presets import multiple_splits
from swarmatlas.errors import InvalidInputError

SIGMA = 0.2
_SUFFIX = re.compile(r" \(\d types?\)$")


def wheel_range(model: CapabilityModel) -> tuple[float, float]:
    return float(model.wheel_values[0]), float(model.wheel_values[-1])


def split_index(model: CapabilityModel, counts: np.ndarray) -> int:
    """The index of the split of ``model.splits`` nearest to ``(M,)`` counts (L1; first wins)."""
    splits = np.asarray(model.splits, dtype=np.float64)
    distance = np.abs(splits - np.asarray(counts, dtype=np.float64)[None, :]).sum(axis=1)
    return int(np.argmin(distance))


def _step(rng: np.random.Generator, index: int, size: int) -> int:
    up = rng.random() < 0.5
    if size == 1:
        return 0
    index += 1 if up else -1
    if index < 0:
        return 1
    return size - 2 if index >= size else index


def random_genome(rng: np.random.Generator, model: CapabilityModel) -> np.ndarray:
    """One random ``(L,)`` genome of ``model`` (draw order: wheel genes, split, angles)."""
    lo, hi = wheel_range(model)
    w = model.n_wheel_genes
    out = np.empty(model.genome_length)
    v = rng.uniform(-1.0, 1.0, size=w)
    v = v / np.max(np.abs(v))
    out[:w] = v * hi if lo == -hi else lo + (v + 1.0) / 2.0 * (hi - lo)
    if model.n_types > 1:
        split = model.splits[int(rng.integers(0, len(model.splits)))]
        out[w : w + model.n_split_genes] = model.split_genes(split)
    start = w + model.n_split_genes
    for j in range(len(model.angle_genes)):
        out[start + j] = model.angle_values[int(rng.integers(0, len(model.angle_values)))]
    return out


def mutate_genome(
    rng: np.random.Generator, model: CapabilityModel, genome: np.ndarray
) -> np.ndarray:
    """A mutant ``(L,)`` of ``genome`` (module doc); a new array."""
    lo, hi = wheel_range(model)
    sigma = SIGMA * (hi - lo) / 2.0
    out = np.array(genome, dtype=np.float64, copy=True)
    w = model.n_wheel_genes
    for i in range(w):
        while True:
            value = out[i] + sigma * rng.standard_normal()
            if lo < value < hi:
                out[i] = value
                break
    if model.n_types > 1:
        idx = _step(rng, split_index(model, model.counts(out)), len(model.splits))
        out[w : w + model.n_split_genes] = model.split_genes(model.splits[idx])
    start = w + model.n_split_genes
    angles = np.asarray(model.angle_values)
    for j in range(len(model.angle_genes)):
        near = int(np.argmin(np.abs(angles - out[start + j])))
        out[start + j] = angles[_step(rng, near, angles.size)]
    return out


def breed_genomes(
    rng: np.random.Generator, model: CapabilityModel, a: np.ndarray, b: np.ndarray
) -> np.ndarray:
    """§10.4 breeding of two ``(L,)`` genomes with a type's wheel genes as the species block."""
    ma, mb = mutate_genome(rng, model, a), mutate_genome(rng, model, b)
    target, supplement = (ma, mb) if rng.random() < 0.5 else (mb, ma)
    target = mutate_genome(rng, model, target)
    supplement = mutate_genome(rng, model, supplement)
    size = 2 * model.n_sensor_states
    start = size * int(rng.integers(0, model.n_types))
    keep = start + int(rng.integers(0, size))
    child = target.copy()
    child[start : start + size] = supplement[start : start + size]
    child[keep] = target[keep]
    return child


def types_can_vary(model: CapabilityModel) -> str | None:
    """None when a type may be added to or removed from ``model``; else the reason why not."""
    seeing = [k for k, s in enumerate(model.sensors) if s.sees is not None]
    if seeing:
        return (
            f"sensor {seeing[0]} of {model.name!r} sees type {model.sensors[seeing[0]].sees} "
            "only, and adding or removing a type would change what it sees"
        )
    return None


def _step_of(n_agents: int, n_types: int) -> int:
    """The count step of a derived model's splits: the largest divisor of N that is at most
    N / 6 and leaves room for every type (24 agents: 4, as the presets)."""
    for d in range(max(1, n_agents // 6), 0, -1):
        if n_agents % d == 0 and d * n_types <= n_agents:
            return d
    return 1


def with_types(model: CapabilityModel, n_types: int) -> CapabilityModel:
    """The sibling of ``model`` with ``n_types`` types: the same agents, sensors, wheel
    values, world and angle genes, splits as presets.multiple_splits (a step from
    :func:`_step_of`); a preset that is exactly such a sibling (the paper's, homogeneous,
    three-types and four-types are each other's) is returned as that preset.

    Raises:
        InvalidInputError: ``field="vary_types"``: types cannot vary for this model, or
            ``n_types`` is not in 1..4 (or leaves a type without an agent).
    """
    why = types_can_vary(model)
    if why is not None:
        raise InvalidInputError(f"vary_types: {why}", field="vary_types")
    if not 1 <= n_types <= MAX_TYPES or n_types > model.n_agents:
        raise InvalidInputError(
            f"vary_types: a model has 1 to {MAX_TYPES} types (and at most one per agent), "
            f"got {n_types}",
            field="vary_types",
        )
    if n_types == model.n_types:
        return model
    for preset in PRESETS.values():
        same = (preset.n_agents, preset.sensors, preset.wheel_values, preset.world)
        if preset.n_types == n_types and same == (
            model.n_agents, model.sensors, model.wheel_values, model.world
        ) and (preset.angle_genes, preset.angle_values) == (
            model.angle_genes, model.angle_values
        ):  # fmt: skip
            return preset
    base = _SUFFIX.sub("", model.name)[:60]
    step = _step_of(model.n_agents, n_types)
    return CapabilityModel(
        name=f"{base} ({n_types} type{'s' if n_types != 1 else ''})",
        n_types=n_types,
        n_agents=model.n_agents,
        splits=multiple_splits(model.n_agents, n_types, step)
        if n_types > 1
        else ((model.n_agents,),),
        sensors=model.sensors,
        wheel_values=model.wheel_values,
        world=model.world,
        angle_genes=model.angle_genes,
        angle_values=model.angle_values,
    )


def change_types(
    rng: np.random.Generator, model: CapabilityModel, genome: np.ndarray, n_types: int
) -> tuple[CapabilityModel, np.ndarray]:
    """Add (``n_types = M + 1``) or remove (``M - 1``) one type of ``genome``; returns the
    sibling model and the genome ``(L',)`` under it (module doc)."""
    sibling = with_types(model, n_types)
    m, size = model.n_types, 2 * model.n_sensor_states
    blocks = np.asarray(genome[: model.n_wheel_genes], dtype=np.float64).reshape(m, size)
    counts = model.counts(genome).astype(np.float64)
    t = int(rng.integers(0, m))
    if n_types == m + 1:
        blocks = np.concatenate([blocks, blocks[t : t + 1]])
        half = counts[t] // 2
        counts = np.append(counts, half)
        counts[t] -= half
    elif n_types == m - 1:
        blocks = np.delete(blocks, t, axis=0)
        counts = np.delete(counts, t)
        counts = counts * (model.n_agents / counts.sum())
    else:
        raise InvalidInputError(
            f"a type change adds or removes one type: {m} -> {n_types}", field="vary_types"
        )
    parts = [blocks.reshape(-1)]
    if sibling.n_types > 1:
        parts.append(sibling.split_genes(sibling.splits[split_index(sibling, counts)]))
    parts.append(np.asarray(genome[model.n_wheel_genes + model.n_split_genes :], dtype=float))
    return sibling, sibling.validate_genome(np.concatenate(parts))

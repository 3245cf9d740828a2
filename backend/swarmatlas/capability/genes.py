"""A model's genomes: names, validation, controllers, counts, types, random draws.

Functions of a :class:`~swarmatlas.capability.model.CapabilityModel` and a genome; the model's
methods call them. The layout and the counting rule are in :mod:`swarmatlas.capability`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from swarmatlas.genome import GENE_NAMES, GenomeError

if TYPE_CHECKING:
    from swarmatlas.capability.model import CapabilityModel

_LETTERS = "ABCD"


def _paper_layout(model: CapabilityModel) -> bool:
    return model.n_types == 2 and model.n_sensors == 1 and not model.angle_genes


def gene_names(model: CapabilityModel) -> tuple[str, ...]:
    """``(L,)`` names: wheel genes ``t{t}_s{s}_left|right``, split genes ``t{t}_fraction``,
    angle genes ``sensor{k}_angle``; the paper's names for the paper's layout."""
    if _paper_layout(model):
        return GENE_NAMES
    wheel = [
        f"t{t}_s{s}_{side}"
        for t in range(model.n_types)
        for s in range(model.n_sensor_states)
        for side in ("left", "right")
    ]
    split = [f"t{t}_fraction" for t in range(model.n_split_genes)]
    angle = [f"sensor{k}_angle" for k in model.angle_genes]
    return (*wheel, *split, *angle)


def validate_genome(model: CapabilityModel, genome: Any) -> np.ndarray:
    """``(L,) float64``; raises :class:`GenomeError` naming the gene and what is allowed.

    Every gene is finite; a wheel gene lies in [min, max] of ``wheel_values``; a split gene is a
    fraction in (0, 1) and the split genes add up to less than 1 (the last type keeps a share);
    an angle gene lies in [min, max] of ``angle_values``.
    """
    length, names = model.genome_length, model.gene_names
    try:
        arr = np.asarray(genome, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise GenomeError(f"genome must be {length} numbers: {exc}") from None
    if arr.ndim != 1 or arr.shape[0] != length:
        got = arr.shape[0] if arr.ndim == 1 else f"shape {arr.shape}"
        raise GenomeError(
            f"genome must have exactly {length} genes [{', '.join(names)}], got {got}"
        )
    lo, hi = model.wheel_values[0], model.wheel_values[-1]
    for i, value in enumerate(arr):
        if not math.isfinite(value):
            raise GenomeError(f"gene {i} ({names[i]}) must be a finite number, got {value}")
        if i < model.n_wheel_genes and not lo <= value <= hi:
            raise GenomeError(
                f"gene {i} ({names[i]}) is a wheel velocity in [{lo:g}, {hi:g}], got {value:g}"
            )
    _check_split_genes(model, arr, names)
    _check_angle_genes(model, arr, names)
    return arr


def _check_split_genes(model: CapabilityModel, arr: np.ndarray, names: tuple[str, ...]) -> None:
    total = 0.0
    for t in range(model.n_split_genes):
        i = model.n_wheel_genes + t
        value = float(arr[i])
        if not 0.0 < value < 1.0:
            raise GenomeError(
                f"gene {i} ({names[i]}) is the type-{_LETTERS[t]} fraction in (0, 1), got {value:g}"
            )
        total += value
        if total >= 1.0:
            raise GenomeError(
                f"gene {i} ({names[i]}): the type fractions add up to {total:g} here; they must "
                f"add up to less than 1 (type {_LETTERS[model.n_types - 1]} takes the rest)"
            )


def _check_angle_genes(model: CapabilityModel, arr: np.ndarray, names: tuple[str, ...]) -> None:
    if not model.angle_genes:
        return
    lo, hi = model.angle_values[0], model.angle_values[-1]
    start = model.n_wheel_genes + model.n_split_genes
    for j, k in enumerate(model.angle_genes):
        i = start + j
        if not lo <= arr[i] <= hi:
            raise GenomeError(
                f"gene {i} ({names[i]}) is sensor {k}'s mounting angle in "
                f"[{lo:.6g}, {hi:.6g}] radians, got {arr[i]:g}"
            )


def validate_genomes(model: CapabilityModel, genomes: Any) -> np.ndarray:
    """``(B, L) float64``; errors name the genome's index."""
    rows = list(genomes)
    out = np.empty((len(rows), model.genome_length), dtype=np.float64)
    for b, row in enumerate(rows):
        try:
            out[b] = validate_genome(model, row)
        except GenomeError as exc:
            raise GenomeError(f"genome {b}: {exc}") from None
    return out


def controllers(model: CapabilityModel, genome: Any) -> np.ndarray:
    """``(M, S, 2) float64`` (left, right) wheel speeds per type and sensor state."""
    g = validate_genome(model, genome)
    shape = (model.n_types, model.n_sensor_states, 2)
    return np.ascontiguousarray(g[: model.n_wheel_genes].reshape(shape))


def controllers_batch(model: CapabilityModel, genomes: np.ndarray) -> np.ndarray:
    """``(B, M, S, 2) float64`` controllers of ``(B, L)`` already validated genomes."""
    g = np.asarray(genomes, dtype=np.float64).reshape(-1, model.genome_length)
    shape = (g.shape[0], model.n_types, model.n_sensor_states, 2)
    return np.ascontiguousarray(g[:, : model.n_wheel_genes].reshape(shape))


def sensor_angles_batch(model: CapabilityModel, genomes: np.ndarray) -> np.ndarray:
    """``(B, K) float64`` sensor angles of ``(B, L)`` already validated genomes."""
    g = np.asarray(genomes, dtype=np.float64).reshape(-1, model.genome_length)
    angles = np.tile(np.array([s.angle for s in model.sensors], dtype=np.float64), (g.shape[0], 1))
    start = model.n_wheel_genes + model.n_split_genes
    for j, k in enumerate(model.angle_genes):
        angles[:, k] = g[:, start + j]
    return angles


def counts_batch(model: CapabilityModel, genomes: np.ndarray) -> np.ndarray:
    """``(B, M) int64`` counts of ``(B, L)`` validated genomes.

    The rule, type by type for t = 0..M-2: n_t = round(N f_t) (half to even, as Python's
    ``round``), clamped to [1, N - (n_0 + ... + n_{t-1}) - (M - 1 - t)] so that every later type
    keeps at least one agent; the last type takes the rest. For M = 2 this is genome.agent_counts.
    """
    g = np.asarray(genomes, dtype=np.float64).reshape(-1, model.genome_length)
    n, m = model.n_agents, model.n_types
    out = np.empty((g.shape[0], m), dtype=np.int64)
    left = np.full(g.shape[0], n, dtype=np.int64)
    for t in range(m - 1):
        f = g[:, model.n_wheel_genes + t]
        high = left - (m - 1 - t)
        out[:, t] = np.clip(np.rint(n * f), 1, high).astype(np.int64)
        left -= out[:, t]
    out[:, m - 1] = left
    return out


def counts(model: CapabilityModel, genome: Any) -> np.ndarray:
    """``(M,) int64`` whole counts, each >= 1, adding up to N."""
    return counts_batch(model, validate_genome(model, genome)[None, :])[0]


def types(model: CapabilityModel, genome: Any) -> np.ndarray:
    """``(N,) int8``: n_0 zeros, then n_1 ones, ..."""
    return np.repeat(np.arange(model.n_types, dtype=np.int8), counts(model, genome))


def sensor_angles(model: CapabilityModel, genome: Any) -> np.ndarray:
    """``(K,) float64`` each sensor's mounting angle (an angle gene replaces the spec's)."""
    g = validate_genome(model, genome)
    angles = np.array([spec.angle for spec in model.sensors], dtype=np.float64)
    start = model.n_wheel_genes + model.n_split_genes
    for j, k in enumerate(model.angle_genes):
        angles[k] = g[start + j]
    return angles


def split_genes(model: CapabilityModel, split: Any) -> np.ndarray:
    """``(M - 1,) float64`` fractions n_t / N of a split of whole counts (validated)."""
    c = tuple(int(v) for v in np.asarray(split).reshape(-1))
    if len(c) != model.n_types or min(c) < 1 or sum(c) != model.n_agents:
        raise GenomeError(
            f"a split is {model.n_types} whole counts >= 1 adding up to {model.n_agents}, got {c}"
        )
    return np.array(c[:-1], dtype=np.float64) / model.n_agents


def random_genomes(model: CapabilityModel, rng: np.random.Generator, n: int) -> np.ndarray:
    """``(n, L) float64`` uniform over the domain.

    Draw order (fixed, so one seed gives one archive): the wheel genes' indices into
    ``wheel_values`` as one ``(n, M*S*2)`` draw; when M > 1, a split index per genome ``(n,)``;
    when the model has angle genes, their indices into ``angle_values`` ``(n, A)``. For the
    paper's model these are genome.random_genomes' draws, byte for byte.
    """
    wheel = np.asarray(model.wheel_values, dtype=np.float64)
    out = np.empty((n, model.genome_length), dtype=np.float64)
    w = model.n_wheel_genes
    out[:, :w] = wheel[rng.integers(0, wheel.size, size=(n, w))]
    if model.n_types > 1:
        fractions = np.asarray(model.splits, dtype=np.float64)[:, :-1] / model.n_agents
        out[:, w : w + model.n_split_genes] = fractions[rng.integers(0, len(model.splits), size=n)]
    if model.angle_genes:
        angles = np.asarray(model.angle_values, dtype=np.float64)
        picks = rng.integers(0, angles.size, size=(n, len(model.angle_genes)))
        out[:, w + model.n_split_genes :] = angles[picks]
    return out

"""The capability model: which robots a swarm is made of, as one immutable value.

A model says how many behaviour types M there are (1..4), how many agents N and how they may
split into types (whole counts), which sensors a robot carries (1 or 2: K sensors give
S = 2**K sensor states), the gene domain of a wheel speed and the world's size. A genome is only
valid together with a model: :meth:`CapabilityModel.validate_genome` names the gene that is wrong.
The genome layout is documented in :mod:`swarmatlas.capability`.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import numpy as np

from swarmatlas.capability import genes
from swarmatlas.capability.sensors import SensorSpec, check_sensor
from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import MAX_AGENTS

#: The paper's wheel-speed domain, -1.0, -0.9, ..., 1.0 (the same floats as genome.VELOCITY_DOMAIN).
PAPER_WHEEL_VALUES: tuple[float, ...] = tuple(i / 10 for i in range(-10, 11))
#: The paper's eta list 12, 8, 6, 3, 1 / 24 as whole counts (n_A, n_B), in mutation order.
PAPER_SPLITS: tuple[tuple[int, ...], ...] = ((12, 12), (8, 16), (6, 18), (3, 21), (1, 23))
#: The paper's world, 500 x 500 (spec §1).
PAPER_WORLD = 500.0
MAX_TYPES = 4
MAX_SENSORS = 2
MAX_NAME = 80
#: Letters of the types in messages (type A = type 0), the project's vocabulary.
TYPE_LETTERS = "ABCD"


@dataclass(frozen=True)
class CapabilityModel:
    """One kind of swarm. Immutable and hashable; :meth:`to_json` / :meth:`from_json` round-trip.

    Attributes:
        name: a label (the preset's name, or the user's).
        n_types: M, the number of behaviour types, 1..4.
        n_agents: N, agents in a swarm, max(2, M)..MAX_AGENTS.
        splits: the search domain of whole counts, each an M-tuple of counts >= 1 adding up to N,
            in the order mutation steps along (the paper's eta list, generalised).
        sensors: 1 or 2 :class:`SensorSpec`; sensor k is bit k of the sensor state.
        wheel_values: the gene domain of a wheel speed, strictly increasing; a wheel gene may be
            any number in [min, max] (Swarm Chemistry breeds continuous speeds), the domain is
            what random genomes and mutation draw from.
        world: the side of the square world in world units.
        angle_genes: indices of the sensors whose mounting angle is a gene (GECCO 2023's
            two-sensor model: ``(1,)``); empty for the paper.
        angle_values: the domain of an angle gene in radians (GECCO 2023: k*pi/8, k = -7..7).
    """

    name: str
    n_types: int
    n_agents: int
    splits: tuple[tuple[int, ...], ...]
    sensors: tuple[SensorSpec, ...] = (SensorSpec(),)
    wheel_values: tuple[float, ...] = PAPER_WHEEL_VALUES
    world: float = PAPER_WORLD
    angle_genes: tuple[int, ...] = ()
    angle_values: tuple[float, ...] = field(default=())

    def __post_init__(self) -> None:
        # lists from Python callers become tuples, so the value stays immutable and hashable
        for name in ("sensors", "wheel_values", "angle_genes", "angle_values"):
            value = getattr(self, name)
            if isinstance(value, list):
                object.__setattr__(self, name, tuple(value))
        if isinstance(self.splits, list | tuple):
            splits = tuple(tuple(s) if isinstance(s, list) else s for s in self.splits)
            object.__setattr__(self, "splits", splits)
        check_model(self)

    # -- layout -------------------------------------------------------------------------------
    @property
    def n_sensors(self) -> int:
        """K, the sensors a robot carries."""
        return len(self.sensors)

    @property
    def n_sensor_states(self) -> int:
        """S = 2**K; state s = sum_k bit_k << k (sensor 0 is bit 0)."""
        return 1 << len(self.sensors)

    @property
    def n_wheel_genes(self) -> int:
        """M * S * 2: a (left, right) wheel speed per type per sensor state."""
        return self.n_types * self.n_sensor_states * 2

    @property
    def n_split_genes(self) -> int:
        """M - 1 fractions (the last type takes the rest)."""
        return self.n_types - 1

    @property
    def genome_length(self) -> int:
        """L = M*S*2 + (M - 1) + len(angle_genes)."""
        return self.n_wheel_genes + self.n_split_genes + len(self.angle_genes)

    @property
    def gene_names(self) -> tuple[str, ...]:
        """One name per gene, e.g. ``t0_s1_left``, ``t0_fraction``, ``sensor1_angle``; the paper's
        own names (genome.GENE_NAMES) for the paper's layout (2 types, 1 sensor, no angle gene)."""
        return genes.gene_names(self)

    @cached_property
    def is_paper(self) -> bool:
        """True only for the paper's model: every value but the label equals :data:`PAPER_MODEL`
        (such a model simulates exactly as the paper's). Computed once per value (building the
        relabelled copy re-checks a whole model, ~50 us; every layer asks this per call)."""
        if self is PAPER_MODEL:
            return True
        return replace(self, name=PAPER_MODEL.name) == PAPER_MODEL

    # -- genomes ------------------------------------------------------------------------------
    def validate_genome(self, genome: Any) -> np.ndarray:
        """Check a genome; returns it as ``(L,) float64``. Raises :class:`GenomeError` naming the
        gene index, its name and what is allowed."""
        return genes.validate_genome(self, genome)

    def validate_genomes(self, genomes: Any) -> np.ndarray:
        """Validate many genomes; ``(B, L) float64``. Errors name the genome's index too."""
        return genes.validate_genomes(self, genomes)

    def controllers(self, genome: Any) -> np.ndarray:
        """``(M, S, 2) float64``: ``[t, s] = (left, right)`` wheel speed of type t in state s."""
        return genes.controllers(self, genome)

    def controllers_batch(self, genomes: np.ndarray) -> np.ndarray:
        """``(B, M, S, 2) float64`` of ``(B, L)`` already validated genomes (no copy checks)."""
        return genes.controllers_batch(self, genomes)

    def sensor_angles_batch(self, genomes: np.ndarray) -> np.ndarray:
        """``(B, K) float64`` :meth:`sensor_angles` of ``(B, L)`` already validated genomes."""
        return genes.sensor_angles_batch(self, genomes)

    def counts(self, genome: Any) -> np.ndarray:
        """``(M,) int64`` whole agent counts, each >= 1, adding up to N (rule: module docs)."""
        return genes.counts(self, genome)

    def counts_batch(self, genomes: np.ndarray) -> np.ndarray:
        """``(B, M) int64`` :meth:`counts` of ``(B, L)`` already validated genomes (vectorised)."""
        return genes.counts_batch(self, genomes)

    def types(self, genome: Any) -> np.ndarray:
        """``(N,) int8`` agent types: type 0 first, then 1, ... (the paper's order)."""
        return genes.types(self, genome)

    def sensor_angles(self, genome: Any) -> np.ndarray:
        """``(K,) float64`` mounting angle of each sensor: its own, or its angle gene."""
        return genes.sensor_angles(self, genome)

    def split_genes(self, counts: Any) -> np.ndarray:
        """``(M - 1,) float64`` the split genes n_t / N that give these ``(M,)`` counts."""
        return genes.split_genes(self, counts)

    def random_genomes(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``(n, L) float64`` drawn uniformly from the domain (draw order: module docs)."""
        return genes.random_genomes(self, rng, n)

    # -- serialisation ------------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        """A plain JSON-able dict (:meth:`from_json` gives back an equal model)."""
        from swarmatlas.capability import serial

        return serial.to_json(self)

    @classmethod
    def from_json(cls, data: Any) -> CapabilityModel:
        """Parse a dict strictly; :class:`InvalidInputError` with ``field`` the JSON path."""
        from swarmatlas.capability import serial

        return serial.from_json(data)

    def digest(self) -> str:
        """A short fingerprint of every value but the label (16 hex digits of SHA-256): equal
        for two models that simulate alike; what a store can record beside the JSON."""
        body = self.to_json()
        body.pop("name")
        text = json.dumps(body, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def _whole(value: object) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool)


def _fail(message: str, where: str) -> InvalidInputError:
    return InvalidInputError(f"{where} {message}", field=where)


def check_model(model: CapabilityModel) -> None:
    """Raise :class:`InvalidInputError` (``field`` = the JSON path) for any value not allowed."""
    if not isinstance(model.name, str) or not 0 < len(model.name.strip()) <= MAX_NAME:
        raise _fail(f"is a label of 1 to {MAX_NAME} characters, got {model.name!r}", "name")
    if not _whole(model.n_types) or not 1 <= model.n_types <= MAX_TYPES:
        raise _fail(f"is the number of types, 1 to {MAX_TYPES}, got {model.n_types!r}", "n_types")
    low = max(2, model.n_types)
    if not _whole(model.n_agents) or not low <= model.n_agents <= MAX_AGENTS:
        raise _fail(
            f"must be an integer in [{low}, {MAX_AGENTS}], got {model.n_agents!r}", "n_agents"
        )
    _check_splits(model)
    _check_sensors(model)
    _check_values(model.wheel_values, "wheel_values", 2)
    if (
        not isinstance(model.world, int | float)
        or isinstance(model.world, bool)
        or not math.isfinite(model.world)
        or model.world <= 0
    ):
        raise _fail(f"is the world's side in world units, > 0, got {model.world!r}", "world")
    _check_angle_genes(model)


def _check_splits(model: CapabilityModel) -> None:
    m, n = model.n_types, model.n_agents
    if not isinstance(model.splits, tuple) or not model.splits:
        raise _fail("must hold at least one split (an M-tuple of counts)", "splits")
    for i, split in enumerate(model.splits):
        where = f"splits[{i}]"
        if not isinstance(split, tuple) or len(split) != m:
            raise _fail(f"must be {m} whole counts (one per type), got {split!r}", where)
        for t, count in enumerate(split):
            if not _whole(count) or count < 1:
                raise _fail(f"is a whole count >= 1, got {count!r}", f"{where}[{t}]")
        if sum(split) != n:
            raise _fail(f"must add up to n_agents = {n}, got {split!r} = {sum(split)}", where)
        if split in model.splits[:i]:
            raise _fail(f"repeats an earlier split {split!r}; each split once", where)


def _check_sensors(model: CapabilityModel) -> None:
    if not isinstance(model.sensors, tuple) or not 1 <= len(model.sensors) <= MAX_SENSORS:
        raise _fail(f"must hold 1 or {MAX_SENSORS} sensors, got {model.sensors!r}", "sensors")
    for k, spec in enumerate(model.sensors):
        where = f"sensors[{k}]"
        if not isinstance(spec, SensorSpec):
            raise _fail(f"must be a SensorSpec, got {spec!r}", where)
        check_sensor(spec, where)
        if spec.sees is not None and spec.sees >= model.n_types:
            raise _fail(
                f"is null (every agent) or a type index in [0, {model.n_types - 1}], "
                f"got {spec.sees}",
                f"{where}.sees",
            )


def _check_values(values: object, where: str, minimum: int) -> None:
    if not isinstance(values, tuple) or len(values) < minimum:
        raise _fail(f"must hold at least {minimum} numbers, got {values!r}", where)
    for i, value in enumerate(values):
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        if not ok or not math.isfinite(value):
            raise _fail(f"must be a finite number, got {value!r}", f"{where}[{i}]")
        if i and not value > values[i - 1]:
            raise _fail(
                f"must be strictly increasing, got {value!r} after {values[i - 1]!r}",
                f"{where}[{i}]",
            )


def _check_angle_genes(model: CapabilityModel) -> None:
    if not isinstance(model.angle_genes, tuple):
        raise _fail(f"must be a list of sensor indices, got {model.angle_genes!r}", "angle_genes")
    for i, k in enumerate(model.angle_genes):
        if not _whole(k) or not 0 <= k < model.n_sensors or k in model.angle_genes[:i]:
            raise _fail(
                f"is a distinct sensor index in [0, {model.n_sensors - 1}], got {k!r}",
                f"angle_genes[{i}]",
            )
    if not model.angle_genes:
        if model.angle_values:
            raise _fail("must be empty when no sensor angle is a gene", "angle_values")
        return
    _check_values(model.angle_values, "angle_values", 1)
    for i, value in enumerate(model.angle_values):
        if not -math.pi <= value <= math.pi:
            raise _fail(
                f"is a mounting angle in [-pi, pi] radians, got {value!r}", f"angle_values[{i}]"
            )


#: The paper's model: 2 types, 24 agents, one infinite binary line-of-sight sensor, 21 speeds.
PAPER_MODEL = CapabilityModel(name="paper", n_types=2, n_agents=PAPER.n_agents, splits=PAPER_SPLITS)

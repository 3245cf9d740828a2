"""What a robustness report varies: the conditions, their limits, and the share's interval.

A request is a grid: every swarm size x noise level x wheel-gain spread x actuation delay is one
:class:`Condition`, run once per seed. The limits (:data:`LIMITS`) are what the API states in
``/api/options`` and enforces; :func:`check_request` is the one check the API, the CLI and the
Python function share (an :class:`~swarmatlas.errors.InvalidInputError` naming the field).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import MAX_AGENTS
from swarmatlas.sim.perturbed import Perturbation


@dataclass(frozen=True)
class RobustnessLimits:
    """Bounds of one request (``/api/options`` -> ``robustness``)."""

    seeds: int = 50  # how many seeds at most
    seed: tuple[int, int] = (0, 2**32 - 1)
    sizes: int = 6  # how many swarm sizes at most
    size: tuple[int, int] = (2, MAX_AGENTS)
    noise: int = 6  # how many noise levels at most
    rate: tuple[float, float] = (0.0, 1.0)
    gain_spreads: int = 6
    gain_spread: tuple[float, float] = (0.0, 0.5)
    delays: int = 6
    delay: tuple[int, int] = (0, 100)
    runs: int = 3000  # seeds x conditions
    #: the agents of every run summed (seeds x conditions x N): the cost of a run grows with N,
    #: so 3,000 runs of the paper's 24 agents are allowed but not 3,000 of 200
    agent_runs: int = 72_000


LIMITS = RobustnessLimits()


@dataclass(frozen=True)
class NoiseLevel:
    """Sensor noise: the false positive and false negative rates of every reading."""

    false_positive: float = 0.0
    false_negative: float = 0.0


@dataclass(frozen=True)
class Condition:
    """One cell of the grid: a swarm size and a perturbation."""

    n_agents: int
    false_positive: float
    false_negative: float
    gain_spread: float
    delay: int

    @property
    def perturbation(self) -> Perturbation:
        return Perturbation(self.false_positive, self.false_negative, self.gain_spread, self.delay)

    def to_json(self) -> dict[str, float | int]:
        return asdict(self)


@dataclass(frozen=True)
class RobustnessRequest:
    """The grid of a report (defaults: the default report).

    Attributes:
        seeds: placement seeds, each condition runs once per seed.
        sizes: swarm sizes N (type shares as the genome's eta says).
        noise: sensor noise levels.
        gain_spreads: half-widths s of the wheel gains, uniform in [1 - s, 1 + s].
        delays: actuation delays in ticks.
    """

    seeds: tuple[int, ...] = tuple(range(10))
    sizes: tuple[int, ...] = (12, 24, 48)
    noise: tuple[NoiseLevel, ...] = (NoiseLevel(), NoiseLevel(0.05, 0.05))
    gain_spreads: tuple[float, ...] = (0.0, 0.1)
    delays: tuple[int, ...] = (0, 2)
    conditions: tuple[Condition, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_request(self)
        grid = itertools.product(self.noise, self.gain_spreads, self.delays, self.sizes)
        cells = tuple(
            Condition(int(n), float(nl.false_positive), float(nl.false_negative), float(g), int(d))
            for nl, g, d, n in grid
        )
        object.__setattr__(self, "conditions", cells)

    @property
    def runs(self) -> int:
        return len(self.seeds) * len(self.conditions)

    def to_json(self) -> dict[str, object]:
        return {
            "seeds": list(self.seeds),
            "sizes": list(self.sizes),
            "noise": [asdict(n) for n in self.noise],
            "gain_spreads": list(self.gain_spreads),
            "delays": list(self.delays),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> RobustnessRequest:
        """The inverse of :meth:`to_json` (checked)."""
        noise = data.get("noise", [asdict(n) for n in cls.noise_default()])
        if not isinstance(noise, list) or not all(isinstance(n, dict) for n in noise):
            raise InvalidInputError(
                "noise must be a list of {false_positive, false_negative}", field="noise"
            )
        return cls(
            seeds=tuple(data.get("seeds", range(10))),
            sizes=tuple(data.get("sizes", (12, 24, 48))),
            noise=tuple(NoiseLevel(**n) for n in noise),
            gain_spreads=tuple(data.get("gain_spreads", (0.0, 0.1))),
            delays=tuple(data.get("delays", (0, 2))),
        )

    @staticmethod
    def noise_default() -> tuple[NoiseLevel, ...]:
        return (NoiseLevel(), NoiseLevel(0.05, 0.05))


def _check_list(name: str, values: Sequence[object], most: int) -> None:
    if not 1 <= len(values) <= most:
        raise InvalidInputError(f"{name} needs 1 to {most} values, got {len(values)}", field=name)
    if len(set(values)) != len(values):
        raise InvalidInputError(f"{name} lists a value twice: {list(values)}", field=name)


def _check_range(name: str, value: object, lo: float, hi: float, *, integer: bool) -> None:
    kind = int if integer else (int, float)
    ok = isinstance(value, kind) and not isinstance(value, bool)
    if not ok or not lo <= value <= hi or (not integer and not math.isfinite(value)):  # type: ignore[operator, arg-type]
        what = "an integer" if integer else "a number"
        raise InvalidInputError(f"{name} must be {what} in [{lo}, {hi}], got {value!r}", field=name)


def check_request(req: RobustnessRequest, limits: RobustnessLimits = LIMITS) -> None:
    """Raise :class:`InvalidInputError` (``field`` = the list to blame) unless every list has
    1 to its limit of distinct values in range and the grid has at most ``limits.runs`` runs."""
    _check_list("seeds", req.seeds, limits.seeds)
    for s in req.seeds:
        _check_range("seeds", s, *limits.seed, integer=True)
    _check_list("sizes", req.sizes, limits.sizes)
    for n in req.sizes:
        _check_range("sizes", n, *limits.size, integer=True)
    _check_list("noise", req.noise, limits.noise)
    for level in req.noise:
        _check_range("noise", level.false_positive, *limits.rate, integer=False)
        _check_range("noise", level.false_negative, *limits.rate, integer=False)
    _check_list("gain_spreads", req.gain_spreads, limits.gain_spreads)
    for g in req.gain_spreads:
        _check_range("gain_spreads", g, *limits.gain_spread, integer=False)
    _check_list("delays", req.delays, limits.delays)
    for d in req.delays:
        _check_range("delays", d, *limits.delay, integer=True)
    cells = len(req.sizes) * len(req.noise) * len(req.gain_spreads) * len(req.delays)
    if len(req.seeds) * cells > limits.runs:
        raise InvalidInputError(
            f"seeds: {len(req.seeds)} seeds x {cells} conditions is {len(req.seeds) * cells} "
            f"runs; at most {limits.runs} are allowed",
            field="seeds",
        )
    agents = len(req.seeds) * len(req.noise) * len(req.gain_spreads) * len(req.delays)
    agents *= sum(req.sizes)
    if agents > limits.agent_runs:
        raise InvalidInputError(
            f"sizes: the runs hold {agents} agents in all (seeds x conditions x N); at most "
            f"{limits.agent_runs} are allowed: fewer or smaller sizes, or fewer seeds",
            field="sizes",
        )


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The Wilson score interval (95 % by default) of a share ``successes / n``; (0, 1) if n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z * z / (4 * n * n)) / denom
    # the ends are exact where the share is (rounding would leave 1e-17 above 0)
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == n else min(1.0, centre + half)
    return low, high

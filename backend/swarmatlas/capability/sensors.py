"""A robot's sensor: the paper's infinite binary line of sight, or a field-of-view cone.

A sensor gives one bit per tick. ``line-of-sight`` is the paper's ray (spec §3): on when the
centre of an agent lies ahead within ``range`` and the ray passes within the body radius of it.
``fov`` is the authors' later ``BinaryFOVSensor``: on when an agent lies within ``half_angle`` of
the sensor's direction and within ``range``. Either sees every agent (``sees=None``) or the agents
of one type only (the swarmsim ``target_team``), and either can lie: a false positive turns an off
reading on, a false negative an on reading off, each drawn from the run's seed by the kernel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from swarmatlas.errors import InvalidInputError

LINE_OF_SIGHT = "line-of-sight"
FOV = "fov"
SENSOR_KINDS: tuple[str, ...] = (LINE_OF_SIGHT, FOV)


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


@dataclass(frozen=True)
class SensorSpec:
    """One binary sensor of a robot. Angles in radians, lengths in world units.

    Attributes:
        kind: ``"line-of-sight"`` (the paper's ray) or ``"fov"`` (a cone).
        angle: mounting angle relative to the heading, in [-pi, pi]; 0 looks straight ahead.
            When the model makes this sensor's angle a gene, the gene replaces it.
        half_angle: the cone's half-angle in (0, pi] for ``fov``; ``None`` for ``line-of-sight``.
        range: how far the sensor sees, > 0; ``math.inf`` (the paper's) is unlimited.
        sees: ``None`` (every agent) or a type index: the sensor sees agents of that type only.
        false_positive: the chance per tick that an off reading turns on, in [0, 1].
        false_negative: the chance per tick that an on reading turns off, in [0, 1].
    """

    kind: str = LINE_OF_SIGHT
    angle: float = 0.0
    half_angle: float | None = None
    range: float = math.inf
    sees: int | None = None
    false_positive: float = 0.0
    false_negative: float = 0.0

    def __post_init__(self) -> None:
        check_sensor(self, "sensor")

    @property
    def is_noisy(self) -> bool:
        """True when the sensor can lie (either rate above 0)."""
        return self.false_positive > 0.0 or self.false_negative > 0.0


def check_sensor(spec: SensorSpec, field: str) -> None:
    """Raise :class:`InvalidInputError` (``field`` + ``.name``) unless every value is allowed."""
    if spec.kind not in SENSOR_KINDS:
        raise InvalidInputError(
            f"{field}.kind must be one of {', '.join(SENSOR_KINDS)}, got {spec.kind!r}",
            field=f"{field}.kind",
        )
    _check_number(spec.angle, f"{field}.angle", "a mounting angle in [-pi, pi] radians")
    if not -math.pi <= spec.angle <= math.pi:
        raise InvalidInputError(
            f"{field}.angle is a mounting angle in [-pi, pi] radians, got {spec.angle!r}",
            field=f"{field}.angle",
        )
    _check_half_angle(spec, field)
    if not _is_number(spec.range) or math.isnan(spec.range) or not spec.range > 0:
        raise InvalidInputError(
            f"{field}.range is a distance > 0 in world units (inf or null: unlimited), "
            f"got {spec.range!r}",
            field=f"{field}.range",
        )
    if spec.sees is not None and (
        not isinstance(spec.sees, int) or isinstance(spec.sees, bool) or spec.sees < 0
    ):
        raise InvalidInputError(
            f"{field}.sees is null (every agent) or a type index >= 0, got {spec.sees!r}",
            field=f"{field}.sees",
        )
    for name in ("false_positive", "false_negative"):
        rate = getattr(spec, name)
        _check_number(rate, f"{field}.{name}", "a rate in [0, 1]")
        if not 0.0 <= rate <= 1.0:
            raise InvalidInputError(
                f"{field}.{name} is a rate in [0, 1], got {rate!r}", field=f"{field}.{name}"
            )


def _check_half_angle(spec: SensorSpec, field: str) -> None:
    where = f"{field}.half_angle"
    if spec.kind == LINE_OF_SIGHT:
        if spec.half_angle is not None:
            raise InvalidInputError(
                f"{where} must be null for a line-of-sight sensor (a ray has no cone), "
                f"got {spec.half_angle!r}",
                field=where,
            )
        return
    if spec.half_angle is None:
        raise InvalidInputError(f"{where} is required for a fov sensor: in (0, pi]", field=where)
    _check_number(spec.half_angle, where, "a half-angle in (0, pi] radians")
    if not 0.0 < spec.half_angle <= math.pi:
        raise InvalidInputError(
            f"{where} is a half-angle in (0, pi] radians, got {spec.half_angle!r}", field=where
        )


def _check_number(value: object, field: str, allowed: str) -> None:
    if not _is_number(value) or not math.isfinite(float(value)):  # type: ignore[arg-type]
        raise InvalidInputError(f"{field} is {allowed}, got {value!r}", field=field)

"""Request and response schemas of the robustness routes (``/api/discoveries/{id}/robustness``)
and the limits ``/api/options`` states for them (``robustness``)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field

from swarmatlas.api.fields import JsonNumber, Representation, Strict
from swarmatlas.robustness.conditions import LIMITS, NoiseLevel, RobustnessRequest

_DEFAULT = RobustnessRequest()
Rate = Annotated[float, Field(ge=LIMITS.rate[0], le=LIMITS.rate[1]), JsonNumber]


class RobustnessLimitsPublic(BaseModel):
    """What one robustness request may ask: list lengths (at most), value ranges, total runs."""

    seeds: int = LIMITS.seeds
    seed: tuple[int, int] = LIMITS.seed
    sizes: int = LIMITS.sizes
    size: tuple[int, int] = LIMITS.size
    noise: int = LIMITS.noise
    rate: tuple[float, float] = LIMITS.rate
    gain_spreads: int = LIMITS.gain_spreads
    gain_spread: tuple[float, float] = LIMITS.gain_spread
    delays: int = LIMITS.delays
    delay: tuple[int, int] = LIMITS.delay
    runs: int = Field(default=LIMITS.runs, description="seeds x conditions at most")
    default: dict[str, Any] = Field(default_factory=_DEFAULT.to_json)


class RobustnessNoiseLevel(Strict):
    false_positive: Rate = 0.0
    false_negative: Rate = 0.0


class RobustnessCreate(Strict):
    """The grid (each list 1 to its limit of distinct values; see ``/api/options``); every
    size x noise x gain spread x delay is one condition, run once per seed."""

    seeds: list[Annotated[int, JsonNumber]] = Field(
        default_factory=lambda: list(_DEFAULT.seeds), max_length=LIMITS.seeds
    )
    sizes: list[Annotated[int, JsonNumber]] = Field(
        default_factory=lambda: list(_DEFAULT.sizes), max_length=LIMITS.sizes
    )
    noise: list[RobustnessNoiseLevel] = Field(
        default_factory=lambda: [RobustnessNoiseLevel(**vars(n)) for n in _DEFAULT.noise],
        max_length=LIMITS.noise,
    )
    gain_spreads: list[Annotated[float, JsonNumber]] = Field(
        default_factory=lambda: list(_DEFAULT.gain_spreads), max_length=LIMITS.gain_spreads
    )
    delays: list[Annotated[int, JsonNumber]] = Field(
        default_factory=lambda: list(_DEFAULT.delays), max_length=LIMITS.delays
    )
    representation: Representation | None = Field(
        default=None, description="default: the discovery's session's, else the paper's"
    )

    def to_request(self) -> RobustnessRequest:
        """The checked grid (422 naming the list that breaks a limit)."""
        return RobustnessRequest(
            seeds=tuple(self.seeds),
            sizes=tuple(self.sizes),
            noise=tuple(NoiseLevel(n.false_positive, n.false_negative) for n in self.noise),
            gain_spreads=tuple(self.gain_spreads),
            delays=tuple(self.delays),
        )


class RobustnessConditionPublic(BaseModel):
    n_agents: int
    false_positive: float
    false_negative: float
    gain_spread: float
    delay: int
    runs: int
    same: int = Field(description="runs that kept the behaviour")
    share: float
    low: float = Field(description="95 % Wilson interval, lower end")
    high: float


class RobustnessJudgePublic(BaseModel):
    rule: Literal["classifier", "distance"]
    label: str
    reason: str
    labels: list[str]
    threshold: float | None


class RobustnessPublic(BaseModel):
    """A stored report (its runs' vectors are in the JSON download)."""

    id: int
    discovery_id: int
    created_at: datetime
    representation: str
    request: dict[str, Any]
    judge: RobustnessJudgePublic
    nominal_same: bool
    conditions: list[RobustnessConditionPublic]
    seconds: float

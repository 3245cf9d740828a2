"""Request and response schemas of the robustness routes (``/api/discoveries/{id}/robustness``)
and the limits ``/api/options`` states for them (``robustness``)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field
from pydantic.json_schema import JsonDict

from swarmatlas.api.fields import JsonNumber, Representation, Strict
from swarmatlas.robustness.conditions import LIMITS, NoiseLevel, RobustnessRequest

_DEFAULT = RobustnessRequest()
Rate = Annotated[float, Field(ge=LIMITS.rate[0], le=LIMITS.rate[1]), JsonNumber]
Seed = Annotated[int, Field(ge=LIMITS.seed[0], le=LIMITS.seed[1]), JsonNumber]
Size = Annotated[int, Field(ge=LIMITS.size[0], le=LIMITS.size[1]), JsonNumber]
Spread = Annotated[float, Field(ge=LIMITS.gain_spread[0], le=LIMITS.gain_spread[1]), JsonNumber]
Delay = Annotated[int, Field(ge=LIMITS.delay[0], le=LIMITS.delay[1]), JsonNumber]
#: what the schema states of every list (distinct values; the length bounds go beside it)
DISTINCT: JsonDict = {"uniqueItems": True}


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
    agent_runs: int = Field(
        default=LIMITS.agent_runs, description="seeds x conditions x N (summed) at most"
    )
    default: dict[str, Any] = Field(default_factory=_DEFAULT.to_json)


class RobustnessNoiseLevel(Strict):
    false_positive: Rate = 0.0
    false_negative: Rate = 0.0


class RobustnessCreate(Strict):
    """The grid (each list 1 to its limit of distinct values; see ``/api/options``); every
    size x noise x gain spread x delay is one condition, run once per seed."""

    seeds: list[Seed] = Field(
        default_factory=lambda: list(_DEFAULT.seeds),
        min_length=1,
        max_length=LIMITS.seeds,
        json_schema_extra=DISTINCT,
    )
    sizes: list[Size] = Field(
        default_factory=lambda: list(_DEFAULT.sizes),
        min_length=1,
        max_length=LIMITS.sizes,
        json_schema_extra=DISTINCT,
    )
    noise: list[RobustnessNoiseLevel] = Field(
        default_factory=lambda: [RobustnessNoiseLevel(**vars(n)) for n in _DEFAULT.noise],
        min_length=1,
        max_length=LIMITS.noise,
        json_schema_extra=DISTINCT,
    )
    gain_spreads: list[Spread] = Field(
        default_factory=lambda: list(_DEFAULT.gain_spreads),
        min_length=1,
        max_length=LIMITS.gain_spreads,
        json_schema_extra=DISTINCT,
    )
    delays: list[Delay] = Field(
        default_factory=lambda: list(_DEFAULT.delays),
        min_length=1,
        max_length=LIMITS.delays,
        json_schema_extra=DISTINCT,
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

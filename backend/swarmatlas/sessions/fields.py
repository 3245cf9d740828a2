"""The field types of a session's options: each constraint stated once, in the schema.

The options models (:mod:`swarmatlas.sessions.mode_options`) are built from these, and the
API's request schemas from those models (``api/fields.py`` adds the types only requests have).
Validators run after the schema's own constraints are attached (``Field(...)`` first in each
``Annotated``), so the OpenAPI schema keeps them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any, Literal, TypeAlias

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field

from swarmatlas.clustering import ALL_METHODS
from swarmatlas.config import LIMITS
from swarmatlas.representations import representation_names
from swarmatlas.sessions.options import SOURCES


def _a_number(value: Any) -> Any:
    """A JSON number: true, false and "5" are not (pydantic would take them as 1, 0 and 5)."""
    if isinstance(value, bool | str):
        raise ValueError(f"must be a number, got {value!r}")
    return value


JsonNumber = BeforeValidator(_a_number)

if TYPE_CHECKING:  # what the validators give the code; the schemas below are what they check
    Representation: TypeAlias = str
    Clustering: TypeAlias = str
    Source: TypeAlias = str
else:
    # checked against the registry when a session is made (a representation may be registered
    # after this module is imported); the schema lists the names registered when it is built
    Representation = Annotated[
        str,
        Field(
            description="a registered representation (GET /api/options)",
            json_schema_extra=lambda schema: schema.update(enum=list(representation_names())),
        ),
    ]
    Clustering = Literal[tuple(ALL_METHODS)]
    Source = Literal[tuple(SOURCES)]
# Field first, then the validator: the other way round the schema would lose the bounds
Seed = Annotated[
    int, Field(ge=LIMITS.seed[0], le=LIMITS.seed[1], description="random seed"), JsonNumber
]
Agents = Annotated[
    int, Field(ge=LIMITS.agents[0], le=LIMITS.agents[1], description="swarm size"), JsonNumber
]
Steps = Annotated[
    int, Field(ge=LIMITS.steps[0], le=LIMITS.steps[1], description="ticks per run"), JsonNumber
]
#: A JSON true or false (not 0, 1 or "yes", which pydantic would otherwise take).
Flag = Annotated[bool, Field(strict=True)]


def limited(name: str) -> Any:
    """The ``[min, max]`` bounds of ``LIMITS.<name>`` as a Field constraint."""
    lo, hi = getattr(LIMITS, name)
    return Field(ge=lo, le=hi)


class Strict(BaseModel):
    """Request bodies reject unknown fields, so a typo is an error, not a silent default."""

    model_config = ConfigDict(extra="forbid")


def _a_model(value: Any) -> Any:
    """A preset name or a model's JSON object, read as :func:`resolve_model` reads it and kept
    in its stored form (``model_ref``: the preset's name, or the model's JSON)."""
    from swarmatlas.capability.resolve import model_ref, resolve_model
    from swarmatlas.errors import InvalidInputError

    if not isinstance(value, str | dict):
        raise ValueError(f"must be a preset name or a model as a JSON object, got {value!r}")
    try:
        return model_ref(resolve_model(value))
    except InvalidInputError as exc:  # the schema error names "model" once, then the path
        raise ValueError(str(exc).removeprefix("model: ")) from None


if TYPE_CHECKING:
    ModelOption: TypeAlias = str | dict[str, Any]
else:
    ModelOption = Annotated[
        str | dict[str, Any],
        Field(
            description="the capability model: a preset name (GET /api/models) or a model as "
            'JSON; default "paper"',
            examples=["paper", "three-types"],
        ),
        BeforeValidator(_a_model),
    ]

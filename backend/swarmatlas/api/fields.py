"""The field types of request bodies: every constraint a value must meet, in its schema.

A session option's types (seed, agents, steps, representation, ...) are the session layer's
(:mod:`swarmatlas.sessions.fields`); the others are here.

A schema-valid value is accepted; the rules the schema states are exactly the ones checked
(bounds from :data:`swarmatlas.config.LIMITS`, the genome's per-gene domains, labels that are
not blank, JSON numbers that are numbers). Validators run after the schema's own constraints
are attached (``Field(...)`` first in each ``Annotated``), so the OpenAPI schema keeps them.
"""

from __future__ import annotations

from datetime import datetime
from typing import TYPE_CHECKING, Annotated, Any, TypeAlias

from pydantic import (
    AfterValidator,
    BeforeValidator,
    Field,
    PlainSerializer,
)

from swarmatlas.config import LIMITS
from swarmatlas.genome import GENE_NAMES, validate_genome
from swarmatlas.sessions.fields import (
    Agents,
    Clustering,
    Flag,
    JsonNumber,
    ModelOption,
    Representation,
    Seed,
    Source,
    Steps,
    Strict,
)

__all__ = [
    "Agents",
    "Clustering",
    "Flag",
    "JsonNumber",
    "ModelOption",
    "Representation",
    "Seed",
    "Source",
    "Steps",
    "Strict",
]

#: The largest integer an id or index may be: JSON numbers carry it exactly in every language
#: (a double's 53 bits; SQLite's own limit, 2**63 - 1, is beyond what a browser can send).
MAX_INT = 2**53 - 1
#: "Contains a character that is not ASCII whitespace" (the store strips ASCII whitespace).
NOT_BLANK = r"[^ \t\n\r\f\v]"


def _check_genome(value: Any) -> Any:
    """Our own checks first, so a bad genome's message names the gene and what is allowed
    (anything that is not a list of numbers is left to the schema's own errors)."""
    if isinstance(value, list | tuple) and all(
        isinstance(x, int | float) and not isinstance(x, bool) for x in value
    ):
        return [float(x) for x in validate_genome(list(value))]
    return value


def _a_string(value: Any) -> Any:
    """A date-time is a JSON string (pydantic would also take a number of seconds)."""
    if value is not None and not isinstance(value, str):
        raise ValueError(f"must be an ISO 8601 date-time string, got {value!r}")
    return value


def _valid_text(value: str) -> str:
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("must be valid Unicode text (no lone surrogates)") from None
    return value


Velocity = Annotated[float, Field(ge=-1.0, le=1.0), JsonNumber]
Eta = Annotated[float, Field(gt=0.0, lt=1.0), JsonNumber]
if TYPE_CHECKING:  # what the validators give the code; the schema below is what they check
    Genome: TypeAlias = list[float]
else:
    Genome = Annotated[
        tuple[Velocity, Velocity, Velocity, Velocity, Velocity, Velocity, Velocity, Velocity, Eta],
        Field(
            description=f"9 numbers [{', '.join(GENE_NAMES)}]: velocities in [-1, 1], "
            "eta in (0, 1)",
            examples=[[-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]],
        ),
        BeforeValidator(_check_genome),
        AfterValidator(list),
        PlainSerializer(list, return_type=list[float]),
    ]
#: The most genes a capability model's genome has (4 types, 2 sensors: 32 wheel genes, 3 split
#: genes, 2 angle genes), with room to spare: the model checks the exact length.
MAX_GENES = 64
#: A genome of any capability model: the model (the request's ``model``) checks it, naming the
#: gene (``capability.resolve``); the paper's 9 genes are checked exactly as before models.


def _either_genome(schema: dict[str, Any]) -> None:
    """The schema says both: the paper's 9 genes (with their domains), or any model's genes
    (the model checks their number and domains), so generated requests reach both."""
    generic = {k: schema.pop(k) for k in ("type", "items", "minItems", "maxItems") if k in schema}
    velocity = {"type": "number", "minimum": -1.0, "maximum": 1.0}
    eta = {"type": "number", "exclusiveMinimum": 0.0, "exclusiveMaximum": 1.0}
    paper = {
        "type": "array",
        "prefixItems": [velocity] * 8 + [eta],
        "items": False,
        "minItems": 9,
        "maxItems": 9,
    }
    schema["anyOf"] = [paper, generic]


ModelGenome = Annotated[
    list[Annotated[float, JsonNumber]],
    Field(
        min_length=1,
        max_length=MAX_GENES,
        description="the genome under the request's capability model (GET /api/models: "
        "gene_names); the paper's 9 genes [vA_l0, ..., eta] by default",
        examples=[[-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]],
        json_schema_extra=_either_genome,
    ),
]
Index = Annotated[int, Field(ge=0, le=MAX_INT), JsonNumber]
RowId = Annotated[int, Field(ge=1, le=MAX_INT), JsonNumber]
Label = Annotated[
    str,
    Field(min_length=1, max_length=LIMITS.label_length, pattern=NOT_BLANK),
    AfterValidator(_valid_text),
]
OptionalLabel = Annotated[
    str,
    Field(max_length=LIMITS.label_length, description='"" for none'),
    AfterValidator(_valid_text),
]
Note = Annotated[str, Field(max_length=LIMITS.note_length), AfterValidator(_valid_text)]
Name = Annotated[
    str,
    Field(min_length=1, max_length=LIMITS.name_length, pattern=NOT_BLANK),
    AfterValidator(_valid_text),
]


IsoTime = Annotated[datetime | None, BeforeValidator(_a_string)]

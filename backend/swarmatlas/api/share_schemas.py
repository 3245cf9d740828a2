"""The files people share: a taxonomy export and one discovery's file, as import requests.

Every format version up to :data:`~swarmatlas.store.exchange.EXPORT_VERSION` is read (an old
export without ``version`` is version 1); a newer version is refused before any other field is
looked at, with a message naming the version found and the ones read here (a newer file's
fields may mean something else).
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)
from pydantic_core import InitErrorDetails, PydanticCustomError

from swarmatlas.api.fields import (
    MAX_INT,
    Agents,
    Index,
    IsoTime,
    JsonNumber,
    Label,
    ModelGenome,
    Name,
    Note,
    OptionalLabel,
    Seed,
    Steps,
    Strict,
)
from swarmatlas.config import LIMITS
from swarmatlas.sessions.vocabulary import Mode
from swarmatlas.store.exchange import (
    DISCOVERY_FORMAT,
    EXPORT_FORMAT,
    EXPORT_VERSION,
    file_version,
)
from swarmatlas.store.lineage import MAX_STEPS

FormatVersion = Annotated[
    int | None,
    Field(
        default=None,
        ge=1,
        le=EXPORT_VERSION,
        description=f"the file's format version, 1 to {EXPORT_VERSION} (missing: 1)",
    ),
    JsonNumber,
]


def _text(value: str) -> str:
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("must be valid Unicode text (no lone surrogates)") from None
    return value


def _iso(value: Any) -> Any:
    if not isinstance(value, str):
        raise ValueError(f"must be an ISO 8601 date-time string, got {value!r}")
    return value


Text = Annotated[str, Field(max_length=200), AfterValidator(_text)]
Time = Annotated[datetime, BeforeValidator(_iso)]
AnyId = Annotated[int, Field(ge=-MAX_INT, le=MAX_INT), JsonNumber]


class ProvenanceIn(BaseModel):
    """A file's provenance (:class:`swarmatlas.store.lineage.Provenance`)."""

    app: Text | None = None
    app_version: Text | None = None
    host: Text | None = None
    exported_at: IsoTime = None
    taxonomy_id: AnyId | None = None
    taxonomy_name: Text | None = None


class LineageStepIn(BaseModel):
    """One earlier import a file carries (:class:`swarmatlas.store.lineage.LineageStep`)."""

    imported_at: Time
    format_version: Annotated[int, Field(ge=1, le=MAX_INT), JsonNumber]
    file: Text | None = None
    source: ProvenanceIn
    original_id: AnyId | None = None
    original_session_id: AnyId | None = None


Lineage = Annotated[list[LineageStepIn], Field(max_length=MAX_STEPS)]


class _VersionFirst(Strict):
    @model_validator(mode="before")
    @classmethod
    def _newer_format_first(cls, data: Any) -> Any:
        if isinstance(data, dict):
            try:
                file_version(data)
            except ValueError as exc:
                # reported on ``version`` alone: the other fields may mean something else there
                error = InitErrorDetails(
                    type=PydanticCustomError(
                        "format_version",
                        str(exc).removeprefix("version: ").removeprefix("version "),
                    ),
                    loc=("version",),
                    input=data.get("version"),
                )
                raise ValidationError.from_exception_data(cls.__name__, [error]) from None
        return data


class TaxonomyImportLabels(Strict):
    id: Index | None = None
    name: Name
    labels: Annotated[list[Label], Field(max_length=LIMITS.labels_per_taxonomy)]
    lineage: Lineage | None = None


class DiscoveryImport(BaseModel):
    """One discovery of an export (its id is kept in the lineage as the original id; its counts
    are not read)."""

    model_config = ConfigDict(extra="allow")

    id: Index | None = None
    label: OptionalLabel = ""
    note: Note = ""
    model: str | dict[str, Any] | None = Field(
        default=None,
        description="its capability model: a preset name or a model's JSON; absent: the paper's "
        "(the genome is checked under it)",
    )
    genome: ModelGenome
    seed: Seed
    n_agents: Agents
    steps: Steps
    mode: Mode | None = None
    session_id: Index | None = None
    generation: Index | None = None
    tile: Index | None = None
    created_at: IsoTime = None
    lineage: Lineage | None = None


class TaxonomyImport(_VersionFirst):
    """A JSON taxonomy export (``GET /api/taxonomies/{id}/export?format=json``), any version."""

    format: Literal[EXPORT_FORMAT]  # type: ignore[valid-type]
    version: FormatVersion
    provenance: ProvenanceIn | None = None
    taxonomy: TaxonomyImportLabels
    models: list[str | dict[str, Any]] | None = Field(
        default=None, description="the models its discoveries use (not read: each names its own)"
    )
    discoveries: list[DiscoveryImport]
    name: Name | None = Field(default=None, description="name for the new taxonomy")
    file: Text | None = Field(default=None, description="the file's name, kept in the lineage")


class DiscoveryFile(_VersionFirst):
    """One discovery's file (``GET /api/discoveries/{id}/export``)."""

    format: Literal[DISCOVERY_FORMAT]  # type: ignore[valid-type]
    version: FormatVersion
    provenance: ProvenanceIn | None = None
    discovery: DiscoveryImport
    file: Text | None = Field(default=None, description="the file's name, kept in the lineage")

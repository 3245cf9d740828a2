"""Request and response schemas at the API boundary (numpy never crosses it).

Naming: ``XCreate`` a request body, ``XUpdate`` a partial change, ``XPublic`` a response. The
session layer's own models (tile, generation, progress, session state, tree node, events) live
in :mod:`swarmatlas.sessions.vocabulary` and are returned as they are; a session create request
is its mode's options model (:mod:`swarmatlas.sessions.mode_options`) plus mode, seed and
taxonomy. Bounds come from :data:`swarmatlas.config.LIMITS` and defaults from
:data:`swarmatlas.defaults.PAPER`; every constraint a request must meet is in its schema, so a
schema-valid request is accepted unless something it names does not exist (404) or the state
forbids it (409).
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Discriminator, Field, Tag

from swarmatlas.api.fields import (
    MAX_INT,
    Agents,
    Genome,
    Index,
    JsonNumber,
    Label,
    ModelGenome,
    ModelOption,
    Name,
    Note,
    OptionalLabel,
    Representation,
    RowId,
    Seed,
    Steps,
    Strict,
)
from swarmatlas.api.robustness_schemas import RobustnessLimitsPublic
from swarmatlas.config import LIMITS
from swarmatlas.defaults import PAPER
from swarmatlas.sessions.guided_options import TILES
from swarmatlas.sessions.mode_options import (
    MODE_OPTIONS,
    AutomatedOptions,
    ChemistryOptions,
    GuidedOptions,
    HilNsOptions,
    HilRandOptions,
    SessionOptions,
    ShowOption,
    SuggestionOption,
)
from swarmatlas.sessions.vocabulary import Mode, ModelSummary, RenderLinks, Suggestion
from swarmatlas.store.lineage import LineageStep

__all__ = ["MAX_INT", "Genome", "ShowOption", "Strict", "SuggestionOption"]


class HealthPublic(BaseModel):
    status: Literal["ok"]
    version: str
    workers: int
    worker_restarts: int = Field(description="times a dead worker was replaced")
    sessions_running: int
    background_queued: int = Field(description="chunks of background searches waiting")


# --- taxonomies and discoveries --------------------------------------------------------------


class TaxonomyCreate(Strict):
    name: Name
    labels: Annotated[list[Label], Field(max_length=LIMITS.labels_per_taxonomy)] | None = Field(
        default=None, description="ordered labels; default the paper's 23 behaviours + Random"
    )


class TaxonomyPublic(BaseModel):
    id: int
    name: str
    labels: list[str]
    created_at: datetime
    discovery_count: int
    lineage: list[LineageStep] = Field(
        default_factory=list, description="where it was imported from, newest first; [] = made here"
    )


class LabelCreate(Strict):
    label: Label


class LabelRename(Strict):
    name: Label


class LabelMerge(Strict):
    sources: Annotated[list[Label], Field(min_length=1, max_length=LIMITS.labels_per_taxonomy)]
    into: Label


class TileDiscoveryCreate(Strict):
    """Save a session's tile: its genome, seed and run size are copied from the session."""

    session_id: RowId
    generation: Index
    tile: Index
    label: OptionalLabel = ""
    note: Note = ""


class RunDiscoveryCreate(Strict):
    """Save a run given by its genome and seed (the playground, the gallery), under its
    capability model (the genome is checked under it; ``n_agents`` left out: the model's N)."""

    model: ModelOption = "paper"
    genome: ModelGenome
    seed: Seed
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    label: OptionalLabel = ""
    note: Note = ""
    generation: Index | None = None
    tile: Index | None = None


def _discovery_kind(value: Any) -> str:
    return "tile" if isinstance(value, dict) and "session_id" in value else "run"


DiscoveryCreate = Annotated[
    Annotated[TileDiscoveryCreate, Tag("tile")] | Annotated[RunDiscoveryCreate, Tag("run")],
    Discriminator(_discovery_kind),
]


class DiscoveryUpdate(Strict):
    label: OptionalLabel | None = None
    note: Note | None = None


class DiscoveryPublic(RenderLinks):
    id: int
    taxonomy_id: int
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    label: str
    note: str
    session_id: int | None
    mode: Mode | None
    generation: int | None
    tile: int | None
    created_at: datetime
    lineage: list[LineageStep] = Field(
        default_factory=list, description="where it was imported from, newest first; [] = made here"
    )
    model: ModelSummary = Field(description="the capability model it was saved under")
    model_definition: dict[str, Any] = Field(
        description="the model's JSON (a playground opens the discovery only under it)"
    )


class TaxonomyDetail(TaxonomyPublic):
    discoveries: list[DiscoveryPublic]


# --- playground and gallery ------------------------------------------------------------------


class SimulationCreate(Strict):
    model: ModelOption = "paper"
    genome: ModelGenome
    seed: Seed = 0
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    taxonomy_id: RowId | None = Field(
        default=None, description="whose labels to suggest (default: the first taxonomy)"
    )


class SuggestionCreate(Strict):
    """A run to suggest labels for, in a representation."""

    genome: Genome
    seed: Seed = 0
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    representation: Representation = PAPER.representation
    suggestions: SuggestionOption = "prior"


class SimulationPublic(RenderLinks):
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    counts: list[int] = Field(description="[M] agents per type (the paper: n_A, n_B)")
    agnostic: list[float] = Field(description="[speed, angular momentum, radial variance, ...]")
    aware: list[float] = Field(description="[A(5), B(5), ..., all(5)]: the same as features")
    model: ModelSummary = Field(description="the capability model of the run")
    features: list[float] = Field(description="[5 (M + 1)] type 0 (5), ..., all (5)")
    feature_names: list[str] = Field(description="[5 (M + 1)] e.g. A.speed ... all.scatter")
    suggestions: list[Suggestion] = Field(
        default_factory=list, description="up to 3 labels it may deserve, most likely first"
    )


class GalleryItem(RenderLinks):
    slug: str
    name: str
    description: str
    genome: list[float]
    seed: int
    n_agents: int
    steps: int


# --- sessions --------------------------------------------------------------------------------


class SessionBase(Strict):
    """What every create request adds to its mode's options (``sessions.mode_options``)."""

    seed: Seed = 0
    taxonomy_id: RowId | None = Field(default=None, description="default: the first taxonomy")


# A mode's create request is its options (every bound and default once, in the session layer)
# plus the mode and the fields above; their names are the OpenAPI components the browser uses.
class HilNsCreate(HilNsOptions, SessionBase):
    mode: Literal[Mode.HIL_NS]


class ChemistryCreate(ChemistryOptions, SessionBase):
    mode: Literal[Mode.SWARM_CHEMISTRY]


class HilRandCreate(HilRandOptions, SessionBase):
    mode: Literal[Mode.HIL_RAND]


class AutomatedCreate(AutomatedOptions, SessionBase):
    mode: Literal[Mode.AUTOMATED]


class GuidedCreate(GuidedOptions, SessionBase):
    mode: Literal[Mode.GUIDED]


SessionCreate = Annotated[
    HilNsCreate | ChemistryCreate | HilRandCreate | AutomatedCreate | GuidedCreate,
    Field(discriminator="mode"),
]
CREATE_MODELS: dict[Mode, type[SessionBase]] = {
    Mode.HIL_NS: HilNsCreate,
    Mode.SWARM_CHEMISTRY: ChemistryCreate,
    Mode.HIL_RAND: HilRandCreate,
    Mode.AUTOMATED: AutomatedCreate,
    Mode.GUIDED: GuidedCreate,
}


def create_options(body: SessionBase) -> SessionOptions:
    """The mode's options of a create request (its fields without mode, seed and taxonomy)."""
    mode = Mode(body.mode)  # type: ignore[attr-defined]
    return MODE_OPTIONS[mode].model_validate(
        body.model_dump(exclude={"mode", "seed", "taxonomy_id"})
    )


class AdvanceRequest(Strict):
    selected: Annotated[
        list[Annotated[int, Field(ge=0, le=PAPER.chemistry_tiles - 1), JsonNumber]],
        Field(min_length=1, max_length=2, json_schema_extra={"uniqueItems": True}),
    ] = Field(description="1 or 2 distinct tile indices of the shown generation")


class MoreRequest(Strict):
    tile: Annotated[int, Field(ge=0, le=TILES[1] - 1), JsonNumber] = Field(
        description="the tile of the shown (latest) round to see more like"
    )


class GotoRequest(Strict):
    generation: Index = Field(description="node id of the tree (see /tree)")


class ArchiveEntryPublic(BaseModel):
    generation: int = Field(description="HIL-NS: the generation; automated: the archive block")
    genome: list[float]
    seed: int
    vector: list[float] = Field(description="the behaviour vector (the session's representation)")
    novelty: float | None = Field(description="as scored in its own generation; null if none")
    cluster: int | None = Field(description="automated, once clustered: the entry's cluster")
    gif_url: str | None = Field(default=None, description="only for entries shown as tiles")


class ArchivePublic(BaseModel):
    """The behaviour map's data: every evaluated genome of a HIL-NS or automated session."""

    session_id: int
    mode: Mode
    representation: str
    dim: int | None = Field(description="length of every vector; null while the archive is empty")
    total: int = Field(description="entries in the whole archive")
    sampled: bool = Field(description="true when ?max= dropped entries (the shown tiles are kept)")
    entries: list[ArchiveEntryPublic]


class RepresentationQuality(BaseModel):
    """How well a representation tells the paper's 23 behaviours apart
    (``benchmarks/bench_representations.py``: 23 genomes x 10 seeds)."""

    nn1_accuracy: float = Field(description="leave-one-out 1-nearest-neighbour accuracy")
    triplet_accuracy: float = Field(description="same behaviour nearer than another, share")
    date: str | None = None


class RepresentationOption(BaseModel):
    name: str
    available: bool = Field(description="whether sessions can use it on this server")
    reason: str | None = Field(description="why it is not available (what to install or set)")
    dim: int | None
    type_aware: bool | None
    quality: RepresentationQuality | None = Field(
        default=None, description="the benchmark's figures, when it measured this one"
    )


class LimitsPublic(BaseModel):
    """Every bound the API enforces (``config.LIMITS``): [min, max] pairs and maximum lengths."""

    population: tuple[int, int]
    generations: tuple[int, int]
    steps: tuple[int, int]
    agents: tuple[int, int]
    k: tuple[int, int]
    samples: tuple[int, int]
    novelty_k: tuple[int, int]
    seed: tuple[int, int]
    lookahead: tuple[int, int]
    page_size: tuple[int, int]
    top: tuple[int, int]
    label_length: int
    note_length: int
    name_length: int
    labels_per_taxonomy: int


class OptionsPublic(BaseModel):
    """What the start forms offer: engine names registered on this server, the limits and each
    mode's defaults (the paper's)."""

    modes: list[Mode]
    representations: list[RepresentationOption]
    default_representation: str
    clustering_methods: list[str]
    sources: list[str] = Field(description="archives an automated session can cluster")
    shows: list[str] = Field(description="what a HIL-NS generation shows (option show)")
    suggestion_modes: list[str] = Field(description="the suggestions option of every mode")
    limits: LimitsPublic
    robustness: RobustnessLimitsPublic = Field(
        default_factory=RobustnessLimitsPublic, description="limits of a robustness request"
    )
    defaults: dict[str, dict[str, Any]] = Field(
        description='mode -> the default value of each of its options; "simulation" -> the '
        "playground's run size"
    )
    models: list[str] = Field(
        default_factory=list, description="the preset capability models (GET /api/models)"
    )
    default_model: str = Field(default="paper", description="the model a request without one uses")


class EventCreate(Strict):
    """A decision made in the browser: ``shown`` (a generation appeared on screen: tile null,
    or one tile), ``selected`` / ``deselected`` (a Swarm Chemistry tile)."""

    kind: Literal["shown", "selected", "deselected"]
    generation: Index | None = None
    tile: Index | None = Field(default=None, description="null: the whole generation")
    detail: dict[str, Any] = Field(default_factory=dict)


class EventPublic(BaseModel):
    id: int
    session_id: int | None
    taxonomy_id: int | None
    kind: str
    generation: int | None
    tile: int | None
    discovery_id: int | None
    label: str | None
    since_shown_s: float | None
    detail: dict[str, Any]
    created_at: datetime

"""Request and response schemas at the API boundary (numpy never crosses it).

Naming: ``XCreate`` a request body, ``XUpdate`` a partial change, ``XPublic`` a response. The
session layer's own models (tile, generation, progress, session state, tree node, events) live
in :mod:`swarmatlas.sessions.vocabulary` and are returned as they are. Bounds come from
:data:`swarmatlas.config.LIMITS` and defaults from :data:`swarmatlas.defaults.PAPER`; every
constraint a request must meet is in its schema, so a schema-valid request is accepted unless
something it names does not exist (404) or the state forbids it (409).
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag

from swarmatlas.api.fields import (
    MAX_INT,
    Agents,
    Clustering,
    Flag,
    Genome,
    Index,
    IsoTime,
    JsonNumber,
    Label,
    Name,
    Note,
    OptionalLabel,
    Representation,
    RowId,
    Seed,
    Source,
    Steps,
    Strict,
)
from swarmatlas.config import LIMITS
from swarmatlas.defaults import PAPER
from swarmatlas.sessions.guided_options import DEFAULT_GUIDED_REPRESENTATION, GuidedOptions
from swarmatlas.sessions.vocabulary import Mode, RenderLinks, Suggestion
from swarmatlas.store.exchange import EXPORT_FORMAT, EXPORT_VERSION

__all__ = ["MAX_INT", "Genome", "Strict"]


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
    """Save a run given by its genome and seed (the playground, the gallery)."""

    genome: Genome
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


class TaxonomyDetail(TaxonomyPublic):
    discoveries: list[DiscoveryPublic]


class TaxonomyImportLabels(Strict):
    id: Index | None = None
    name: Name
    labels: Annotated[list[Label], Field(max_length=LIMITS.labels_per_taxonomy)]


class DiscoveryImport(BaseModel):
    """One discovery of an export (its id, counts and times may be there; they are not read)."""

    model_config = ConfigDict(extra="allow")

    label: OptionalLabel = ""
    note: Note = ""
    genome: Genome
    seed: Seed
    n_agents: Agents
    steps: Steps
    mode: Mode | None = None
    session_id: Index | None = None
    generation: Index | None = None
    tile: Index | None = None
    created_at: IsoTime = None


class TaxonomyImport(Strict):
    """A JSON taxonomy export (``GET /api/taxonomies/{id}/export?format=json``)."""

    format: Literal[EXPORT_FORMAT]  # type: ignore[valid-type]
    version: Literal[EXPORT_VERSION]  # type: ignore[valid-type]
    taxonomy: TaxonomyImportLabels
    discoveries: list[DiscoveryImport]
    name: Name | None = Field(default=None, description="name for the new taxonomy")


# --- playground and gallery ------------------------------------------------------------------


class SimulationCreate(Strict):
    genome: Genome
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
    counts: list[int] = Field(description="(n_A, n_B)")
    agnostic: list[float] = Field(description="[speed, angular momentum, radial variance, ...]")
    aware: list[float] = Field(description="[A(5), B(5), all(5)]")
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


def _range(name: str) -> Any:
    lo, hi = getattr(LIMITS, name)
    return Field(ge=lo, le=hi)


SuggestionOption = Literal["prior", "own", "off"]
ShowOption = Literal["most-novel", "new-to-you"]


class SessionBase(Strict):
    seed: Seed = 0
    taxonomy_id: RowId | None = Field(default=None, description="default: the first taxonomy")
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    suggestions: SuggestionOption = Field(
        default="prior",
        description='label suggestions on tiles: "prior" (the taxonomy\'s discoveries, the '
        'paper\'s gallery for labels that have none yet), "own" (the taxonomy only), "off"',
    )


class HilNsCreate(SessionBase):
    mode: Literal[Mode.HIL_NS]
    representation: Representation = PAPER.representation
    population: Annotated[int, _range("population"), JsonNumber] = PAPER.population
    generations: Annotated[int, _range("generations"), JsonNumber] = PAPER.generations
    novelty_k: Annotated[int, _range("novelty_k"), JsonNumber] | None = None
    top: Annotated[int, _range("top"), JsonNumber] = PAPER.top
    show: ShowOption = Field(
        default="most-novel",
        description='"most-novel": the paper\'s; "new-to-you": novel and far from everything '
        "shown so far",
    )
    learn_from_labels: Flag = Field(
        default=False,
        description="measure novelty in a metric learned from the taxonomy's labels (once it "
        'has 2 labels with 2 discoveries each) and hide what looks like "Random" discoveries',
    )


class ChemistryCreate(SessionBase):
    mode: Literal[Mode.SWARM_CHEMISTRY]


class HilRandCreate(SessionBase):
    mode: Literal[Mode.HIL_RAND]
    samples: Annotated[int, _range("samples"), JsonNumber] = PAPER.hil_rand_samples
    page_size: Annotated[int, _range("page_size"), JsonNumber] = PAPER.page_size


class AutomatedCreate(SessionBase):
    mode: Literal[Mode.AUTOMATED]
    source: Source = "novelty"
    representation: Representation = PAPER.representation
    clustering: Clustering = "kmedoids"
    k: Annotated[int, _range("k"), JsonNumber] = Field(
        default=PAPER.clusters, description="clusters; at most samples"
    )
    samples: Annotated[int, _range("samples"), JsonNumber] = PAPER.random_samples
    population: Annotated[int, _range("population"), JsonNumber] = PAPER.population
    novelty_k: Annotated[int, _range("novelty_k"), JsonNumber] | None = None
    learn_from_labels: Flag = Field(
        default=False,
        description="allow re-clustering the archive in a metric learned from the labels",
    )


class GuidedCreate(SessionBase, GuidedOptions):
    """Guided: the options of :class:`~swarmatlas.sessions.guided_options.GuidedOptions`."""

    mode: Literal[Mode.GUIDED]
    representation: Representation = DEFAULT_GUIDED_REPRESENTATION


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
    defaults: dict[str, dict[str, Any]] = Field(
        description='mode -> the default value of each of its options; "simulation" -> the '
        "playground's run size"
    )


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

"""Request and response schemas at the API boundary (numpy never crosses it).

Naming: ``XBase`` shared fields, ``XCreate`` a request body, ``XUpdate`` a partial change,
``XPublic`` a response. Bounds come from :data:`swarmatlas.config.LIMITS`.
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from swarmatlas.config import LIMITS
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, GENE_NAMES, validate_genome


def _check_genome(value: list[float]) -> list[float]:
    return [float(x) for x in validate_genome(value)]


Genome = Annotated[
    list[float],
    Field(
        description=f"9 numbers [{', '.join(GENE_NAMES)}]: velocities in [-1, 1], eta in (0, 1)",
        examples=[[-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]],
    ),
    AfterValidator(_check_genome),
]
Seed = Annotated[int, Field(ge=LIMITS.seed[0], le=LIMITS.seed[1], description="random seed")]
Agents = Annotated[int, Field(ge=LIMITS.agents[0], le=LIMITS.agents[1], description="swarm size")]
Steps = Annotated[int, Field(ge=LIMITS.steps[0], le=LIMITS.steps[1], description="ticks per run")]
Label = Annotated[str, Field(max_length=LIMITS.label_length)]
Note = Annotated[str, Field(max_length=LIMITS.note_length)]
Name = Annotated[str, Field(min_length=1, max_length=LIMITS.name_length)]


class Strict(BaseModel):
    """Request bodies reject unknown fields, so a typo is an error, not a silent default."""

    model_config = ConfigDict(extra="forbid")


class HealthPublic(BaseModel):
    status: Literal["ok"]
    version: str
    workers: int
    worker_restarts: int = Field(description="times a dead worker pool was replaced")
    sessions_running: int


class RenderLinks(BaseModel):
    key: str
    gif_url: str
    png_url: str


# --- taxonomies and discoveries --------------------------------------------------------------


class TaxonomyCreate(Strict):
    name: Name
    labels: list[Label] | None = Field(
        default=None, description="ordered labels; default the paper's 23 behaviours + Random"
    )


class TaxonomyPublic(BaseModel):
    id: int
    name: str
    labels: list[str]
    created_at: datetime
    discovery_count: int


class LabelCreate(Strict):
    label: Annotated[str, Field(min_length=1, max_length=LIMITS.label_length)]


class LabelRename(Strict):
    name: Annotated[str, Field(min_length=1, max_length=LIMITS.label_length)]


class LabelMerge(Strict):
    sources: Annotated[list[str], Field(min_length=1)]
    into: Annotated[str, Field(min_length=1, max_length=LIMITS.label_length)]


class DiscoveryCreate(Strict):
    """Either a genome and seed, or a session tile (session_id + generation + tile) to copy."""

    genome: Genome | None = None
    seed: Seed | None = None
    n_agents: Agents | None = None
    steps: Steps | None = None
    label: Label = ""
    note: Note = ""
    session_id: int | None = None
    generation: Annotated[int, Field(ge=0)] | None = None
    tile: Annotated[int, Field(ge=0)] | None = None


class DiscoveryUpdate(Strict):
    label: Label | None = None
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
    mode: str | None
    generation: int | None
    tile: int | None
    created_at: datetime


class TaxonomyDetail(TaxonomyPublic):
    discoveries: list[DiscoveryPublic]


class TaxonomyImport(BaseModel):
    """A JSON taxonomy export (``GET /api/taxonomies/{id}/export?format=json``)."""

    model_config = ConfigDict(extra="allow")

    format: str
    version: int
    taxonomy: dict[str, Any]
    discoveries: list[dict[str, Any]]
    name: Name | None = Field(default=None, description="name for the new taxonomy")


# --- playground and gallery ------------------------------------------------------------------


class SimulationCreate(Strict):
    genome: Genome
    seed: Seed = 0
    n_agents: Agents = DEFAULT_AGENTS
    steps: Steps = DEFAULT_STEPS


class SimulationPublic(RenderLinks):
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    counts: list[int] = Field(description="(n_A, n_B)")
    agnostic: list[float] = Field(description="[speed, angular momentum, radial variance, ...]")
    aware: list[float] = Field(description="[A(5), B(5), all(5)]")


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
    seed: Seed = 0
    taxonomy_id: int | None = Field(default=None, description="default: the first taxonomy")
    n_agents: Agents = DEFAULT_AGENTS
    steps: Steps = DEFAULT_STEPS


class HilNsCreate(SessionBase):
    mode: Literal["hil-ns"]
    representation: str = "handcrafted-aware"
    population: Annotated[int, Field(ge=LIMITS.population[0], le=LIMITS.population[1])] = 100
    generations: Annotated[int, Field(ge=LIMITS.generations[0], le=LIMITS.generations[1])] = 50
    novelty_k: Annotated[int, Field(ge=LIMITS.novelty_k[0], le=LIMITS.novelty_k[1])] | None = None
    top: Annotated[int, Field(ge=LIMITS.top[0], le=LIMITS.top[1])] = 3


class ChemistryCreate(SessionBase):
    mode: Literal["swarm-chemistry"]


class HilRandCreate(SessionBase):
    mode: Literal["hil-rand"]
    samples: Annotated[int, Field(ge=LIMITS.samples[0], le=LIMITS.samples[1])] = 150
    page_size: Annotated[int, Field(ge=LIMITS.page_size[0], le=LIMITS.page_size[1])] = 8


class AutomatedCreate(SessionBase):
    mode: Literal["automated"]
    source: Literal["novelty", "random"] = "novelty"
    representation: str = "handcrafted-aware"
    clustering: str = "kmedoids"
    k: Annotated[int, Field(ge=LIMITS.k[0], le=LIMITS.k[1])] = 20
    samples: Annotated[int, Field(ge=LIMITS.samples[0], le=LIMITS.samples[1])] = 5000
    population: Annotated[int, Field(ge=LIMITS.population[0], le=LIMITS.population[1])] = 100
    novelty_k: Annotated[int, Field(ge=LIMITS.novelty_k[0], le=LIMITS.novelty_k[1])] | None = None


SessionCreate = Annotated[
    HilNsCreate | ChemistryCreate | HilRandCreate | AutomatedCreate, Field(discriminator="mode")
]


class TilePublic(RenderLinks):
    tile: int
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    score: float | None = Field(default=None, description="novelty (HIL-NS) or cluster size")


class GenerationPublic(BaseModel):
    index: int
    tiles: list[TilePublic]


class ProgressPublic(BaseModel):
    generations_done: int
    generations_total: int | None
    simulations_done: int
    phase: str


class SessionPublic(BaseModel):
    id: int
    mode: str
    seed: int
    taxonomy_id: int
    params: dict[str, Any]
    status: str
    error: str | None
    created_at: datetime
    updated_at: datetime
    generation: int = Field(
        description="index of the generation (or page) shown to the person; Swarm Chemistry: "
        "the id of the shown node of the tree (node ids count creations: see depth)"
    )
    depth: int | None = Field(
        description="Swarm Chemistry: depth of the shown node (0 = the first generation); "
        "null in the other modes"
    )
    generation_number: int = Field(
        description="1-based number of the shown generation (or page) as a person counts it; "
        "Swarm Chemistry: depth + 1"
    )
    pending: bool = Field(description="the shown generation is still being computed")
    can_back: bool
    discovery_count: int = Field(
        description='distinct behaviours saved from this session: distinct labels except "Random"'
    )
    labels: list[str]
    progress: ProgressPublic
    current: GenerationPublic | None


class AdvanceRequest(Strict):
    selected: list[int] = Field(description="1 or 2 tile indices of the shown generation")


class GotoRequest(Strict):
    generation: Annotated[int, Field(ge=0, description="node id of the tree (see /tree)")]


class TreeNodePublic(BaseModel):
    """One generation of a Swarm Chemistry tree."""

    id: int = Field(description="node id (= the session state's generation when shown)")
    parent_id: int | None
    origin: Literal["initial", "advance", "skip"]
    selected: list[int] = Field(description="the parent's tiles it was bred from (advance)")
    depth: int = Field(description="0 for the first generation, parent's + 1")
    generation_number: int = Field(description="depth + 1, as a person counts generations")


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
    mode: str
    representation: str
    dim: int | None = Field(description="length of every vector; null while the archive is empty")
    total: int = Field(description="entries in the whole archive")
    sampled: bool = Field(description="true when ?max= dropped entries (the shown tiles are kept)")
    entries: list[ArchiveEntryPublic]


class RepresentationOption(BaseModel):
    name: str
    available: bool = Field(description="whether sessions can use it on this server")
    reason: str | None = Field(description="why it is not available (what to install or set)")
    dim: int | None
    type_aware: bool | None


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
    """What the start forms offer: engine names registered on this server and the limits."""

    modes: list[str]
    representations: list[RepresentationOption]
    default_representation: str
    clustering_methods: list[str]
    sources: list[str] = Field(description="archives an automated session can cluster")
    limits: LimitsPublic


class EventCreate(Strict):
    kind: Literal["shown", "selected", "deselected"]
    generation: int | None = None
    tile: int | None = None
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

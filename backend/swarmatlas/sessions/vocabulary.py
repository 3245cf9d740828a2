"""The session layer's vocabulary: one typed model per thing that crosses a boundary.

Defined once here; the API returns these models, the WebSocket pushes the events below, and
through the OpenAPI schema (``api/openapi.py`` adds the events) ``frontend/src/api/schema.d.ts``
carries the same types, so the browser casts nothing.

- A *stored tile* (:class:`StoredTile`) is what a session record keeps of a shown behaviour:
  genome, seed, score. A *tile* (:class:`Tile`) is what a person sees: the stored tile with the
  session's run size, its position and its render links; :mod:`swarmatlas.sessions.tiles`
  builds every one of them.
- A *generation* is the tiles shown together (a HIL-NS generation, a Swarm Chemistry node, a
  HIL-Rand page, the Automated representatives, a Guided round).
"""

from __future__ import annotations

from datetime import datetime
from enum import StrEnum
from typing import Annotated, Any, Literal, NotRequired, TypedDict

from pydantic import BaseModel, Field


class Mode(StrEnum):
    """The discovery modes."""

    HIL_NS = "hil-ns"
    SWARM_CHEMISTRY = "swarm-chemistry"
    HIL_RAND = "hil-rand"
    AUTOMATED = "automated"
    GUIDED = "guided"


MODES: tuple[str, ...] = tuple(m.value for m in Mode)

#: ``running``: background work is going on (or queued); ``ready``: nothing runs, the session
#: waits for the person; ``failed``: background work stopped with an error (see ``error``) and
#: stays stopped until the person asks to retry.
Status = Literal["running", "ready", "failed"]

#: What a session is doing: ``simulating`` a generation, ``queued`` behind other background
#: searches for a turn on the workers, ``waiting`` for the person (HIL-NS ran as far ahead as
#: it may), ``clustering`` (Automated), ``ready`` (nothing to compute), ``done`` (finished),
#: ``failed``.
Phase = Literal["simulating", "queued", "waiting", "clustering", "ready", "done", "failed"]


#: Why a Guided tile is shown (:mod:`swarmatlas.learning.guided`): the centre of a region the
#: person has not seen, near a behaviour they asked more of, or rated likely by the interest model.
Reason = Literal["unexplored", "near-saved", "interest"]


class StoredTile(TypedDict):
    """A shown behaviour as a session record keeps it (Guided adds why it is shown)."""

    genome: list[float]
    seed: int
    score: float | None
    reason: NotRequired[Reason]
    reason_detail: NotRequired[str]


class Suggestion(BaseModel):
    """A label a shown behaviour may deserve: the nearest saved discoveries', in the session's
    representation; ``source`` "gallery" when no discovery has the label yet and the paper's
    gallery behaviour stands in for it."""

    label: str
    confidence: float = Field(description="calibrated on the taxonomy itself: 0..1")
    source: Literal["taxonomy", "gallery"]


class RenderLinks(BaseModel):
    key: str = Field(description="content address of the render (32 hex digits)")
    gif_url: str
    png_url: str


class ModelSummary(BaseModel):
    """What a session, a discovery or a run shows of its capability model (the legend's data;
    ``capability.resolve.model_summary``)."""

    name: str
    preset: bool = Field(description="the model is a preset (its name is enough to name it)")
    digest: str = Field(description="fingerprint of every value but the name (16 hex digits)")
    n_types: int
    n_agents: int
    genome_length: int
    n_sensors: int
    type_letters: list[str] = Field(description="[M] the types' letters, type 0 first")
    type_colours: list[str] = Field(description="[M] the types' #rrggbb colours in pictures")


class Tile(RenderLinks):
    """One behaviour shown to the person."""

    tile: int = Field(description="position in its generation, 0-based")
    genome: list[float]
    seed: int
    n_agents: int
    steps: int
    score: float | None = Field(
        default=None, description="novelty (HIL-NS), cluster size or the pick's score (Guided)"
    )
    suggestions: list[Suggestion] = Field(
        default_factory=list, description="up to 3 labels it may deserve, most likely first"
    )
    reason: Reason | None = Field(
        default=None, description="Guided: why this tile is shown; null in the other modes"
    )
    reason_detail: str | None = Field(
        default=None, description="Guided: the reason as a sentence for the person"
    )
    model: ModelSummary | None = Field(
        default=None,
        exclude_if=lambda v: v is None,  # left out: the payloads of every session keep their bytes
        description="the tile's own capability model, only when it is not the session's (a "
        "Swarm Chemistry session with vary_types: a generation with a type more or fewer)",
    )


class Generation(BaseModel):
    index: int
    tiles: list[Tile]


class Progress(BaseModel):
    generations_done: int
    generations_total: int | None
    simulations_done: int
    phase: Phase
    queue_position: int | None = Field(
        default=None,
        description="phase queued: how many background searches wait before this one (0 = next)",
    )


class Learning(BaseModel):
    """What a ``learn_from_labels`` session learned from the person's labels."""

    metric: Literal["paper", "nca"] = Field(
        description='"paper": novelty in the representation as it is (not enough labels yet); '
        '"nca": in the metric learned from the labels'
    )
    labels: int = Field(description="distinct labels it learned from")
    discoveries: int = Field(description="labelled discoveries it learned from")
    weight: float = Field(description="weight of the learned map against the identity (0..1)")
    hidden: int = Field(description='behaviours not shown because they look like "Random" ones')


class SessionState(BaseModel):
    """A session as the person sees it (``GET /api/sessions/{id}``)."""

    id: int
    mode: Mode
    seed: int
    taxonomy_id: int
    params: dict[str, Any]
    status: Status
    error: str | None = Field(description="why the session failed (status failed)")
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
    progress: Progress
    current: Generation | None
    learning: Learning | None = Field(
        default=None, description="learn_from_labels sessions: the metric in use"
    )
    model: ModelSummary = Field(description="the capability model its runs use")


class TreeNode(BaseModel):
    """One generation of a Swarm Chemistry tree."""

    id: int = Field(description="node id (= the session state's generation when shown)")
    parent_id: int | None
    origin: Literal["initial", "advance", "skip"]
    selected: list[int] = Field(description="the parent's tiles it was bred from (advance)")
    depth: int = Field(description="0 for the first generation, parent's + 1")
    generation_number: int = Field(description="depth + 1, as a person counts generations")


# --- WebSocket events (``/api/sessions/{id}/events``) -----------------------------------------


class HelloEvent(BaseModel):
    """Sent once on connect: where the session is."""

    type: Literal["hello"] = "hello"
    session_id: int
    generation: int
    status: Status
    progress: Progress


class GenerationReadyEvent(BaseModel):
    """A generation can be shown (HIL-NS: computed and rendered; others: created)."""

    type: Literal["generation-ready"] = "generation-ready"
    session_id: int
    generation: int
    tiles: list[Tile]


class RenderReadyEvent(BaseModel):
    """One tile's GIF and PNG exist (Swarm Chemistry pushes one per tile)."""

    type: Literal["render-ready"] = "render-ready"
    session_id: int
    generation: int
    tile: Tile


class SuggestionsReadyEvent(BaseModel):
    """The label suggestions of a generation's tiles are known (Swarm Chemistry computes its
    tiles' behaviour vectors after it answers an advance or skip); ``tiles`` carry them."""

    type: Literal["suggestions-ready"] = "suggestions-ready"
    session_id: int
    generation: int
    tiles: list[Tile]


class ProgressEvent(Progress):
    """The session's progress changed (the fields of :class:`Progress`)."""

    type: Literal["progress"] = "progress"
    session_id: int


class DiscoveriesEvent(BaseModel):
    """A discovery of this session was saved, relabelled or deleted."""

    type: Literal["discoveries"] = "discoveries"
    session_id: int
    discovery_count: int


class StatusEvent(BaseModel):
    """The session's status changed (failed, or running again after a retry)."""

    type: Literal["status"] = "status"
    session_id: int
    status: Status
    error: str | None


class ErrorEvent(BaseModel):
    """Background work failed; ``detail`` says why (the session is now failed)."""

    type: Literal["error"] = "error"
    session_id: int
    detail: str


SessionEvent = Annotated[
    HelloEvent
    | GenerationReadyEvent
    | RenderReadyEvent
    | SuggestionsReadyEvent
    | ProgressEvent
    | DiscoveriesEvent
    | StatusEvent
    | ErrorEvent,
    Field(discriminator="type"),
]
#: Every event model, for the OpenAPI schema.
EVENT_MODELS: tuple[type[BaseModel], ...] = (
    HelloEvent,
    GenerationReadyEvent,
    RenderReadyEvent,
    SuggestionsReadyEvent,
    ProgressEvent,
    DiscoveriesEvent,
    StatusEvent,
    ErrorEvent,
)

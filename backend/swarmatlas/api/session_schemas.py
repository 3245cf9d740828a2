"""What the session routes take and return besides the session vocabulary: the bodies of the
person's actions and the behaviour map's data (see :mod:`swarmatlas.api.schemas` for naming)."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, Field

from swarmatlas.api.fields import Index, JsonNumber, Strict
from swarmatlas.defaults import PAPER
from swarmatlas.sessions.guided_options import TILES
from swarmatlas.sessions.vocabulary import Mode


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

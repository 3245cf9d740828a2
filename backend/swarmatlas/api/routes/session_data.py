"""A session's data beyond its shown generation: the archive (behaviour map) and the tree."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from fastapi import APIRouter, Query
from fastapi.responses import JSONResponse

from swarmatlas.api.deps import SessionId, SessionsDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import ArchivePublic
from swarmatlas.config import LIMITS
from swarmatlas.errors import ConflictError
from swarmatlas.sessions.vocabulary import TreeNode

router = APIRouter(prefix="/sessions", tags=["sessions"])

MaxEntries = Annotated[
    int | None,
    Query(
        alias="max",
        ge=1,
        le=LIMITS.samples[1],
        description="return at most this many entries: the shown tiles, then evenly spaced "
        "others (deterministic); default all",
    ),
]


@router.get(
    "/{session_id:int}/archive",
    response_model=ArchivePublic,
    responses=responses(
        404,
        409,
        422,
        e409="the session's mode computes no behaviour vectors (or has no learned metric yet)",
    ),
)
async def read_session_archive(
    session_id: SessionId,
    sessions: SessionsDep,
    max_entries: MaxEntries = None,
    space: Annotated[
        Literal["representation", "learned"],
        Query(description='"learned": the vectors in the metric learned from the labels'),
    ] = "representation",
) -> JSONResponse:
    """HIL-NS: every evaluated genome of the finished generations; automated: the archive so
    far and, once clustered, each entry's cluster. Other modes answer 409, and so does
    ``space=learned`` while the session has no learned metric."""
    runner = await sessions.get(session_id)
    data = await runner.archive(max_entries)
    entries = data["entries"]
    if space == "learned" and entries:
        learned = runner.metric_space()
        if learned is None:
            raise ConflictError(f"session {session_id} has no metric learned from labels yet")
        points = learned.points(np.asarray([e["vector"] for e in entries], dtype=np.float64))
        entries = [{**e, "vector": p} for e, p in zip(entries, points.tolist(), strict=True)]
    body = {
        "session_id": runner.id,
        "mode": runner.mode.value,
        "representation": data["representation"],
        "dim": len(entries[0]["vector"]) if entries else None,
        "total": data["total"],
        "sampled": len(entries) < data["total"],
        "entries": entries,
    }
    # built from stored JSON that the sessions wrote: no per-entry validation (5000 x 15 floats)
    return JSONResponse(body)


@router.get(
    "/{session_id:int}/tree",
    response_model=list[TreeNode],
    responses=responses(404, 409, 422, e409="not a Swarm Chemistry session"),
)
async def read_session_tree(session_id: SessionId, sessions: SessionsDep) -> list[TreeNode]:
    """Swarm Chemistry: every generation ever made, in id order (a tree: Back then Advance
    branches); ``generation_number`` is what a person calls it."""
    return (await sessions.get(session_id)).tree_nodes()

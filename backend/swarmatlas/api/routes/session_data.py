"""A session's data beyond its shown generation: the archive (behaviour map) and the tree."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query
from fastapi.responses import JSONResponse

from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.schemas import ArchivePublic, TreeNodePublic
from swarmatlas.config import LIMITS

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
    "/{session_id}/archive",
    response_model=ArchivePublic,
    responses={409: {"description": "the session's mode computes no behaviour vectors"}},
)
async def read_session_archive(
    session_id: int, services: ServicesDep, max_entries: MaxEntries = None
) -> JSONResponse:
    """HIL-NS: every evaluated genome of the finished generations; automated: the archive so
    far and, once clustered, each entry's cluster. Other modes answer 409."""
    runner = await services.sessions.get(session_id)
    data = await runner.archive(max_entries)
    entries = data["entries"]
    body = {
        "session_id": runner.id,
        "mode": runner.mode,
        "representation": data["representation"],
        "dim": len(entries[0]["vector"]) if entries else None,
        "total": data["total"],
        "sampled": len(entries) < data["total"],
        "entries": entries,
    }
    # built from stored JSON that the sessions wrote: no per-entry validation (5000 x 15 floats)
    return JSONResponse(body)


@router.get(
    "/{session_id}/tree",
    response_model=list[TreeNodePublic],
    responses={409: {"description": "not a Swarm Chemistry session"}},
)
async def read_session_tree(session_id: int, services: ServicesDep) -> list[TreeNodePublic]:
    """Swarm Chemistry: every generation ever made, in id order (a tree: Back then Advance
    branches); ``generation_number`` is what a person calls it."""
    runner = await services.sessions.get(session_id)
    return [
        TreeNodePublic(**node, generation_number=node["depth"] + 1) for node in runner.tree_nodes()
    ]

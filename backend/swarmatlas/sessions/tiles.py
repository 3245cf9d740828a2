"""The one place that builds a tile: a stored tile plus its run size, position and render links.

Sessions create stored tiles when a generation is made, register their renders then (a tile's
GIF must be re-renderable from its key before anyone can ask for it), and turn them into
:class:`~swarmatlas.sessions.vocabulary.Tile` whenever they are shown, pushed or exported.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.sessions.renders import RenderJob, RenderStore
from swarmatlas.sessions.vocabulary import StoredTile, Suggestion, Tile


def stored_tiles(
    genomes: Sequence[Sequence[float]] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    scores: Sequence[float | None] | np.ndarray | None = None,
) -> list[StoredTile]:
    """Stored tiles of ``genomes (T, 9)`` with ``seeds (T,)`` and optional ``scores (T,)``."""
    out: list[StoredTile] = []
    for i, (g, s) in enumerate(zip(genomes, seeds, strict=True)):
        raw = None if scores is None else scores[i]
        out.append(
            {
                "genome": [float(x) for x in g],
                "seed": int(s),
                "score": None if raw is None else float(raw),
            }
        )
    return out


def tile_jobs(
    renders: RenderStore,
    stored: Sequence[StoredTile],
    *,
    n_agents: int,
    steps: int,
    model: CapabilityModel = PAPER_MODEL,
) -> list[RenderJob]:
    """The render job of each stored tile (under the session's capability model)."""
    return [renders.job(t["genome"], t["seed"], n_agents, steps, model=model) for t in stored]


def register_tiles(
    renders: RenderStore,
    stored: Sequence[StoredTile],
    *,
    n_agents: int,
    steps: int,
    model: CapabilityModel = PAPER_MODEL,
) -> list[RenderJob]:
    """Register the tiles' renders (one transaction for the new ones); returns their jobs."""
    jobs = tile_jobs(renders, stored, n_agents=n_agents, steps=steps, model=model)
    renders.register(jobs)
    return jobs


def make_tiles(
    renders: RenderStore,
    stored: Sequence[StoredTile],
    *,
    n_agents: int,
    steps: int,
    suggestions: Sequence[list[Suggestion]] | None = None,
    model: CapabilityModel = PAPER_MODEL,
) -> list[Tile]:
    """The tiles a person sees, in order (``tile`` = position); reads nothing, writes nothing."""
    out = []
    jobs = tile_jobs(renders, stored, n_agents=n_agents, steps=steps, model=model)
    for i, (t, job) in enumerate(zip(stored, jobs, strict=True)):
        out.append(
            Tile(
                tile=i,
                genome=list(t["genome"]),
                seed=int(t["seed"]),
                n_agents=n_agents,
                steps=steps,
                score=t.get("score"),
                suggestions=list(suggestions[i]) if suggestions is not None else [],
                reason=t.get("reason"),
                reason_detail=t.get("reason_detail"),
                **renders.links(job.key).model_dump(),
            )
        )
    return out

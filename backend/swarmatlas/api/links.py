"""Render links for a (genome, seed, agents, steps): registers the spec so GET can re-render."""

from __future__ import annotations

from collections.abc import Sequence

from sqlmodel import Session

from swarmatlas.sessions.renders import RenderJob, RenderStore, render_urls
from swarmatlas.store import records


def register_render(
    db: Session,
    renders: RenderStore,
    *,
    genome: Sequence[float],
    seed: int,
    n_agents: int,
    steps: int,
) -> tuple[RenderJob, dict[str, str]]:
    """The render job and its ``{"key", "gif_url", "png_url"}`` (the spec row is upserted)."""
    job = renders.job(genome, seed, n_agents, steps)
    key = job.key
    if key not in renders.registered:
        records.upsert_render_spec(
            db,
            key=key,
            genome=job.genome,
            seed=job.seed,
            n_agents=job.n_agents,
            steps=job.steps,
            settings=dict(job.settings),
        )
        renders.registered.add(key)
    return job, {"key": key, **render_urls(key)}

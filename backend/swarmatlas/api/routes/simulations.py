"""``POST /api/simulations``: the playground (a genome and seed in, behaviour vectors out)."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.access import current_session
from swarmatlas.api.auth import CallerDep
from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import SimulationCreate, SimulationPublic
from swarmatlas.store import renders as render_rows

router = APIRouter(tags=["simulations"])


@router.post(
    "/simulations",
    response_model=SimulationPublic,
    responses=responses(409, 422, e409="a participant with no condition in progress"),
)
async def create_simulation(
    body: SimulationCreate, services: ServicesDep, caller: CallerDep
) -> SimulationPublic:
    """Simulate one run (interactive: before any background search); its GIF/PNG start
    rendering at once (GET waits for them). A participant's run (the behaviour map's) counts
    as shown by the session in progress, so its render is theirs to fetch."""
    renders = services.renders
    job = renders.job(body.genome, body.seed, body.n_agents, body.steps)
    renders.register([job])
    if caller.is_participant:
        with services.db() as db:
            sid = current_session(db, caller)
            render_rows.record_render_uses(db, session_id=sid, keys=[job.key])
    renders.ensure_soon(job)
    summary = await services.compute.simulate(
        body.genome, body.seed, n_agents=body.n_agents, steps=body.steps
    )
    return SimulationPublic(
        genome=body.genome,
        seed=body.seed,
        n_agents=body.n_agents,
        steps=body.steps,
        counts=list(summary.counts),
        agnostic=summary.agnostic,
        aware=summary.aware,
        **renders.links(job.key).model_dump(),
    )

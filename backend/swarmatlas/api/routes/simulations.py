"""``POST /api/simulations``: the playground (a genome and seed in, behaviour vectors out)."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import SimulationCreate, SimulationPublic

router = APIRouter(tags=["simulations"])


@router.post("/simulations", response_model=SimulationPublic, responses=responses(422))
async def create_simulation(body: SimulationCreate, services: ServicesDep) -> SimulationPublic:
    """Simulate one run (interactive: before any background search); its GIF/PNG start
    rendering at once (GET waits for them)."""
    renders = services.renders
    job = renders.job(body.genome, body.seed, body.n_agents, body.steps)
    renders.register([job])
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

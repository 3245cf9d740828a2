"""``POST /api/simulations``: the playground (a genome and seed in, behaviour vectors out)."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.api.links import register_render
from swarmatlas.api.schemas import SimulationCreate, SimulationPublic

router = APIRouter(tags=["simulations"])


@router.post("/simulations", response_model=SimulationPublic)
async def create_simulation(
    body: SimulationCreate, services: ServicesDep, db: SessionDep
) -> SimulationPublic:
    """Simulate one run in the pool; its GIF/PNG start rendering at once (GET waits for them)."""
    job, links = register_render(
        db,
        services.renders,
        genome=body.genome,
        seed=body.seed,
        n_agents=body.n_agents,
        steps=body.steps,
    )
    services.renders.ensure_soon(job)
    db.close()  # hold no connection while the simulation runs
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
        **links,
    )

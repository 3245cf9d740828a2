"""``POST /api/simulations``: the playground (a genome and seed in, behaviour vectors out)."""

from __future__ import annotations

import numpy as np
from fastapi import APIRouter

from swarmatlas.api.deps import DbDep, ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import SimulationCreate, SimulationPublic
from swarmatlas.defaults import PAPER
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.vocabulary import Suggestion
from swarmatlas.store import taxonomies

router = APIRouter(tags=["simulations"])


async def suggestions_for(
    services: Services, taxonomy_id: int, representation: str, vector: np.ndarray, mode: str
) -> list[Suggestion]:
    """Suggestions for one vector, the taxonomy's knowledge loaded first if it is not yet."""
    knowledge = services.knowledge
    if knowledge.examples(taxonomy_id, representation) is None:
        await knowledge.refresh(taxonomy_id, representation)
    return knowledge.suggest(taxonomy_id, representation, vector, mode)[0]  # type: ignore[arg-type]


@router.post(
    "/simulations",
    response_model=SimulationPublic,
    responses=responses(404, 422, e404="the taxonomy does not exist"),
)
async def create_simulation(
    body: SimulationCreate, services: ServicesDep, db: DbDep
) -> SimulationPublic:
    """Simulate one run (interactive: before any background search); its GIF/PNG start
    rendering at once (GET waits for them). ``suggestions`` come from the taxonomy's labels."""
    if body.taxonomy_id is None:
        tax_id = taxonomies.ensure_default_taxonomy(db).id
    else:
        tax_id = taxonomies.get_taxonomy(db, taxonomy_id=body.taxonomy_id).id
    assert tax_id is not None
    db.close()  # hold no connection while the simulation runs
    renders = services.renders
    job = renders.job(body.genome, body.seed, body.n_agents, body.steps)
    renders.register([job])
    renders.ensure_soon(job)
    summary = await services.compute.simulate(
        body.genome, body.seed, n_agents=body.n_agents, steps=body.steps
    )
    suggestions = await suggestions_for(
        services, tax_id, PAPER.representation, np.asarray([summary.aware]), "prior"
    )
    return SimulationPublic(
        genome=body.genome,
        seed=body.seed,
        n_agents=body.n_agents,
        steps=body.steps,
        counts=list(summary.counts),
        agnostic=summary.agnostic,
        aware=summary.aware,
        suggestions=suggestions,
        **renders.links(job.key).model_dump(),
    )

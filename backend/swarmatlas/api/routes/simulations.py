"""``POST /api/simulations``: the playground (a genome and seed in, behaviour vectors out)."""

from __future__ import annotations

import numpy as np
from fastapi import APIRouter

from swarmatlas.api.access import current_session
from swarmatlas.api.auth import CallerDep
from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.errors import responses
from swarmatlas.api.model_requests import checked_run, feature_names, summary
from swarmatlas.api.schemas import SimulationCreate, SimulationPublic
from swarmatlas.defaults import PAPER
from swarmatlas.errors import NotFoundError
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.vocabulary import Suggestion
from swarmatlas.store import renders as render_rows
from swarmatlas.store import taxonomies

router = APIRouter(tags=["simulations"])


async def suggestions_for(
    services: Services, taxonomy_id: int, representation: str, vector: np.ndarray, mode: str
) -> list[Suggestion]:
    """Suggestions for one vector, the taxonomy's knowledge loaded first if it is not yet."""
    if mode == "off":
        return []
    knowledge = services.knowledge
    if knowledge.examples(taxonomy_id, representation) is None:
        await knowledge.refresh(taxonomy_id, representation)
    return knowledge.suggest(taxonomy_id, representation, vector, mode)[0]  # type: ignore[arg-type]


@router.post(
    "/simulations",
    response_model=SimulationPublic,
    responses=responses(
        404,
        409,
        422,
        e404="the taxonomy does not exist",
        e409="a participant with no condition in progress",
    ),
)
async def create_simulation(
    body: SimulationCreate, services: ServicesDep, caller: CallerDep
) -> SimulationPublic:
    """Simulate one run (interactive: before any background search); its GIF/PNG start
    rendering at once (GET waits for them). ``suggestions`` come from the taxonomy's labels (a
    participant's: their own taxonomy, as their study sets suggestions). A participant's run
    (the behaviour map's) counts as shown by the session in progress, so its render is theirs
    to fetch. ``model`` (default the paper's) is the capability model the genome is read under:
    ``features`` are its 5 (M + 1) type-aware features, named by ``feature_names``; a model
    other than the paper's gives no label suggestions (the taxonomy's are the paper's)."""
    with services.db() as db:
        if caller.is_participant:
            if body.taxonomy_id not in (None, caller.taxonomy_id):
                raise NotFoundError(f"taxonomy {body.taxonomy_id} does not exist")
            tax_id = caller.taxonomy_id
        elif body.taxonomy_id is None:
            tax_id = taxonomies.ensure_default_taxonomy(db).id
        else:
            tax_id = taxonomies.get_taxonomy(db, taxonomy_id=body.taxonomy_id).id
    assert tax_id is not None
    run = checked_run(body)
    renders = services.renders
    job = renders.job(run.genome, body.seed, run.n_agents, body.steps, model=run.model)
    renders.register([job])
    if caller.is_participant:
        with services.db() as db:
            sid = current_session(db, caller)
            render_rows.record_render_uses(db, session_id=sid, keys=[job.key])
    renders.ensure_soon(job)
    sim = await services.compute.simulate(
        run.genome, body.seed, n_agents=run.n_agents, steps=body.steps, model=run.model
    )
    # suggestions compare with the taxonomy's discoveries, whose vectors are the paper's runs'
    mode = caller.suggestions if run.model.is_paper else "off"
    suggestions = await suggestions_for(
        services, tax_id, PAPER.representation, np.asarray([sim.aware]), mode
    )
    return SimulationPublic(
        genome=run.genome,
        seed=body.seed,
        n_agents=run.n_agents,
        steps=body.steps,
        counts=list(sim.counts),
        agnostic=sim.agnostic,
        aware=sim.aware,
        model=summary(run.model),
        features=sim.aware,
        feature_names=feature_names(run.model),
        suggestions=suggestions,
        **renders.links(job.key).model_dump(),
    )

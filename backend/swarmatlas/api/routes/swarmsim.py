"""Open in swarmsim: a saved discovery, or any genome, as a swarmsim 1.2.0 world file.

Writing the file needs nothing of swarmsim (docs/swarmsim.md: the mapping, and how to run it).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Response
from pydantic import Field

from swarmatlas.api.deps import DbDep, DiscoveryId
from swarmatlas.api.errors import responses
from swarmatlas.api.fields import Agents, Genome, Seed, Steps, Strict
from swarmatlas.defaults import PAPER
from swarmatlas.store import taxonomies
from swarmatlas.swarmsim_export import dump_world, file_name, world_config

router = APIRouter(tags=["swarmsim"])

WorldFormat = Literal["yaml", "json"]
_MEDIA = {"yaml": "application/yaml", "json": "application/json"}
_FILE: dict[int | str, dict[str, Any]] = {
    200: {"content": {"application/yaml": {}, "application/json": {}}}
}
FormatQuery = Annotated[
    WorldFormat, Query(description="yaml (swarmsim's config_from_yaml) or json")
]


class SwarmsimWorldCreate(Strict):
    """A run to write as a swarmsim world: genome, seed, swarm size, steps, file format."""

    genome: Genome
    seed: Seed = 0
    n_agents: Agents = PAPER.n_agents
    steps: Steps = PAPER.steps
    format: WorldFormat = Field(default="yaml", description="yaml or json")


def _world_file(config: dict[str, Any], fmt: str, stem: str) -> Response:
    name = file_name(config, fmt, stem)
    return Response(
        dump_world(config, fmt),
        media_type=_MEDIA[fmt],
        headers={"Content-Disposition": f'attachment; filename="{name}"'},
    )


@router.get(
    "/discoveries/{discovery_id:int}/swarmsim",
    response_class=Response,
    responses={**_FILE, **responses(404, 422)},
)
def read_discovery_swarmsim(
    discovery_id: DiscoveryId, db: DbDep, format: FormatQuery = "yaml"
) -> Response:
    """The discovery (its genome, seed, swarm size and steps) as a swarmsim world file: the
    same agents, types, controllers and starting poses (docs/swarmsim.md)."""
    disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
    config = world_config(disc.genome, disc.seed, n_agents=disc.n_agents, steps=disc.steps)
    return _world_file(config, format, f"discovery-{disc.id}")


@router.post("/swarmsim/worlds", response_class=Response, responses={**_FILE, **responses(422)})
def create_swarmsim_world(body: SwarmsimWorldCreate) -> Response:
    """Any run (genome, seed, swarm size, steps) as a swarmsim world file; nothing is saved."""
    config = world_config(body.genome, body.seed, n_agents=body.n_agents, steps=body.steps)
    return _world_file(config, body.format, "swarmatlas")

"""Robot exports: a genome's controllers as (v, omega) on a differential-drive robot (JSON or
CSV), the robot presets, and the starting poses of a run (CSV)."""

from __future__ import annotations

from dataclasses import asdict
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, Query, Response

from swarmatlas.api.deps import DbDep, DiscoveryId
from swarmatlas.api.errors import responses
from swarmatlas.api.export_schemas import ControllerEntryPublic, ControllersPublic, RobotPublic
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import DEFAULT_AGENTS, GenomeError, parse_genome
from swarmatlas.sessions.fields import LIMITS
from swarmatlas.sim.robot import (
    PRESETS,
    Robot,
    controller_entries,
    controllers_csv,
    robot_from,
    start_poses_csv,
)
from swarmatlas.store import taxonomies

router = APIRouter(tags=["exports"])

ExportFormat = Literal["json", "csv"]
EXAMPLE_GENOME = "-0.7,0.3,1.0,1.0,-0.7,0.3,1.0,1.0,0.5"
_E422 = "a genome or robot limit that is not allowed, or limits that cannot realise a controller"


def robot_query(
    robot: Annotated[str | None, Query(description=f"a preset: {', '.join(PRESETS)}")] = None,
    wheel_radius: Annotated[float | None, Query(gt=0, description="metres")] = None,
    wheel_base: Annotated[
        float | None, Query(gt=0, description="metres between the wheels")
    ] = None,
    max_wheel_speed: Annotated[float | None, Query(gt=0, description="rad/s of a wheel")] = None,
    dead_zone: Annotated[
        float | None, Query(ge=0, description="rad/s, below max_wheel_speed (default 0)")
    ] = None,
    speed_scale: Annotated[
        float | None,
        Query(gt=0, description="rad/s a controller value of 1.0 commands (max_wheel_speed)"),
    ] = None,
) -> Robot:
    """The robot of a request: a preset and/or explicit limits (explicit ones win)."""
    return robot_from(
        robot,
        wheel_radius=wheel_radius,
        wheel_base=wheel_base,
        max_wheel_speed=max_wheel_speed,
        dead_zone=dead_zone,
        speed_scale=speed_scale,
    )


RobotDep = Annotated[Robot, Depends(robot_query)]


def robot_public(robot: Robot) -> RobotPublic:
    fields = asdict(robot)
    fields["speed_scale"] = robot.scale
    return RobotPublic(**fields)


def _genome(text: str) -> list[float]:
    try:
        return [float(x) for x in parse_genome(text)]
    except GenomeError as exc:
        raise InvalidInputError(f"genome: {exc}", field="genome") from None


def _controllers(genome: list[float], robot: Robot, fmt: str, name: str) -> Response:
    entries = controller_entries(genome, robot)
    if fmt == "csv":
        headers = {"Content-Disposition": f'attachment; filename="{name}-controllers.csv"'}
        return Response(controllers_csv(entries), media_type="text/csv", headers=headers)
    body = ControllersPublic(
        genome=genome,
        robot=robot_public(robot),
        entries=[ControllerEntryPublic(**asdict(e)) for e in entries],
        warning_count=sum(len(e.warnings) for e in entries),
    )
    return Response(body.model_dump_json(), media_type="application/json")


_CONTROLLER_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {
        "model": ControllersPublic,
        "content": {"application/json": {}, "text/csv": {}},
        "description": "JSON (ControllersPublic) or, with format=csv, one CSV row per entry",
    },
}


@router.get("/robots", response_model=list[RobotPublic])
def list_robots() -> list[RobotPublic]:
    """The robot presets (illustrative figures; see docs/exports.md)."""
    return [robot_public(r) for r in PRESETS.values()]


@router.get(
    "/controllers",
    response_class=Response,
    responses={**_CONTROLLER_RESPONSES, **responses(422, e422=_E422)},
)
def read_controllers(
    robot: RobotDep,
    genome: str = Query(
        description="9 numbers g0,...,g8 (or the paper's notation)", examples=[EXAMPLE_GENOME]
    ),
    format: ExportFormat = "json",
) -> Response:
    """A raw genome's controllers on the robot as (v, omega) per type and sensor state."""
    return _controllers(_genome(genome), robot, format, "genome")


@router.get(
    "/discoveries/{discovery_id:int}/controllers",
    response_class=Response,
    responses={**_CONTROLLER_RESPONSES, **responses(404, 422, e422=_E422)},
)
def read_discovery_controllers(
    discovery_id: DiscoveryId, robot: RobotDep, db: DbDep, format: ExportFormat = "json"
) -> Response:
    """A saved discovery's controllers on the robot as (v, omega) per type and sensor state."""
    disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
    return _controllers(list(disc.genome), robot, format, f"discovery-{discovery_id}")


def _poses(genome: list[float], seed: int, n_agents: int, name: str) -> Response:
    headers = {"Content-Disposition": f'attachment; filename="{name}-start-poses.csv"'}
    return Response(start_poses_csv(genome, seed, n_agents), media_type="text/csv", headers=headers)


_POSES: dict[int | str, dict[str, Any]] = {
    200: {"content": {"text/csv": {}}, "description": "agent,type,x,y,heading per agent"}
}


@router.get("/start-poses", response_class=Response, responses={**_POSES, **responses(422)})
def read_start_poses(
    genome: str = Query(description="9 numbers (eta sets the types)", examples=[EXAMPLE_GENOME]),
    seed: int = Query(0, ge=LIMITS.seed[0], le=LIMITS.seed[1]),
    n_agents: int = Query(DEFAULT_AGENTS, ge=LIMITS.agents[0], le=LIMITS.agents[1]),
) -> Response:
    """The starting poses of a run (world units, y down; heading in radians) as CSV."""
    return _poses(_genome(genome), seed, n_agents, f"seed-{seed}")


@router.get(
    "/discoveries/{discovery_id:int}/start-poses",
    response_class=Response,
    responses={**_POSES, **responses(404, 422)},
)
def read_discovery_start_poses(discovery_id: DiscoveryId, db: DbDep) -> Response:
    """A saved discovery's starting poses (its seed and swarm size) as CSV."""
    disc = taxonomies.get_discovery(db, discovery_id=discovery_id)
    return _poses(list(disc.genome), disc.seed, disc.n_agents, f"discovery-{discovery_id}")

"""``swarmatlas export-controllers``: a genome's controllers on a differential-drive robot as
(v, omega) per type and sensor state (JSON or CSV), and a run's starting poses (CSV)."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict
from pathlib import Path

from swarmatlas.cli.common import fail, positive_int
from swarmatlas.genome import DEFAULT_AGENTS, MAX_AGENTS


def add_export_controllers_parser(sub: argparse._SubParsersAction) -> None:
    from swarmatlas.sim.robot import PRESETS

    p = sub.add_parser(
        "export-controllers",
        help="a genome's controllers as (v, omega) on a differential-drive robot",
        description=(
            "Convert each type's controller (normalised wheel speeds in [-1, 1], scaled by the "
            "robot's max wheel speed or --speed-scale) to the forward speed v (m/s) and turn "
            "rate omega (rad/s, counter-clockwise positive) per sensor state, with a warning "
            "where a wheel falls in the dead zone or above the limit. See docs/exports.md."
        ),
    )
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--genome", metavar="G0,...,G8", help="a genome (or the paper's notation)")
    src.add_argument("--behaviour", metavar="SLUG", help="a gallery behaviour, by its slug")
    p.add_argument("--robot", choices=sorted(PRESETS), help="a robot preset (illustrative)")
    p.add_argument("--wheel-radius", type=float, metavar="M", help="metres")
    p.add_argument("--wheel-base", type=float, metavar="M", help="metres between the wheels")
    p.add_argument("--max-wheel-speed", type=float, metavar="RAD_S", help="rad/s of a wheel")
    p.add_argument("--dead-zone", type=float, metavar="RAD_S", help="rad/s (default 0)")
    p.add_argument(
        "--speed-scale", type=float, metavar="RAD_S", help="rad/s a value of 1.0 commands"
    )
    p.add_argument("--format", choices=("json", "csv"), default="json")
    p.add_argument("--out", type=Path, metavar="FILE", help="write here (default: stdout)")
    p.add_argument(
        "--start-poses", type=Path, metavar="FILE.csv", help="also write the run's start poses"
    )
    p.add_argument("--seed", type=positive_int("--seed", 0, 2**62), default=0)
    p.add_argument("--agents", type=positive_int("--agents", 2, MAX_AGENTS), default=DEFAULT_AGENTS)
    p.set_defaults(func=run_export_controllers)


def _genome(args: argparse.Namespace) -> list[float]:
    from swarmatlas.gallery import gallery
    from swarmatlas.genome import parse_genome

    if args.genome is not None:
        return [float(x) for x in parse_genome(args.genome)]
    slugs = {b.slug: b for b in gallery()}
    if args.behaviour not in slugs:
        raise ValueError(
            f"--behaviour must be a gallery slug ({', '.join(slugs)}), got {args.behaviour!r}"
        )
    return [float(x) for x in slugs[args.behaviour].genome]


def run_export_controllers(args: argparse.Namespace) -> int:
    from swarmatlas.errors import InvalidInputError
    from swarmatlas.sim.robot import (
        controller_entries,
        controllers_csv,
        robot_from,
        start_poses_csv,
    )

    try:
        genome = _genome(args)
        robot = robot_from(
            args.robot,
            wheel_radius=args.wheel_radius,
            wheel_base=args.wheel_base,
            max_wheel_speed=args.max_wheel_speed,
            dead_zone=args.dead_zone,
            speed_scale=args.speed_scale,
        )
        entries = controller_entries(genome, robot)
        poses = start_poses_csv(genome, args.seed, args.agents) if args.start_poses else None
    except InvalidInputError as exc:
        field = getattr(exc, "field", None)
        return fail(
            f"--{field.replace('_', '-')}: {exc}" if field and field != "robot" else str(exc)
        )
    except ValueError as exc:
        return fail(str(exc))
    if args.format == "csv":
        text = controllers_csv(entries)
    else:
        robot_fields = {**asdict(robot), "speed_scale": robot.scale}
        text = (
            json.dumps(
                {"genome": genome, "robot": robot_fields, "entries": [asdict(e) for e in entries]},
                indent=1,
            )
            + "\n"
        )
    if args.out is None:
        sys.stdout.write(text)
    else:
        args.out.write_text(text)
    if poses is not None:
        args.start_poses.write_text(poses)
    for e in entries:
        for w in e.warnings:
            print(f"swarmatlas: warning: type {e.type}, sensor {e.sensor}: {w}", file=sys.stderr)
    return 0

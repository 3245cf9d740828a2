"""``swarmatlas export-swarmsim``: a genome or gallery behaviour as a swarmsim world file."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from swarmatlas.cli.common import fail, positive_int
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, MAX_AGENTS, MAX_STEPS


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seed must be an integer, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"--seed must be a non-negative integer, got {value}")
    return value


def add_swarmsim_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export-swarmsim",
        help="write a run as a swarmsim world file (open it in swarmsim)",
        description=(
            "Write the run of a genome (or a gallery behaviour) as a world file of swarmsim "
            "1.2.0: the same arena size, agents, types, controllers, sensor and starting poses. "
            "Writing needs nothing of swarmsim; --run also runs the file in swarmsim, headless, "
            "and prints our features of both runs (needs the swarmsim extra). docs/swarmsim.md "
            "says what maps how and where the two simulators differ."
        ),
    )
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--genome", metavar="G0,...,G8", help="9 numbers, or the paper's notation")
    what.add_argument("--behaviour", metavar="SLUG", help="a gallery behaviour (slug or name)")
    p.add_argument("--seed", type=_seed, default=0, help="seed of the starting poses (default 0)")
    p.add_argument("--agents", type=positive_int("--agents", 2, MAX_AGENTS), default=DEFAULT_AGENTS)
    p.add_argument("--steps", type=positive_int("--steps", 1, MAX_STEPS), default=DEFAULT_STEPS)
    p.add_argument(
        "--format",
        choices=("yaml", "json"),
        default=None,
        help="file format (default: from --out's suffix, else yaml)",
    )
    p.add_argument("--out", type=Path, metavar="PATH", help="file to write (default: stdout)")
    p.add_argument(
        "--run",
        action="store_true",
        help="also run the file in swarmsim (headless) and print both runs' features",
    )
    p.add_argument(
        "--open",
        action="store_true",
        help="then open the file in swarmsim's window (needs the swarmsim extra and a display)",
    )
    p.set_defaults(func=run_export_swarmsim)


def _genome(args: argparse.Namespace) -> list[float]:
    from swarmatlas.gallery import find_behaviour
    from swarmatlas.genome import parse_genome

    if args.behaviour is not None:
        try:
            return list(find_behaviour(args.behaviour).genome)
        except KeyError as exc:
            raise InvalidInputError(f"--behaviour: {exc.args[0]}") from None
    try:
        return [float(v) for v in parse_genome(args.genome)]
    except InvalidInputError as exc:
        raise InvalidInputError(f"--genome: {exc}") from None


def run_export_swarmsim(args: argparse.Namespace) -> int:
    from swarmatlas.swarmsim_export import dump_world, world_config

    suffix = args.out.suffix.lower() if args.out is not None else ""
    fmt = args.format or ("json" if suffix == ".json" else "yaml")
    if (args.run or args.open) and args.out is None:
        return fail("--run and --open need --out PATH (the file swarmsim loads)")
    try:
        genome = _genome(args)
        config = world_config(genome, args.seed, n_agents=args.agents, steps=args.steps)
    except InvalidInputError as exc:
        return fail(str(exc))
    text = dump_world(config, fmt)
    if args.out is None:
        sys.stdout.write(text)
        return 0
    try:
        args.out.write_text(text, encoding="utf-8")
    except OSError as exc:
        return fail(f"--out: cannot write {args.out}: {exc.strerror or exc}")
    counts = config["metadata"]["counts"]
    print(
        f"wrote {args.out}: {args.agents} agents ({counts[0]} A, {counts[1]} B), {args.steps} steps"
    )
    code = _run_in_swarmsim(args, genome) if args.run else 0
    return _open_in_swarmsim(args.out) if args.open and code == 0 else code


def _open_in_swarmsim(path: Path) -> int:
    from swarmatlas.swarmsim_export.run import open_world

    try:
        steps = open_world(path)
    except InvalidInputError as exc:
        return fail(str(exc))
    print(f"swarmsim's window closed after {steps} steps")
    return 0


def _run_in_swarmsim(args: argparse.Namespace, genome: list[float]) -> int:
    from swarmatlas.sim.simulate import simulate
    from swarmatlas.swarmsim_export.compare import FEATURES, trajectory_features
    from swarmatlas.swarmsim_export.run import run_world

    try:
        run = run_world(args.out)
    except InvalidInputError as exc:
        return fail(str(exc))
    ours = simulate(genome, args.seed, n_agents=args.agents, steps=args.steps).agnostic
    n_a = run.teams.count("A")
    theirs = trajectory_features(run.positions, n_a)[10:]
    print(f"swarmsim {run.version} ran {run.steps} steps of {len(run.teams)} agents")
    for name, a, b in zip(FEATURES, ours, theirs, strict=True):
        print(f"  {name:17s} ours {a:8.4f}   swarmsim {b:8.4f}")
    return 0

"""``swarmatlas robustness``: will a behaviour survive other seeds, sizes, noise, gains, delay?

Either a saved discovery (``--discovery ID`` in ``--data DIR``, judged by its taxonomy) or a
genome judged by a taxonomy export file (``--genome G --taxonomy FILE.json``). Prints a table;
``--json`` / ``--csv`` write the report (``-`` for standard output). Bad input: exit 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import fail, parse_seeds
from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError, NotFoundError


def _list(kind: type, name: str):
    def parse(text: str) -> list[Any]:
        try:
            values = [kind(x) for x in text.split(",") if x.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{name} takes {kind.__name__}s separated by commas, got {text!r}"
            ) from None
        if not values:
            raise argparse.ArgumentTypeError(f"{name} needs at least one value")
        return values

    return parse


def _noise(text: str) -> list[tuple[float, float]]:
    """``0,0.05`` (both rates) or ``0.01:0.1`` (false positive : false negative) levels."""
    out = []
    for part in (p.strip() for p in text.split(",") if p.strip()):
        try:
            fp, _, fn = part.partition(":")
            out.append((float(fp), float(fn or fp)))
        except ValueError:
            raise argparse.ArgumentTypeError(
                "--noise takes rates separated by commas, each R (both rates) or FP:FN, "
                f"got {text!r}"
            ) from None
    if not out:
        raise argparse.ArgumentTypeError("--noise needs at least one level")
    return out


def add_robustness_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "robustness",
        help="re-run a behaviour over seeds, swarm sizes, noise, wheel gains and delay",
        description=(
            "Re-run a discovery (or a genome) over a grid of conditions and report, per "
            "condition, the share of runs that still show its behaviour (judged by the "
            "taxonomy's label model) with a 95%% Wilson interval. See docs/robustness.md."
        ),
    )
    what = p.add_argument_group("what to judge (a discovery, or a genome and a taxonomy)")
    what.add_argument("--discovery", type=int, metavar="ID", help="a saved discovery's id")
    what.add_argument("--data", type=Path, default=Path("data"), help="its data folder")
    what.add_argument("--genome", metavar="G0,...,G8", help="a genome (9 numbers)")
    what.add_argument("--taxonomy", type=Path, metavar="FILE.json", help="a taxonomy export")
    what.add_argument("--label", help="the genome's label in that taxonomy")
    what.add_argument("--seed", type=int, default=0, help="the genome's own seed (default 0)")
    what.add_argument("--agents", type=int, default=PAPER.n_agents, help="its own swarm size")
    what.add_argument("--steps", type=int, default=PAPER.steps, help="ticks per run")
    what.add_argument("--representation", help="default: the discovery's session's, or the paper's")
    grid = p.add_argument_group("the grid (defaults: the default report)")
    grid.add_argument("--seeds", type=parse_seeds, default=list(range(10)), help="e.g. 0-9")
    grid.add_argument("--sizes", type=_list(int, "--sizes"), default=[12, 24, 48])
    grid.add_argument(
        "--noise",
        type=_noise,
        default=[(0.0, 0.0), (0.05, 0.05)],
        help="sensor noise levels: R (both rates) or FP:FN, comma separated",
    )
    grid.add_argument("--gain-spread", type=_list(float, "--gain-spread"), default=[0.0, 0.1])
    grid.add_argument("--delay", type=_list(int, "--delay"), default=[0, 2], help="in ticks")
    p.add_argument("--workers", type=int, default=0, help="worker processes (0: here, all cores)")
    p.add_argument("--json", metavar="FILE", help="write the JSON report (- for stdout)")
    p.add_argument("--csv", metavar="FILE", help="write the CSV report (- for stdout)")
    p.set_defaults(func=run_robustness)


def _request(args: argparse.Namespace) -> Any:
    from swarmatlas.robustness import NoiseLevel, RobustnessRequest

    return RobustnessRequest(
        seeds=tuple(args.seeds),
        sizes=tuple(args.sizes),
        noise=tuple(NoiseLevel(fp, fn) for fp, fn in args.noise),
        gain_spreads=tuple(args.gain_spread),
        delays=tuple(args.delay),
    )


def _from_data(args: argparse.Namespace) -> dict[str, Any]:
    """The discovery's run and its taxonomy's labelled runs, read from the data folder."""
    from sqlmodel import Session

    from swarmatlas.robustness import LabelledRun
    from swarmatlas.store import sessions as session_rows
    from swarmatlas.store import taxonomies
    from swarmatlas.store.db import make_engine

    db_file = args.data / "swarmatlas.db"
    if not db_file.is_file():
        raise InvalidInputError(f"--data: no SwarmAtlas database in {str(args.data)!r}")
    engine = make_engine(f"sqlite:///{db_file.resolve()}")
    try:
        with Session(engine) as db:
            disc = taxonomies.get_discovery(db, discovery_id=args.discovery)
            runs = [
                LabelledRun(tuple(d.genome), d.seed, d.n_agents, d.steps, d.label)
                for d in taxonomies.list_discoveries(db, taxonomy_id=disc.taxonomy_id)
                if d.label
            ]
            rep = args.representation
            if rep is None and disc.session_id is not None:
                params = session_rows.get_session_row(db, session_id=disc.session_id).params
                rep = params.get("representation")
    finally:
        engine.dispose()
    return {
        "genome": disc.genome,
        "taxonomy": runs,
        "label": disc.label or None,
        "seed": disc.seed,
        "n_agents": disc.n_agents,
        "steps": disc.steps,
        "representation": rep or PAPER.representation,
        "id": disc.id,
    }


def _inputs(args: argparse.Namespace) -> dict[str, Any]:
    from swarmatlas.genome import parse_genome

    if (args.discovery is None) == (args.genome is None):
        raise InvalidInputError("give either --discovery ID (with --data) or --genome G")
    if args.discovery is not None:
        return _from_data(args)
    if args.taxonomy is None:
        raise InvalidInputError("--genome needs --taxonomy FILE.json (a taxonomy export)")
    return {
        "genome": parse_genome(args.genome),
        "taxonomy": args.taxonomy,
        "label": args.label,
        "seed": args.seed,
        "n_agents": args.agents,
        "steps": args.steps,
        "representation": args.representation or PAPER.representation,
        "id": None,
    }


def _write(target: str | None, text: str) -> None:
    if target is None:
        return
    if target == "-":
        sys.stdout.write(text if text.endswith("\n") else text + "\n")
    else:
        Path(target).write_text(text)


def run_robustness(args: argparse.Namespace) -> int:
    import json

    from swarmatlas.cli.common import make_pool
    from swarmatlas.representations.registry import check_name
    from swarmatlas.robustness import robustness

    try:
        request = _request(args)
        inputs = _inputs(args)
        check_name(inputs["representation"])
    except (InvalidInputError, NotFoundError, ValueError) as exc:
        return fail(str(exc))
    pool = make_pool(args.workers, inputs["n_agents"], inputs["steps"]) if args.workers else None
    try:
        report = robustness(
            inputs["genome"],
            inputs["taxonomy"],
            label=inputs["label"],
            seed=inputs["seed"],
            n_agents=inputs["n_agents"],
            steps=inputs["steps"],
            representation=inputs["representation"],
            request=request,
            pool=pool,
        )
    except (InvalidInputError, ValueError) as exc:
        return fail(str(exc))
    finally:
        if pool is not None:
            pool.close()
    doc = report.to_json()
    doc["discovery"]["id"] = inputs["id"]
    if args.json != "-" and args.csv != "-":
        print(report.table())
        print(f"{report.request.runs} runs in {report.seconds:.2f} s")
    _write(args.json, json.dumps(doc, indent=1))
    _write(args.csv, report.to_csv())
    return 0

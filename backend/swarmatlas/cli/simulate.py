"""``swarmatlas simulate``: run (genome, seed) pairs and print features, renders on request."""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from swarmatlas.cli.common import fail, parse_seeds, positive_int
from swarmatlas.genome import (
    DEFAULT_AGENTS,
    DEFAULT_STEPS,
    MAX_AGENTS,
    MAX_STEPS,
    GenomeError,
    format_genome,
    parse_genome,
)


def add_simulate_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate genomes and print their behaviour vectors",
        description=(
            "Simulate every (genome, seed) pair (genomes in input order, each with every seed) "
            "and print the behaviour vectors. Genomes are 9 numbers "
            "vA_l0,vA_r0,vA_l1,vA_r1,vB_l0,vB_r0,vB_l1,vB_r1,eta; the paper's notation "
            "[0.5, -0.7, ..., 8/24] is accepted too."
        ),
    )
    p.add_argument(
        "--genome", action="append", default=[], metavar="G0,...,G8", help="a genome (repeatable)"
    )
    p.add_argument(
        "--genomes",
        type=Path,
        metavar="FILE.csv",
        help="a CSV file with one genome (9 numbers) per row; a header row is skipped",
    )
    p.add_argument(
        "--seed",
        type=parse_seeds,
        default=[0],
        metavar="0[,1,...]",
        help="seeds of the initial placement (comma list or range a-b; default 0)",
    )
    p.add_argument("--steps", type=positive_int("--steps", 1, MAX_STEPS), default=DEFAULT_STEPS)
    p.add_argument("--agents", type=positive_int("--agents", 2, MAX_AGENTS), default=DEFAULT_AGENTS)
    p.add_argument(
        "--gif",
        type=Path,
        metavar="PATH",
        help="write an animated GIF (with several runs: PATH-<run>.gif)",
    )
    p.add_argument(
        "--png",
        type=Path,
        metavar="PATH",
        help="write a PNG of the last frame (with several runs: PATH-<run>.png)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object per run")
    p.add_argument(
        "--representation",
        action="append",
        default=[],
        metavar="NAME",
        help="also compute this behaviour representation (repeatable); its vector is added to "
        "the JSON 'features' object under NAME",
    )
    p.set_defaults(func=run_simulate)


def read_genomes_csv(path: Path) -> list[np.ndarray]:
    """Genomes from a CSV file, one per row; a first row that is not numbers is a header."""
    if not path.is_file():
        raise GenomeError(f"--genomes: no such file {str(path)!r}")
    genomes = []
    with path.open(newline="") as fh:
        for line_no, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells:
                continue
            try:
                genomes.append(parse_genome(",".join(cells)))
            except GenomeError as exc:
                if line_no == 1 and not _numeric(cells[0]):
                    continue  # a header row
                raise GenomeError(f"{path}:{line_no}: {exc}") from None
    return genomes


def _numeric(cell: str) -> bool:
    try:
        float(cell.split("/")[0])
    except ValueError:
        return False
    return True


def _numbered(path: Path, index: int, many: bool) -> Path:
    return path.with_name(f"{path.stem}-{index}{path.suffix}") if many else path


def run_simulate(args: argparse.Namespace) -> int:
    from swarmatlas.sim.simulate import simulate_batch

    try:
        genomes = [parse_genome(text) for text in args.genome]
        if args.genomes is not None:
            genomes.extend(read_genomes_csv(args.genomes))
    except GenomeError as exc:
        return fail(str(exc))
    if not genomes:
        return fail("give at least one --genome or a --genomes FILE.csv")
    pairs = [(g, s) for g in genomes for s in args.seed]
    want_traj = args.gif is not None or args.png is not None
    try:
        reps = _representations(args.representation)
    except ValueError as exc:
        return fail(str(exc))
    want_traj = want_traj or any(_needs_trajectory(r) for r in reps)
    try:
        batch = simulate_batch(
            [g for g, _ in pairs],
            [s for _, s in pairs],
            n_agents=args.agents,
            steps=args.steps,
            trajectory=want_traj,
        )
    except GenomeError as exc:
        return fail(str(exc))
    try:
        extra = {r.name: r.embed(batch) for r in reps}
    except ValueError as exc:
        return fail(str(exc))
    many = len(pairs) > 1
    if args.gif is not None or args.png is not None:
        from swarmatlas.render.gif import render_gif, render_png

        assert batch.trajectories is not None
        for b, traj in enumerate(batch.trajectories):
            if args.gif is not None:
                render_gif(traj, _numbered(args.gif, b, many))
            if args.png is not None:
                render_png(traj, _numbered(args.png, b, many))
    out = sys.stdout
    for b in range(len(batch)):
        res = batch.result(b)
        if args.json:
            obj = result_json(res)
            for name, vectors in extra.items():
                obj["features"][name] = [float(x) for x in vectors[b]]
            out.write(json.dumps(obj) + "\n")
        else:
            out.write(
                f"{format_genome(res.genome)} seed={res.seed} "
                f"counts={res.counts[0]}+{res.counts[1]}"
                f"\n  agnostic {_fmt(res.agnostic)}\n  aware    {_fmt(res.aware)}\n"
            )
            for name, vectors in extra.items():
                out.write(f"  {name} {_fmt(vectors[b])}\n")
    return 0


# --- --representation NAME (issue #6) ---------------------------------------------------------
def _representations(names: list[str]) -> list:
    """The named representations, in order, each once (RepresentationError is a ValueError)."""
    from swarmatlas.representations import get_representation

    return [get_representation(n) for n in dict.fromkeys(names)]


def _needs_trajectory(rep) -> bool:
    from swarmatlas.representations.base import needs_trajectory

    return needs_trajectory(rep)


def _fmt(v: np.ndarray) -> str:
    return " ".join(f"{x:+.4f}" for x in v)


def result_json(res) -> dict:
    """The documented JSON object of one run (see README, CLI)."""
    return {
        "genome": [float(x) for x in res.genome],
        "seed": int(res.seed),
        "steps": int(res.steps),
        "n_agents": int(res.n_agents),
        "counts": [int(res.counts[0]), int(res.counts[1])],
        "features": {
            "agnostic": [float(x) for x in res.agnostic],
            "aware": [float(x) for x in res.aware],
        },
        "final": {
            "positions": [[float(x), float(y)] for x, y in res.final_positions],
            "headings": [float(h) for h in res.final_headings],
            "types": [int(t) for t in res.types],
        },
    }

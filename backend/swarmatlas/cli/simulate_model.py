"""``swarmatlas simulate --model NAME|FILE.json`` for any model but the paper's.

The paper's model keeps ``cli/simulate.py``'s own path (every byte as before). Another model's
genomes are in its layout (:mod:`swarmatlas.cli.model_args`); the runs go through
:func:`swarmatlas.sim.models.simulate_model` at the model's N, and each prints its counts per
type and its ``5 (M + 1)`` type-aware features (5 per type, then the whole swarm's 5, which are
also printed as ``agnostic``). Animations and PNGs are drawn in the model's type colours with a
legend.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swarmatlas.cli.common import fail
from swarmatlas.cli.model_args import (
    format_model_genome,
    parse_counts,
    parse_model_genome,
    read_model_genomes_csv,
    with_counts,
)
from swarmatlas.errors import InvalidInputError

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel

#: Runs simulated at once (each keeps its whole trajectory for the final poses and pictures).
CHUNK = 64


def _genomes(args: argparse.Namespace, model: CapabilityModel) -> list[np.ndarray]:
    """The genomes of ``--genome`` and ``--genomes``, with ``--counts`` applied.

    Raises:
        InvalidInputError: the message starts with the option to blame (and the genome's place).
    """
    genomes = []
    for k, text in enumerate(args.genome):
        try:
            genomes.append(parse_model_genome(text, model))
        except InvalidInputError as exc:
            which = f" {k + 1}" if len(args.genome) > 1 else ""
            raise InvalidInputError(f"--genome{which}: {exc}", field="genome") from None
    if args.genomes is not None:
        try:
            genomes.extend(read_model_genomes_csv(args.genomes, model))
        except InvalidInputError as exc:
            raise InvalidInputError(f"--genomes: {exc}", field="genomes") from None
    if args.counts is not None:
        try:
            counts = parse_counts(args.counts)
            genomes = [with_counts(g, model, counts) for g in genomes]
        except InvalidInputError as exc:
            raise InvalidInputError(f"--counts: {exc}", field="counts") from None
    return genomes


def run_model_simulate(args: argparse.Namespace, model: CapabilityModel) -> int:
    """``simulate`` under a non-paper ``model`` (checked options; exit 2 naming the option)."""
    from swarmatlas.capability.resolve import run_agents
    from swarmatlas.sim.simulate import check_run_size

    if args.representation:
        return fail(
            f"--representation is not available with --model {model.name} here: simulate "
            f"prints the model's {5 * (model.n_types + 1)} type-aware features (5 per type "
            "and 5 for the whole swarm)"
        )
    try:
        run_agents(model, args.agents)
    except InvalidInputError as exc:
        return fail(f"--agents: {exc}")
    try:
        genomes = _genomes(args, model)
        check_run_size(model.n_agents, args.steps)
    except InvalidInputError as exc:
        return fail(str(exc))
    if not genomes:
        return fail("give at least one --genome or a --genomes FILE.csv")
    if args.gif is not None:
        from swarmatlas.cli.animation import animation_check

        if (problem := animation_check(args)) is not None:
            return fail(problem)
    pairs = [(g, s) for g in genomes for s in args.seed]
    many = len(pairs) > 1
    for start in range(0, len(pairs), CHUNK):
        chunk = pairs[start : start + CHUNK]
        try:
            runs = _simulate(chunk, model, args.steps)
        except InvalidInputError as exc:
            return fail(str(exc))
        _pictures(runs, start, many, args, model)
        _print(runs, chunk, args, model)
    return 0


def _simulate(chunk: list[tuple[np.ndarray, int]], model: CapabilityModel, steps: int) -> Any:
    from swarmatlas.sim.models import simulate_model

    genomes = np.array([g for g, _ in chunk])
    seeds = np.array([s for _, s in chunk], dtype=np.int64)
    return simulate_model(genomes, seeds, model=model, steps=steps, trajectory=True)


def _numbered(path: Path, index: int, many: bool) -> Path:
    return path.with_name(f"{path.stem}-{index}{path.suffix}") if many else path


def _pictures(
    runs: Any, start: int, many: bool, args: argparse.Namespace, model: CapabilityModel
) -> None:
    if args.gif is None and args.png is None:
        return
    from swarmatlas.cli.animation import write_animation
    from swarmatlas.render._input import RunTrajectory
    from swarmatlas.render.gif import render_png

    for b in range(runs.types.shape[0]):
        traj = RunTrajectory(runs.positions[b], runs.headings[b], runs.types[b])
        if args.gif is not None:
            write_animation(traj, _numbered(args.gif, start + b, many), args, model=model)
        if args.png is not None:
            render_png(traj, _numbered(args.png, start + b, many), model=model)


def run_json(runs: Any, b: int, genome: np.ndarray, seed: int, steps: int) -> dict[str, Any]:
    """One run's JSON object: as the paper's (``docs/reference/cli.md``) plus ``"model"`` (the
    preset name or the model's JSON) and ``"feature_names"``; ``counts`` has M entries and
    ``features.aware`` 5 (M + 1) numbers, ``features.agnostic`` the whole swarm's last 5."""
    from swarmatlas.capability.resolve import model_ref

    model = runs.model
    aware = runs.features[b]
    return {
        "model": model_ref(model),
        "genome": [float(x) for x in genome],
        "seed": int(seed),
        "steps": int(steps),
        "n_agents": int(model.n_agents),
        "counts": np.bincount(runs.types[b], minlength=model.n_types).tolist(),
        "feature_names": list(feature_names(model.n_types)),
        "features": {"agnostic": aware[-5:].tolist(), "aware": aware.tolist()},
        "final": {
            "positions": runs.positions[b, -1].astype(np.float64).tolist(),
            "headings": runs.headings[b, -1].astype(np.float64).tolist(),
            "types": runs.types[b].tolist(),
        },
    }


def _print(runs: Any, chunk: list, args: argparse.Namespace, model: CapabilityModel) -> None:
    out = sys.stdout
    lines = []
    for b, (genome, seed) in enumerate(chunk):
        if args.json:
            lines.append(json.dumps(run_json(runs, b, genome, seed, args.steps)) + "\n")
            continue
        counts = np.bincount(runs.types[b], minlength=model.n_types)
        aware = runs.features[b]
        lines.append(
            f"{format_model_genome(genome)} seed={seed} model={model.name} "
            f"counts={'+'.join(str(int(c)) for c in counts)}"
            f"\n  agnostic {_fmt(aware[-5:])}\n  aware    {_fmt(aware)}\n"
        )
    out.write("".join(lines))


def feature_names(n_types: int) -> tuple[str, ...]:
    """``5 (M + 1)`` names ``A.speed, ..., all.group_rotation`` (the Python API's for M = 2)."""
    from swarmatlas.capability.model import TYPE_LETTERS
    from swarmatlas.pyapi.run import SWARM_FEATURES

    groups = [*TYPE_LETTERS[:n_types], "all"]
    return tuple(f"{group}.{name}" for group in groups for name in SWARM_FEATURES)


def _fmt(v: np.ndarray) -> str:
    return " ".join(f"{x:+.4f}" for x in v)

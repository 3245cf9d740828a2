"""``robustness(genome, taxonomy, ...)``: the Python entry point (``sa.robustness``).

It computes what the server keeps in its knowledge (:mod:`swarmatlas.sessions.knowledge`): the
representation's gallery scale (the 23 gallery behaviours, seeds 0-4, the paper's run size),
the taxonomy's labelled runs' vectors, the discovery's own run; then runs the grid
(:mod:`swarmatlas.robustness.runs`) and judges it (:mod:`swarmatlas.robustness.judge`).
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.errors import InvalidInputError
from swarmatlas.gallery import gallery
from swarmatlas.genome import validate_genome
from swarmatlas.learning import Scale
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.robustness.conditions import NoiseLevel, RobustnessRequest
from swarmatlas.robustness.judge import gallery_gap, make_judge
from swarmatlas.robustness.report import RobustnessReport, summarise
from swarmatlas.robustness.runs import run_grid
from swarmatlas.workers import tasks

#: Seeds of the gallery reference (as the suggestions' prior).
REFERENCE_SEEDS = tuple(range(5))


@dataclass(frozen=True)
class LabelledRun:
    """A labelled discovery of a taxonomy: its run and label."""

    genome: tuple[float, ...]
    seed: int
    n_agents: int
    steps: int
    label: str


def taxonomy_runs(
    source: str | Path | Mapping[str, Any] | Sequence[LabelledRun],
) -> list[LabelledRun]:
    """The labelled runs of a taxonomy export (a JSON file's path or its parsed payload, the
    ``swarmatlas-taxonomy`` format of ``GET /api/taxonomies/{id}/export``), or runs as given.

    Raises:
        InvalidInputError: not a taxonomy export, or a discovery that is not a valid run.
    """
    if isinstance(source, str | Path):
        path = Path(source)
        try:
            source = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise InvalidInputError(
                f"taxonomy: cannot read {str(path)!r}: {exc}", field="taxonomy"
            ) from None
    if not isinstance(source, Mapping):
        return [r if isinstance(r, LabelledRun) else LabelledRun(*r) for r in source]
    if source.get("format") != "swarmatlas-taxonomy" or not isinstance(
        source.get("discoveries"), list
    ):
        raise InvalidInputError(
            "taxonomy must be a swarmatlas-taxonomy export (JSON)", field="taxonomy"
        )
    runs = []
    for i, rec in enumerate(source["discoveries"]):
        try:
            genome = tuple(float(x) for x in validate_genome(rec["genome"]))
            run = LabelledRun(
                genome,
                int(rec["seed"]),
                int(rec["n_agents"]),
                int(rec["steps"]),
                str(rec.get("label") or ""),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InvalidInputError(
                f"taxonomy: discoveries[{i}]: {exc}", field="taxonomy"
            ) from None
        runs.append(run)
    return [r for r in runs if r.label]


def gallery_taxonomy(seeds: Sequence[int] = (0,)) -> list[LabelledRun]:
    """The 23 gallery behaviours as a taxonomy (each behaviour's name its label, one run per
    seed, the paper's run size): the benchmark judges against it."""
    return [
        LabelledRun(tuple(b.genome), int(s), PAPER.n_agents, PAPER.steps, b.name)
        for b in gallery()
        for s in seeds
    ]


def vectors_of(
    runs: Sequence[tuple[Sequence[float], int, int, int]],
    representation: str,
    *,
    pool: Any = None,
    weights: WeightFiles = DEFAULT_WEIGHTS,
) -> np.ndarray:
    """``(R, D)`` nominal vectors of (genome, seed, n_agents, steps) runs, grouped by run size."""
    out: list[np.ndarray | None] = [None] * len(runs)
    groups: dict[tuple[int, int], list[int]] = {}
    for i, (_, _, n, t) in enumerate(runs):
        groups.setdefault((int(n), int(t)), []).append(i)
    for (n, t), idx in groups.items():
        g = np.asarray([runs[i][0] for i in idx], dtype=np.float64)
        s = np.asarray([runs[i][1] for i in idx], dtype=np.int64)
        if pool is not None:
            v = pool.evaluate(g, s, representation, n_agents=n, steps=t)
        else:
            v = tasks.evaluate(g, s, representation, n, t, weights=weights)
        for j, i in enumerate(idx):
            out[i] = np.asarray(v[j], dtype=np.float64)
    return np.stack([v for v in out if v is not None])


def gallery_reference(
    representation: str, *, pool: Any = None, weights: WeightFiles = DEFAULT_WEIGHTS
) -> tuple[Scale, float]:
    """The representation's gallery scale and the fallback's threshold (``judge.gallery_gap``)."""
    ref = [(b.genome, s, PAPER.n_agents, PAPER.steps) for b in gallery() for s in REFERENCE_SEEDS]
    v = vectors_of(ref, representation, pool=pool, weights=weights)
    names = [b.name for b in gallery() for _ in REFERENCE_SEEDS]
    scale = Scale.of(v)
    return scale, gallery_gap(scale, v, names)


def _with_grid(request: RobustnessRequest, grid: dict[str, Any]) -> RobustnessRequest:
    """``request`` with the fields of ``grid`` replaced (noise levels as NoiseLevel or pairs)."""
    unknown = set(grid) - {"seeds", "sizes", "noise", "gain_spreads", "delays"}
    if unknown:
        raise InvalidInputError(f"unknown grid fields {sorted(unknown)}", field=sorted(unknown)[0])
    fields = {k: tuple(v) for k, v in grid.items()}
    if "noise" in fields:
        fields["noise"] = tuple(
            n if isinstance(n, NoiseLevel) else NoiseLevel(*n) for n in fields["noise"]
        )
    return replace(request, **fields) if fields else request


def robustness(
    genome: Sequence[float] | np.ndarray,
    taxonomy: str | Path | Mapping[str, Any] | Sequence[LabelledRun],
    *,
    label: str | None = None,
    seed: int = 0,
    n_agents: int = PAPER.n_agents,
    steps: int = PAPER.steps,
    representation: str = PAPER.representation,
    request: RobustnessRequest | None = None,
    pool: Any = None,
    weights: WeightFiles = DEFAULT_WEIGHTS,
    **grid: Any,
) -> RobustnessReport:
    """Will this behaviour survive? Re-run ``genome (9,)`` over a grid of conditions.

    Args:
        genome: the discovery's 9 genes; seed, n_agents, steps: its own (nominal) run.
        taxonomy: the taxonomy that judges (an export file, its payload, or labelled runs);
            label: the discovery's label in it (None: the label its model gives the own run).
        representation: the discovery's representation (the judge's space).
        request: the grid (default :class:`RobustnessRequest()`: seeds 0-9, N = 12, 24, 48,
            noise 0 and 5 %, gain spread 0 and 0.1, delay 0 and 2 ticks).
        pool: an evaluation pool to run on (None: this process, all cores).
        **grid: fields of the request to change instead (``seeds=range(20), sizes=(12, 24),
            noise=[(0.0, 0.1)], gain_spreads=(0.2,), delays=(0, 5)``).

    Returns:
        a :class:`RobustnessReport`; ``report.results[c].share`` of ``request.conditions[c]``.
    """
    t0 = time.perf_counter()
    g = validate_genome(genome)
    request = _with_grid(request or RobustnessRequest(), grid)
    runs = taxonomy_runs(taxonomy)
    scale, gap = gallery_reference(representation, pool=pool, weights=weights)
    own = (tuple(g), int(seed), int(n_agents), int(steps))
    found = vectors_of(
        [*[(r.genome, r.seed, r.n_agents, r.steps) for r in runs], own],
        representation,
        pool=pool,
        weights=weights,
    )
    examples, nominal = found[:-1], found[-1]
    labels = [r.label for r in runs]
    if label and label not in labels:  # the discovery itself is a labelled example
        examples, labels = np.vstack([examples, nominal[None, :]]), [*labels, label]
    judge = make_judge(
        scale=scale, vectors=examples, labels=labels, nominal=nominal, label=label, gap=gap
    )
    vectors = run_grid(
        g, request, steps=steps, representation=representation, pool=pool, weights=weights
    )
    disc = {
        "id": None,
        "genome": g.tolist(),
        "seed": int(seed),
        "n_agents": int(n_agents),
        "steps": int(steps),
        "label": label or "",
    }
    return summarise(
        judge,
        request,
        vectors,
        discovery=disc,
        representation=representation,
        seconds=time.perf_counter() - t0,
    )

"""Human labels for the second training stage, read from a SwarmAtlas taxonomy export.

The export (``GET /api/taxonomies/{id}/export`` JSON, see :mod:`swarmatlas.store.exchange`) holds
``{"format": "swarmatlas-taxonomy", "discoveries": [{"label", "genome", "seed", "n_agents",
"steps", ...}, ...]}``. Every labelled discovery is re-simulated from its (genome, seed,
n_agents, steps) and captured, so the images are exactly what the embedding sees in a search.
No PyTorch needed.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.genome import GenomeError, validate_genome

EXPORT_FORMAT = "swarmatlas-taxonomy"


class LabelsError(ValueError):
    """An export that cannot be used; the message names the discovery and field."""


@dataclass(frozen=True)
class LabelledRun:
    """One labelled discovery: what to simulate and its label."""

    label: str
    genome: tuple[float, ...]
    seed: int
    n_agents: int
    steps: int


def parse_export(payload: dict[str, Any]) -> list[LabelledRun]:
    """The labelled discoveries of an export (unlabelled ones are skipped)."""
    if not isinstance(payload, dict) or payload.get("format") != EXPORT_FORMAT:
        raise LabelsError(f"labels: not a SwarmAtlas taxonomy export (format {EXPORT_FORMAT!r})")
    rows = payload.get("discoveries")
    if not isinstance(rows, list):
        raise LabelsError("labels: the export has no 'discoveries' list")
    out = []
    for i, row in enumerate(rows):
        label = str(row.get("label") or "").strip() if isinstance(row, dict) else ""
        if not label:
            continue
        try:
            genome = validate_genome(row["genome"])
            seed, n_agents, steps = int(row["seed"]), int(row["n_agents"]), int(row["steps"])
        except (KeyError, TypeError, ValueError, GenomeError) as exc:
            raise LabelsError(f"labels: discovery {i} ({label!r}): {exc}") from None
        out.append(LabelledRun(label, tuple(float(x) for x in genome), seed, n_agents, steps))
    return out


def read_export(path: str | os.PathLike[str]) -> list[LabelledRun]:
    p = Path(path)
    try:
        payload = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise LabelsError(f"labels: no such file {p}") from None
    except json.JSONDecodeError as exc:
        raise LabelsError(f"labels: {p} is not valid JSON: {exc.msg}") from None
    return parse_export(payload)


def labelled_captures(runs: list[LabelledRun]) -> tuple[np.ndarray, list[str]]:
    """Simulate and capture every run: ``(M, 50, 50) uint8`` grey captures and their labels."""
    from swarmatlas.render.capture import capture_grey
    from swarmatlas.sim.simulate import simulate

    images = [
        capture_grey(
            simulate(
                r.genome, r.seed, n_agents=r.n_agents, steps=r.steps, trajectory=True
            ).trajectory
        )
        for r in runs
    ]
    if not images:
        return np.zeros((0, 50, 50), dtype=np.uint8), []
    return np.stack(images), [r.label for r in runs]

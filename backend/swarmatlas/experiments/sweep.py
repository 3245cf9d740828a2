"""The automated sweep: runs, clusterings and renders of every taxonomy, resumable.

Every step writes its result atomically and is skipped when the result exists, so an
interrupted sweep continues where it stopped and a finished one re-runs in seconds:

1. each run (novelty search or random archive) is resumed from its run folder
   (:mod:`swarmatlas.search.runs`, which is byte-deterministic);
2. each (run, method) clustering is written to ``taxonomies/.../<method>.json``;
3. each representative is rendered into ``renders/<key>.gif|png`` (skipped when present).

:mod:`swarmatlas.experiments.driver` runs these steps for every run at once on a pool; sessions
for the browser are created afterwards by :mod:`swarmatlas.experiments.sessions`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.experiments.plan import FORMAT, PlanError, RunSpec, SweepConfig
from swarmatlas.search.archive import Archive

Evaluate = Callable[[np.ndarray, np.ndarray, str], np.ndarray]

SWEEP_FILE = "sweep.json"


@dataclass
class SweepTimes:
    """Wall seconds per run slug, per clustering (submitted to done) and of the renders (first
    submitted to last done); runs overlap, so these do not add up to the sweep's wall time."""

    runs: dict[str, float] = field(default_factory=dict)
    clustering: dict[str, float] = field(default_factory=dict)
    renders: float = 0.0
    rendered: int = 0

    def to_json(self) -> dict[str, Any]:
        return {
            "runs": self.runs,
            "clustering": self.clustering,
            "renders": self.renders,
            "rendered": self.rendered,
        }


def write_json(path: Path, data: Any) -> None:
    """Write JSON atomically (temp file + rename), so a crash never leaves half a file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n", "utf-8")
    os.replace(tmp, path)


def prepare(root: str | os.PathLike[str], config: SweepConfig) -> Path:
    """Create the results folder or check that it holds a sweep with the same settings."""
    out = Path(root)
    path = out / SWEEP_FILE
    settings = config.to_dict()
    wanted = {"format": FORMAT, "config": settings}
    if path.exists():
        saved = json.loads(path.read_text("utf-8"))
        if saved != wanted:
            old = saved.get("config", {}) if isinstance(saved, dict) else {}
            diff = ", ".join(k for k in settings if old.get(k) != settings[k]) or "format"
            raise PlanError(
                f"{out} holds a sweep with other settings (differs in: {diff}); "
                "use another --out or the same settings"
            )
        return out
    write_json(path, wanted)
    return out


def run_archive(
    spec: RunSpec,
    config: SweepConfig,
    root: Path,
    evaluate: Evaluate,
    *,
    on_block: Callable[[int], None] | None = None,
) -> Archive:
    """Run or resume one archive into its folder; ``on_block(len(archive))`` after each block.

    ``evaluate`` evaluates genomes of ``config.model`` (the driver binds the model to it)."""
    from swarmatlas.search.novelty import NoveltyConfig
    from swarmatlas.search.runs import novelty_meta, random_meta, run_novelty, run_random

    folder = spec.folder(root)
    model = config.model
    extra: dict[str, Any] = {} if model.is_paper else {"model": model}  # paper: as before
    ncfg = NoveltyConfig(
        population=config.population,
        generations=config.generations,
        representation=spec.representation,
        n_agents=config.n_agents,
        steps=config.steps,
        **extra,
    )
    if spec.source == "novelty":
        meta = novelty_meta(ncfg, spec.seed)
    else:
        meta = random_meta(
            spec.seed, config.samples, spec.representation, config.n_agents, config.steps, model
        )
    finished = _finished_archive(folder, meta, config.run_size(spec.source))
    if finished is not None:
        return finished
    if spec.source == "novelty":
        search = run_novelty(
            ncfg,
            spec.seed,
            folder,
            evaluate,
            resume=True,
            on_generation=None if on_block is None else (lambda s: on_block(len(s.archive))),
        )
        return search.archive
    rsearch = run_random(
        spec.seed,
        config.samples,
        spec.representation,
        folder,
        evaluate,
        n_agents=config.n_agents,
        steps=config.steps,
        resume=True,
        on_block=None if on_block is None else (lambda s: on_block(len(s.archive))),
        model=model,
    )
    return rsearch.archive


def _finished_archive(folder: Path, meta: dict[str, Any], size: int) -> Archive | None:
    """The archive of a complete run with exactly these settings, else None (resume instead)."""
    from swarmatlas.search.runs import RunError, read_archive, read_meta

    try:
        if read_meta(folder) != meta:
            return None  # run_* will explain the difference
        archive = read_archive(folder)
    except (RunError, ValueError):
        return None
    return archive if len(archive) == size else None


def taxonomy_json(
    spec: RunSpec, config: SweepConfig, archive: Archive, method: str
) -> dict[str, Any]:
    """Cluster one archive with one method: the taxonomy's JSON (a pure task for a worker)."""
    from swarmatlas.clustering import taxonomy

    clustering, members = taxonomy(archive, method, k=config.k, seed=spec.seed)
    return {
        "key": spec.key(method),
        "representation": spec.representation,
        "source": spec.source,
        "method": method,
        "seed": spec.seed,
        "k": config.k,
        "archive_size": len(archive),
        "labels": [int(x) for x in clustering.labels],
        "representatives": [m.to_json() for m in members],
    }


def saved_taxonomy(spec: RunSpec, root: Path, method: str) -> dict[str, Any] | None:
    """The taxonomy a finished clustering wrote, or None."""
    path = spec.taxonomy_path(root, method)
    if not path.exists():
        return None
    data: dict[str, Any] = json.loads(path.read_text("utf-8"))
    return data


def cluster_run(
    spec: RunSpec, config: SweepConfig, root: Path, archive: Archive, method: str
) -> dict[str, Any]:
    """Cluster one archive with one method here (or read the saved result); returns its JSON."""
    data = saved_taxonomy(spec, root, method)
    if data is None:
        data = taxonomy_json(spec, config, archive, method)
        write_json(spec.taxonomy_path(root, method), data)
    return data


def total_simulations(config: SweepConfig) -> int:
    return sum(config.run_size(s.source) for s in config.runs())

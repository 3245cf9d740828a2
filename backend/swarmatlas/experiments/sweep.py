"""The automated sweep: runs, clusterings and renders of every taxonomy, resumable.

Every step writes its result atomically and is skipped when the result exists, so an
interrupted sweep continues where it stopped and a finished one re-runs in seconds:

1. each run (novelty search or random archive) is resumed from its run folder
   (:mod:`swarmatlas.search.runs`, which is byte-deterministic);
2. each (run, method) clustering is written to ``taxonomies/.../<method>.json``;
3. each representative is rendered into ``renders/<key>.gif|png`` (skipped when present).

Sessions for the browser are created afterwards by :mod:`swarmatlas.experiments.sessions`.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.experiments.plan import FORMAT, PlanError, RunSpec, SweepConfig
from swarmatlas.search.archive import Archive

Evaluate = Callable[[np.ndarray, np.ndarray, str], np.ndarray]
Render = Callable[..., Any]  # (genome, seed, *, gif_path, png_path, size, frame_every) -> Future
Progress = Callable[[str, int], None]  # (what is running, simulations finished so far)

SWEEP_FILE = "sweep.json"


@dataclass
class SweepTimes:
    """Wall seconds per run slug, per clustering and for renders (for the benchmark)."""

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
    """Run or resume one archive into its folder; ``on_block(len(archive))`` after each block."""
    from swarmatlas.search.novelty import NoveltyConfig
    from swarmatlas.search.runs import novelty_meta, random_meta, run_novelty, run_random

    folder = spec.folder(root)
    ncfg = NoveltyConfig(
        population=config.population,
        generations=config.generations,
        representation=spec.representation,
        n_agents=config.n_agents,
        steps=config.steps,
    )
    if spec.source == "novelty":
        meta = novelty_meta(ncfg, spec.seed)
    else:
        meta = random_meta(
            spec.seed, config.samples, spec.representation, config.n_agents, config.steps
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


def cluster_run(
    spec: RunSpec, config: SweepConfig, root: Path, archive: Archive, method: str
) -> dict[str, Any]:
    """Cluster one archive with one method (or read the saved result); returns its JSON."""
    from swarmatlas.clustering import taxonomy

    path = spec.taxonomy_path(root, method)
    if path.exists():
        data: dict[str, Any] = json.loads(path.read_text("utf-8"))
        return data
    clustering, members = taxonomy(archive, method, k=config.k, seed=spec.seed)
    data = {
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
    write_json(path, data)
    return data


def render_representatives(
    taxonomy: dict[str, Any], config: SweepConfig, renders_dir: Path, submit_render: Render
) -> int:
    """Render every representative not yet on disk; returns how many were rendered.

    ``submit_render(genome, seed, *, gif_path, png_path, size, frame_every)`` returns a
    ``concurrent.futures.Future`` (a pool's ``submit_render``), so a process pool renders in
    parallel.
    """
    from swarmatlas.sessions.renders import render_key

    renders_dir.mkdir(parents=True, exist_ok=True)
    settings = config.render_settings()
    pending: dict[str, tuple[Any, Path, Path]] = {}
    for member in taxonomy["representatives"]:
        key = render_key(member["genome"], member["seed"], config.n_agents, config.steps, settings)
        gif, png = renders_dir / f"{key}.gif", renders_dir / f"{key}.png"
        if key in pending or (gif.is_file() and png.is_file()):
            continue
        tmp_gif, tmp_png = renders_dir / f".{key}.tmp.gif", renders_dir / f".{key}.tmp.png"
        fut = submit_render(
            np.asarray(member["genome"]),
            int(member["seed"]),
            gif_path=str(tmp_gif),
            png_path=str(tmp_png),
            **settings,
        )
        pending[key] = (fut, tmp_gif, tmp_png)
    for key, (fut, tmp_gif, tmp_png) in pending.items():
        fut.result()
        os.replace(tmp_png, renders_dir / f"{key}.png")
        os.replace(tmp_gif, renders_dir / f"{key}.gif")  # the GIF last: exists() tests both
    return len(pending)


def run_sweep(
    root: str | os.PathLike[str],
    config: SweepConfig,
    evaluate: Evaluate,
    render: Render | None,
    *,
    renders_dir: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
) -> tuple[list[dict[str, Any]], SweepTimes]:
    """Run the whole sweep (resuming); returns every taxonomy's JSON and the timings.

    Args:
        evaluate: ``(genomes (P, 9), seeds (P,), representation) -> (P, D)``, e.g. a pool's.
        render: a pool's ``submit_render``, or None to skip renders.
        renders_dir: where renders go (default ``<root>/renders``); pass the server's
            ``<data-dir>/renders`` so sessions find them.
        progress: called with (run slug, total simulations finished in the sweep).
    """
    out = prepare(root, config)
    rdir = Path(renders_dir) if renders_dir is not None else out / "renders"
    times = SweepTimes()
    taxonomies: list[dict[str, Any]] = []
    finished = 0
    for spec in config.runs():
        size = config.run_size(spec.source)
        base = finished
        start = time.perf_counter()
        on_block = None if progress is None else _forward_progress(progress, spec.slug, base)
        archive = run_archive(spec, config, out, evaluate, on_block=on_block)
        times.runs[spec.slug] = round(time.perf_counter() - start, 3)
        finished = base + size
        if progress is not None:
            progress(spec.slug, finished)
        for method in config.methods:
            start = time.perf_counter()
            taxonomies.append(cluster_run(spec, config, out, archive, method))
            times.clustering[spec.key(method)] = round(time.perf_counter() - start, 3)
    if render is not None:
        start = time.perf_counter()
        for tax in taxonomies:
            times.rendered += render_representatives(tax, config, rdir, render)
        times.renders = round(time.perf_counter() - start, 3)
    return taxonomies, times


def _forward_progress(progress: Progress, slug: str, base: int) -> Callable[[int], None]:
    return lambda n: progress(slug, base + n)


def total_simulations(config: SweepConfig) -> int:
    return sum(config.run_size(s.source) for s in config.runs())

"""Run folders: a whole novelty search or random archive written to disk, resumable.

A run folder holds:

- ``meta.json``: ``{"format": 1, "kind": "novelty"|"random", "seed": int, "config": {...}}``
  (for random runs ``config`` is ``{"samples", "representation", "n_agents", "steps"}``, and
  ``"model"`` (its reference) for a capability model other than the paper's);
- ``archive.jsonl``: every evaluation in evaluation order (see :mod:`swarmatlas.search.archive`),
  appended after each finished generation (novelty) or block of 100 (random);
- ``top3.jsonl`` (novelty only): one ``{"generation": g, "members": [3 archive objects]}`` per
  generation.

Nothing in these files depends on the time or the machine, so the same command with the same
seed writes the same bytes; a run interrupted at any point resumes to the same bytes.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import model_ref
from swarmatlas.representations.registry import check_name
from swarmatlas.search.archive import Archive
from swarmatlas.search.novelty import NoveltyConfig, NoveltySearch, SearchError, check_seed
from swarmatlas.search.random_archive import RandomSearch

META = "meta.json"
ARCHIVE = "archive.jsonl"
TOP3 = "top3.jsonl"
FORMAT = 1

Evaluate = Callable[[np.ndarray, np.ndarray, str], np.ndarray]


class RunError(ValueError):
    """A run folder that cannot be written or resumed as asked."""


def read_meta(run: str | os.PathLike[str]) -> dict[str, Any]:
    path = Path(run) / META
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RunError(f"{path} not found: {run} is not a SwarmAtlas run folder") from None
    except json.JSONDecodeError as exc:
        raise RunError(f"{path} is not valid JSON: {exc.msg}") from None
    if not isinstance(meta, dict) or meta.get("kind") not in ("novelty", "random"):
        raise RunError(f"{path}: 'kind' must be 'novelty' or 'random'")
    return meta


def read_archive(run: str | os.PathLike[str]) -> Archive:
    """Load ``archive.jsonl``, ignoring a last line cut short by a crash (no final newline)."""
    path = Path(run) / ARCHIVE
    if not path.exists():
        raise RunError(f"{path} not found")
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    if lines and lines[-1]:
        lines = lines[:-1]  # a partial line: the write of its generation never finished
    return Archive.from_json_lines(lines, source=str(path))


def _write_meta(run: Path, meta: dict[str, Any]) -> None:
    (run / META).write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n", encoding="utf-8")


def _differences(saved: dict[str, Any], wanted: dict[str, Any]) -> str:
    out = [
        f"{k}: {saved.get(k)!r} there, {wanted.get(k)!r} asked"
        for k in sorted(set(saved) | set(wanted))
        if k != "config" and saved.get(k) != wanted.get(k)
    ]
    sc, wc = saved.get("config") or {}, wanted.get("config") or {}
    out += [
        f"{k}: {sc.get(k)!r} there, {wc.get(k)!r} asked"
        for k in sorted(set(sc) | set(wc))
        if sc.get(k) != wc.get(k)
    ]
    return "; ".join(out)


def _prepare(run: Path, meta: dict[str, Any], resume: bool) -> Archive | None:
    """Create the folder, or check a resumable one; returns the saved archive when resuming."""
    if (run / ARCHIVE).exists() or (run / META).exists():
        if not resume:
            raise RunError(f"{run} already holds a run; pass resume to continue it, or another out")
        saved = read_meta(run)
        if saved != meta:
            raise RunError(f"{run} was started with other settings ({_differences(saved, meta)})")
        return read_archive(run) if (run / ARCHIVE).exists() else Archive()
    run.mkdir(parents=True, exist_ok=True)
    _write_meta(run, meta)
    return None


def novelty_meta(config: NoveltyConfig, seed: int) -> dict[str, Any]:
    return {"format": FORMAT, "kind": "novelty", "seed": seed, "config": config.to_dict()}


def run_novelty(
    config: NoveltyConfig,
    seed: int,
    out: str | os.PathLike[str],
    evaluate: Evaluate,
    *,
    resume: bool = False,
    on_generation: Callable[[NoveltySearch], None] | None = None,
) -> NoveltySearch:
    """Run (or resume) a novelty search into the folder ``out``.

    Args:
        evaluate: ``(genomes (P, L), seeds (P,), representation) -> (P, D)``, e.g. a pool's
            ``evaluate``, evaluating under ``config.model`` (bind it: a pool's ``evaluate``
            with ``model=config.model``).
        on_generation: called after each generation is written (progress bars).
    """
    seed = check_seed(seed)
    run = Path(out)
    saved = _prepare(run, novelty_meta(config, seed), resume)
    if saved is None:
        search = NoveltySearch(config, seed)
    else:
        try:
            search = NoveltySearch.from_archive(config, seed, saved, drop_incomplete=True)
        except SearchError as exc:
            raise RunError(f"cannot resume {run}: {exc}") from None
    # Rewrite both files from the (possibly truncated) state, then append per generation.
    search.archive.save(run / ARCHIVE)
    with open(run / TOP3, "w", encoding="utf-8", newline="\n") as fh:
        for report in search.reports:
            fh.write(json.dumps(report.top_json(), allow_nan=False) + "\n")
    if on_generation is not None and search.generation:
        on_generation(search)
    while not search.done:
        genomes, seeds = search.ask()
        start = len(search.archive)
        report = search.tell(evaluate(genomes, seeds, config.representation))
        search.archive.append_to_file(run / ARCHIVE, start)
        with open(run / TOP3, "a", encoding="utf-8", newline="\n") as fh:
            fh.write(json.dumps(report.top_json(), allow_nan=False) + "\n")
        if on_generation is not None:
            on_generation(search)
    return search


def random_meta(
    seed: int,
    samples: int,
    representation: str,
    n_agents: int,
    steps: int,
    model: CapabilityModel = PAPER_MODEL,
) -> dict[str, Any]:
    config: dict[str, Any] = {
        "samples": samples,
        "representation": representation,
        "n_agents": n_agents,
        "steps": steps,
    }
    if not model.is_paper:  # the paper's meta keeps its bytes
        config["model"] = model_ref(model)
    return {"format": FORMAT, "kind": "random", "seed": seed, "config": config}


def run_random(
    seed: int,
    samples: int,
    representation: str,
    out: str | os.PathLike[str],
    evaluate: Evaluate,
    *,
    n_agents: int,
    steps: int,
    resume: bool = False,
    on_block: Callable[[RandomSearch], None] | None = None,
    model: CapabilityModel = PAPER_MODEL,
) -> RandomSearch:
    """Build (or resume) a random archive of ``samples`` evaluations into the folder ``out``
    (genomes of ``model``; ``evaluate`` evaluates under it, as in :func:`run_novelty`)."""
    # validate everything before touching the disk; the evaluations build it (with the
    # caller's weights files), and the CLI builds it first
    check_name(representation)
    search = RandomSearch(seed, samples, model=model)
    run = Path(out)
    meta = random_meta(seed, samples, representation, n_agents, steps, model)
    saved = _prepare(run, meta, resume)
    if saved is not None:
        try:
            search = RandomSearch.from_archive(
                seed, samples, saved, drop_incomplete=True, model=model
            )
        except SearchError as exc:
            raise RunError(f"cannot resume {run}: {exc}") from None
    search.archive.save(run / ARCHIVE)
    if on_block is not None and len(search.archive):
        on_block(search)
    while not search.done:
        genomes, seeds = search.ask()
        start = len(search.archive)
        search.tell(evaluate(genomes, seeds, representation))
        search.archive.append_to_file(run / ARCHIVE, start)
        if on_block is not None:
            on_block(search)
    return search

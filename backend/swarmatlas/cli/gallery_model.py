"""``swarmatlas gallery --model NAME``: the behaviours found under a model other than the paper's.

The behaviours come from :func:`swarmatlas.gallery.model_gallery` (the galleries shipped as
``data/gallery-<model>.json``). A model without a gallery of its own is an error naming the
models that have one (exit 2): an empty contact sheet is never passed off as a gallery. Each
behaviour is simulated under its model (on its own seed unless ``--seed`` is given) and drawn in
the model's colours with its legend.
"""

from __future__ import annotations

import argparse
import html
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swarmatlas.cli.common import fail

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel


class NoGalleryError(LookupError):
    """The model has no gallery; the message says which models have one."""


def model_behaviours(model: CapabilityModel) -> tuple[Any, ...]:
    """The gallery entries of ``model`` (objects with slug, name, description, genome, seed).

    Raises:
        NoGalleryError: no gallery for this model (a user's JSON model never has one).
    """
    from swarmatlas.capability.resolve import preset_name

    name = preset_name(model)
    import swarmatlas.gallery as galleries

    # the galleries of other models live beside the paper's (data/gallery-<model>.json)
    model_gallery = getattr(galleries, "model_gallery", None)
    if name is None or model_gallery is None:
        who = f"the model {model.name!r}" if name is None else f"the preset {name!r}"
        raise NoGalleryError(f"{who} has no gallery; the paper's is the default gallery")
    try:
        entries = tuple(model_gallery(name))
    except KeyError as exc:
        raise NoGalleryError(str(exc.args[0]) if exc.args else str(exc)) from None
    if not entries:
        raise NoGalleryError(f"the preset {name!r} has no gallery behaviours")
    return entries


def run_model_gallery(args: argparse.Namespace, model: CapabilityModel) -> int:
    """Render ``model``'s gallery into ``args.out`` (GIF/video + PNG each, gallery.json, index)."""
    from swarmatlas.cli.animation import write_animation
    from swarmatlas.render._input import RunTrajectory
    from swarmatlas.render.gif import render_png
    from swarmatlas.sim.models import simulate_model

    try:
        behaviours = model_behaviours(model)
    except NoGalleryError as exc:
        return fail(f"--model: {exc}")
    pairs = [(b, s) for b in behaviours for s in (args.seed if args.seed is not None else [b.seed])]
    genomes = np.array([model.validate_genome(b.genome) for b, _ in pairs])
    seeds = np.array([s for _, s in pairs], dtype=np.int64)
    runs = simulate_model(genomes, seeds, model=model, steps=args.steps, trajectory=True)
    assert runs.positions is not None and runs.headings is not None
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    entries = []
    for k, (b, seed) in enumerate(pairs):
        stem = f"{b.slug}-s{seed}"
        traj = RunTrajectory(runs.positions[k], runs.headings[k], runs.types[k])
        write_animation(traj, out / f"{stem}.{args.format}", args, model=model)
        render_png(traj, out / f"{stem}.png", size=args.size, model=model)
        entries.append(_entry(b, int(seed), genomes[k], runs, k, model, stem, args.format))
    (out / "gallery.json").write_text(json.dumps(entries, indent=1))
    (out / "index.html").write_text(_index_html(entries, args.steps, model))
    print(f"rendered {len(entries)} behaviours of {model.name} into {out}/index.html")
    return 0


def _entry(
    b: Any, seed: int, genome: np.ndarray, runs: Any, k: int, model: Any, stem: str, fmt: str
) -> dict[str, Any]:
    from swarmatlas.capability.resolve import model_ref

    return {
        "model": model_ref(model),
        "slug": b.slug,
        "name": b.name,
        "description": b.description,
        "seed": seed,
        "genome": [float(x) for x in genome],
        "counts": np.bincount(runs.types[k], minlength=model.n_types).tolist(),
        fmt: f"{stem}.{fmt}",
        "png": f"{stem}.png",
        "aware": [round(float(x), 5) for x in runs.features[k]],
    }


def _index_html(entries: list[dict], steps: int, model: Any) -> str:
    from swarmatlas.capability.model import TYPE_LETTERS
    from swarmatlas.capability.resolve import type_colours
    from swarmatlas.cli.gallery import picture_html

    letters = TYPE_LETTERS[: model.n_types]
    key = ", ".join(
        f'<span style="color:{c}">&#9632;</span> type {t}'
        for t, c in zip(letters, type_colours(model), strict=True)
    )
    cards = []
    for e in entries:
        split = " + ".join(f"{n} {t}" for n, t in zip(e["counts"], letters, strict=True))
        genome = ", ".join(f"{x:.4g}" for x in e["genome"])
        cards.append(
            f"<figure>{picture_html(e)}"
            f"<figcaption><b>{html.escape(e['name'])}</b> <small>seed {e['seed']}, "
            f"{split}</small><br><code>[{genome}]</code>"
            f"<p>{html.escape(e['description'])}</p></figcaption></figure>"
        )
    name = html.escape(model.name)
    return (
        f"<!doctype html><meta charset=utf-8><title>SwarmAtlas gallery: {name}</title>"
        "<style>body{font:14px system-ui,sans-serif;margin:20px;background:#fafafa}"
        "main{display:grid;grid-template-columns:repeat(auto-fill,minmax(320px,1fr));gap:16px}"
        "figure{margin:0;background:#fff;padding:10px;border-radius:8px;"
        "box-shadow:0 1px 3px #0002}figcaption p{margin:4px 0;color:#444}"
        "code{font-size:12px}</style>"
        f"<h1>Behaviours of the {name} model</h1><p>{steps} ticks, {model.n_agents} agents; "
        f"{key}.</p><main>{''.join(cards)}</main>"
    )

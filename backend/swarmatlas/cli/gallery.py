"""``swarmatlas gallery``: render the paper's 23 behaviours with an index.html contact sheet;
``--model NAME``: the behaviours found under another capability model (``cli/gallery_model``)."""

from __future__ import annotations

import argparse
import html
import json
from pathlib import Path

from swarmatlas.cli.animation import add_animation_options, animation_check, write_animation
from swarmatlas.cli.common import fail, parse_seeds, positive_int, render_default
from swarmatlas.cli.model_args import add_model_option, model_from_args
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import DEFAULT_STEPS, MAX_STEPS, format_genome


def add_gallery_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "gallery",
        help="render the paper's 23 behaviours (GIF + PNG each) with an index.html",
        description="Simulate each of the paper's 23 appendix genomes and render it.",
    )
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument(
        "--seed",
        type=parse_seeds,
        default=None,
        metavar="0[,1,...]",
        help="seeds to render each behaviour with (default 0; with --model each behaviour's "
        "own seed)",
    )
    add_model_option(p, "whose gallery to render")
    p.add_argument("--steps", type=positive_int("--steps", 1, MAX_STEPS), default=DEFAULT_STEPS)
    p.add_argument(
        "--size",
        type=positive_int("--size", 50, 1000),
        default=render_default("render_size"),
        help="picture size in pixels (default: %(default)s)",
    )
    add_animation_options(p, size=False)
    p.set_defaults(func=run_gallery)


def run_gallery(args: argparse.Namespace) -> int:
    from swarmatlas.gallery import gallery
    from swarmatlas.render.gif import render_png
    from swarmatlas.sim.simulate import simulate_batch

    if (problem := animation_check(args)) is not None:
        return fail(problem)
    try:
        model = model_from_args(args)
    except InvalidInputError as exc:
        return fail(str(exc))
    if not model.is_paper:
        from swarmatlas.cli.gallery_model import run_model_gallery

        return run_model_gallery(args, model)
    args.seed = [0] if args.seed is None else args.seed
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    behaviours = gallery()
    genomes = [b.genome for b in behaviours for _ in args.seed]
    seeds = [s for _ in behaviours for s in args.seed]
    batch = simulate_batch(genomes, seeds, steps=args.steps, trajectory=True)
    assert batch.trajectories is not None
    entries = []
    for k, (genome, seed) in enumerate(zip(genomes, seeds, strict=True)):
        b = behaviours[k // len(args.seed)]
        stem = f"{b.slug}-s{seed}"
        traj = batch.trajectories[k]
        write_animation(traj, out / f"{stem}.{args.format}", args)
        render_png(traj, out / f"{stem}.png", size=args.size)
        entries.append(
            {
                "slug": b.slug,
                "name": b.name,
                "description": b.description,
                "seed": seed,
                "genome": list(genome),
                "counts": [int(c) for c in batch.counts[k]],
                args.format: f"{stem}.{args.format}",
                "png": f"{stem}.png",
                "aware": [round(float(x), 5) for x in batch.aware[k]],
            }
        )
    (out / "gallery.json").write_text(json.dumps(entries, indent=1))
    (out / "index.html").write_text(_index_html(entries, args.steps))
    print(f"rendered {len(entries)} behaviours into {out}/index.html")
    return 0


def picture_html(e: dict) -> str:
    """The entry's animation: an ``<img>`` of its GIF, or a looping ``<video>``."""
    return (
        f'<img src="{e["gif"]}" width="300" height="300" alt="{html.escape(e["name"])}">'
        if "gif" in e
        else f'<video src="{e.get("mp4") or e.get("webm")}" width="300" height="300" '
        f'autoplay loop muted playsinline aria-label="{html.escape(e["name"])}"></video>'
    )


def _index_html(entries: list[dict], steps: int) -> str:
    cards = []
    for e in entries:
        picture = picture_html(e)
        cards.append(
            f"<figure>{picture}"
            f"<figcaption><b>{html.escape(e['name'])}</b> <small>seed {e['seed']}, "
            f"{e['counts'][0]} A + {e['counts'][1]} B</small><br>"
            f"<code>{html.escape(format_genome(e['genome']))}</code>"
            f"<p>{html.escape(e['description'])}</p></figcaption></figure>"
        )
    return (
        "<!doctype html><meta charset=utf-8><title>SwarmAtlas gallery</title>"
        "<style>body{font:14px system-ui,sans-serif;margin:20px;background:#fafafa}"
        "main{display:grid;grid-template-columns:repeat(auto-fill,minmax(320px,1fr));gap:16px}"
        "figure{margin:0;background:#fff;padding:10px;border-radius:8px;"
        "box-shadow:0 1px 3px #0002}figcaption p{margin:4px 0;color:#444}"
        "code{font-size:12px}</style>"
        f"<h1>The paper's 23 behaviours</h1><p>{steps} ticks, 24 agents; type A red, type B green."
        f"</p><main>{''.join(cards)}</main>"
    )

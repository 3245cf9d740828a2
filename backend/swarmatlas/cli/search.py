"""CLI subcommands ``search novelty``, ``search random`` and ``cluster``.

``add_search_parser(subparsers)`` and ``add_cluster_parser(subparsers)`` register them on an
argparse subparsers object; each sets ``func=`` to a handler taking the parsed args and
returning an exit code (0 done, 2 bad input, 1 failure).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import (
    add_scheduler_option,
    compute_failed,
    fail,
    make_pool,
    render_default,
    scheduler_choice,
)
from swarmatlas.defaults import PAPER
from swarmatlas.workers.scheduler import WorkerError


def _progress(total: int, initial: int, desc: str, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(
        total=total,
        initial=initial,
        desc=desc,
        unit="gen",
        disable=not enabled,
        file=sys.stderr,
        dynamic_ncols=True,
    )


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--model",
        default="paper",
        metavar="NAME|FILE.json",
        help="capability model: a preset name or a JSON file (default: %(default)s; "
        "see 'docs/models-in-search.md')",
    )
    p.add_argument(
        "--representation",
        default=PAPER.representation,
        help="behaviour representation (default: %(default)s)",
    )
    p.add_argument("--seed", type=int, default=0, help="run seed (default: %(default)s)")
    p.add_argument("--out", required=True, metavar="RUN", help="run folder to write")
    p.add_argument(
        "--agents",
        type=int,
        default=None,
        help=f"swarm size N of the paper's model (default: {PAPER.n_agents}); any other model "
        "fixes its own N",
    )
    p.add_argument(
        "--steps", type=int, default=PAPER.steps, help="ticks per simulation (default: %(default)s)"
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="worker processes; 0 = in-process numba threads (default)",
    )
    add_scheduler_option(p)
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue an interrupted run in RUN (same settings required)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def add_search_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``search novelty`` and ``search random``."""
    search = subparsers.add_parser("search", help="build an archive: novelty search or random")
    sub = search.add_subparsers(dest="search_kind", required=True, metavar="{novelty,random}")

    nov = sub.add_parser("novelty", help="novelty search (paper defaults)")
    _common(nov)
    # every default is the paper's (defaults.PAPER), as the sessions' are
    nov.add_argument("--population", type=int, default=PAPER.population)
    nov.add_argument("--generations", type=int, default=PAPER.generations)
    nov.add_argument(
        "--k", type=int, default=PAPER.novelty_k, help="novelty neighbours (default: %(default)s)"
    )
    nov.add_argument("--crossover-rate", type=float, default=PAPER.crossover_rate)
    nov.add_argument("--mutation-rate", type=float, default=PAPER.mutation_rate)
    nov.add_argument("--tournament-size", type=int, default=PAPER.tournament_size)
    nov.set_defaults(func=run_novelty_command)

    rnd = sub.add_parser("random", help="random archive, uniform over the discrete domain")
    _common(rnd)
    rnd.add_argument("--samples", type=int, default=PAPER.random_samples)
    rnd.set_defaults(func=run_random_command)
    return search


def _model_and_agents(args: argparse.Namespace) -> tuple[Any, int]:
    """The ``--model`` and the N it runs (InvalidInputError naming the option otherwise)."""
    from swarmatlas.capability import load_model
    from swarmatlas.capability.resolve import run_agents
    from swarmatlas.errors import InvalidInputError

    try:
        model = load_model(args.model)
    except InvalidInputError as exc:
        raise InvalidInputError(f"--model: {exc}", field="model") from None
    try:
        return model, run_agents(model, args.agents)
    except InvalidInputError as exc:
        raise InvalidInputError(f"--agents: {exc}", field="n_agents") from None


def _pool(args: argparse.Namespace, model: Any, n_agents: int) -> Any:
    """Local worker processes (``--workers``) or a Dask cluster (``--scheduler``); the pool's N
    is the paper's model's (another model's N travels with each call)."""
    n = n_agents if model.is_paper else PAPER.n_agents
    return make_pool(args.workers or 0, n, args.steps, scheduler_choice(args))


def _evaluate(pool: Any, model: Any) -> Any:
    """``pool.evaluate`` under ``model`` (the paper's: the pool's own call, unchanged)."""
    import functools

    return pool.evaluate if model.is_paper else functools.partial(pool.evaluate, model=model)


def _resume_hint(args: argparse.Namespace) -> str:
    return (
        f"every finished generation is saved in {args.out}: run the same command with "
        "--resume to continue from there"
    )


def run_novelty_command(args: argparse.Namespace) -> int:
    from swarmatlas.search.novelty import NoveltyConfig
    from swarmatlas.search.runs import run_novelty

    try:
        model, n_agents = _model_and_agents(args)
        config = NoveltyConfig(
            population=args.population,
            generations=args.generations,
            k=args.k,
            crossover_rate=args.crossover_rate,
            mutation_rate=args.mutation_rate,
            tournament_size=args.tournament_size,
            representation=args.representation,
            n_agents=n_agents,
            steps=args.steps,
            model=model,
        )
        with _pool(args, model, n_agents) as pool:
            bar = _progress(config.generations, 0, "novelty search", not args.no_progress)

            def tick(search: Any) -> None:
                bar.n = search.generation
                best = float(search.reports[-1].novelty.max())
                bar.set_postfix(evaluations=len(search.archive), best=f"{best:.3g}")
                bar.refresh()

            with bar:
                run_novelty(
                    config,
                    args.seed,
                    args.out,
                    _evaluate(pool, model),
                    resume=args.resume,
                    on_generation=tick,
                )
    except ValueError as exc:
        return fail(str(exc))
    except WorkerError as exc:
        return compute_failed(str(exc), _resume_hint(args))
    print(f"wrote {Path(args.out) / 'archive.jsonl'} and top3.jsonl", file=sys.stderr)
    return 0


def run_random_command(args: argparse.Namespace) -> int:
    from swarmatlas.representations import get_representation
    from swarmatlas.search.runs import run_random

    try:
        model, n_agents = _model_and_agents(args)
        with _pool(args, model, n_agents) as pool:
            if model.is_paper:
                get_representation(args.representation, pool.weights)
            else:  # a representation the model cannot use: exit 2 naming what it can
                get_representation(args.representation, pool.weights, model=model)
            total = -(-args.samples // 100) if args.samples > 0 else 0
            bar = _progress(total, 0, "random archive", not args.no_progress)

            def tick(search: Any) -> None:
                bar.n = search.generation
                bar.set_postfix(evaluations=len(search.archive))
                bar.refresh()

            with bar:
                run_random(
                    args.seed,
                    args.samples,
                    args.representation,
                    args.out,
                    _evaluate(pool, model),
                    n_agents=n_agents,
                    steps=args.steps,
                    resume=args.resume,
                    on_block=tick,
                    model=model,
                )
    except ValueError as exc:
        return fail(str(exc))
    except WorkerError as exc:
        return compute_failed(str(exc), _resume_hint(args))
    print(f"wrote {Path(args.out) / 'archive.jsonl'}", file=sys.stderr)
    return 0


def _gib(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--memory-budget takes GiB, got {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"--memory-budget must be > 0 GiB, got {text}")
    return value


def add_cluster_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``cluster RUN --method kmedoids|hierarchical|spectral --k 20 --out DIR``.

    Family names are exact up to 10,000 entries and use the large-archive variant above; the
    explicit ``<family>-<variant>`` names force one (``swarmatlas.clustering.variants``).
    """
    from swarmatlas.clustering.budget import DEFAULT_MEMORY_BUDGET, GIB
    from swarmatlas.clustering.variants import ALL_METHODS, EXACT_MAX_SAMPLES

    p = subparsers.add_parser("cluster", help="cluster a run's archive into a taxonomy")
    p.add_argument("run", metavar="RUN", help="run folder written by 'swarmatlas search'")
    p.add_argument(
        "--method",
        choices=ALL_METHODS,
        default=PAPER.clustering,
        metavar="METHOD",
        help=(
            "kmedoids, hierarchical or spectral: exact up to "
            f"{EXACT_MAX_SAMPLES} entries, large-archive variant above; or force one of "
            + ", ".join(ALL_METHODS[3:])
            + " (default: %(default)s)"
        ),
    )
    p.add_argument(
        "--memory-budget",
        type=_gib,
        default=DEFAULT_MEMORY_BUDGET / GIB,
        metavar="GIB",
        help="refuse a clustering estimated to need more (default: %(default)g GiB)",
    )
    p.add_argument(
        "--k", type=int, default=PAPER.clusters, help="number of clusters (default: %(default)s)"
    )
    p.add_argument("--seed", type=int, default=0, help="clustering seed (default: 0)")
    p.add_argument(
        "--rule",
        choices=("medoid", "mean"),
        default=None,
        help="representative: medoid (k-medoids default) or nearest the mean",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="folder for the taxonomy")
    p.add_argument("--workers", type=int, default=0, help="render processes; 0 = in-process")
    p.add_argument(
        "--size",
        type=int,
        default=render_default("render_size"),
        help="GIF side in pixels (default: %(default)s)",
    )
    p.add_argument(
        "--frame-every",
        type=int,
        default=render_default("render_frame_every"),
        help="ticks between GIF frames (default: %(default)s)",
    )
    p.set_defaults(func=run_cluster_command)
    return p


def run_cluster_command(args: argparse.Namespace) -> int:
    from swarmatlas.clustering.budget import GIB, check_budget
    from swarmatlas.clustering.report import write_index_html
    from swarmatlas.clustering.representatives import taxonomy
    from swarmatlas.search.runs import read_archive, read_meta

    try:
        meta = read_meta(args.run)
        archive = read_archive(args.run)
        config = meta.get("config", {})
        n_agents = int(config.get("n_agents", PAPER.n_agents))
        steps = int(config.get("steps", PAPER.steps))
        budget = int(args.memory_budget * GIB)
        if len(archive) > 0:
            dim = int(archive.vectors.shape[1])
            check_budget(args.method, len(archive), dim, args.k, budget=budget)
        clustering, members = taxonomy(
            archive, args.method, k=args.k, seed=args.seed, rule=args.rule, memory_budget=budget
        )
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        rows = []
        # an archive of another capability model renders under it (its N, its colours)
        extra = {} if archive.model.is_paper else {"model": archive.model}
        with make_pool(args.workers, n_agents, steps) as pool:
            futures = []
            for m in members:
                stem = f"cluster_{m.representative.cluster:02d}"
                futures.append(
                    pool.submit_render(
                        m.entry.genome,
                        m.entry.seed,
                        gif_path=str(out / f"{stem}.gif"),
                        png_path=str(out / f"{stem}.png"),
                        size=args.size,
                        frame_every=args.frame_every,
                        **extra,
                    )
                )
                rows.append({**m.to_json(), "gif": f"{stem}.gif", "png": f"{stem}.png"})
            for fut in futures:
                fut.result()
        summary = _summary(args, meta, clustering, rows)
        if not archive.model.is_paper:
            from swarmatlas.capability.resolve import model_ref

            summary["model"] = model_ref(archive.model)
        (out / "representatives.json").write_text(
            json.dumps(summary, indent=2) + "\n", encoding="utf-8"
        )
        subtitle = (
            f"{len(rows)} representatives of {len(archive)} evaluations in {args.run}; "
            f"{clustering.name}, k = {clustering.k}, seed {args.seed}, "
            f"representation {config.get('representation', '?')}"
        )
        write_index_html(out / "index.html", "SwarmAtlas taxonomy", subtitle, rows)
    except (ValueError, OSError) as exc:
        return fail(str(exc))
    print(
        f"wrote {len(rows)} representatives to {out / 'index.html'} ({clustering.name})",
        file=sys.stderr,
    )
    return 0


def _summary(
    args: argparse.Namespace, meta: dict[str, Any], clustering: Any, rows: list[dict[str, Any]]
) -> dict[str, Any]:
    method = clustering.method
    return {
        "run": str(args.run),
        "run_kind": meta.get("kind"),
        "method": method,
        "variant": clustering.variant,
        "k": clustering.k,
        "seed": args.seed,
        "rule": args.rule or ("medoid" if method == "kmedoids" else "mean"),
        "members": rows,
    }

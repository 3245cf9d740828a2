"""``swarmatlas experiment automated`` (the paper's Table I sweep) and ``experiment table``.

``automated`` runs, for every representation, a novelty search and a random archive per seed,
clusters each with every method, renders the representatives and, with ``--data-dir``, creates
one ready Automated session per (representation, archive, method, seed) in that data folder's
database, to label in the browser (``swarmatlas serve --data-dir SAME``). Interrupted sweeps
resume; finished steps are skipped. ``table`` prints the Table I counts from the labels saved.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import (
    add_scheduler_option,
    compute_failed,
    fail,
    make_pool,
    scheduler_choice,
    weight_files,
)
from swarmatlas.defaults import PAPER
from swarmatlas.workers.scheduler import WorkerError


def _names(text: str) -> tuple[str, ...]:
    return tuple(x.strip() for x in text.split(",") if x.strip())


def _ints(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(x) for x in _names(text))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--seeds takes integers separated by commas, got {text!r}"
        ) from None


def add_experiment_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``experiment automated`` and ``experiment table``."""
    exp = subparsers.add_parser("experiment", help="the paper's automated-discovery sweep")
    sub = exp.add_subparsers(dest="experiment_kind", required=True, metavar="{automated,table}")

    auto = sub.add_parser(
        "automated",
        help="novelty + random archives for every representation, clustered, as sessions",
    )
    auto.add_argument("--out", type=Path, required=True, metavar="RESULTS", help="results folder")
    auto.add_argument(
        "--data-dir",
        type=Path,
        metavar="DATA",
        help="create the Automated sessions in this data folder's database (and render there)",
    )
    auto.add_argument(
        "--quick",
        action="store_true",
        help="smoke test: 20 x 5 novelty, 500 random samples, 300 ticks",
    )
    auto.add_argument(
        "--representations",
        type=_names,
        default=None,
        metavar="A,B,...",
        help="default: all six (handcrafted, learned, resnet; agnostic and aware)",
    )
    auto.add_argument("--sources", type=_names, default=None, metavar="novelty,random")
    auto.add_argument(
        "--methods",
        type=_names,
        default=None,
        metavar="kmedoids,hierarchical,spectral",
        help="default: the paper's three; add guided for Guided discovery's exemplars",
    )
    auto.add_argument(
        "--model",
        default=None,
        metavar="NAME|FILE.json",
        help="capability model of every run: a preset name or a model file (default: paper); "
        "the default representations are then the six that fit it",
    )
    auto.add_argument("--seeds", type=_ints, default=None, metavar="0,1,2")
    auto.add_argument("--k", type=int, default=None, help=f"clusters (default {PAPER.clusters})")
    auto.add_argument("--population", type=int, default=None)
    auto.add_argument("--generations", type=int, default=None)
    auto.add_argument("--samples", type=int, default=None, help="random archive size")
    auto.add_argument("--steps", type=int, default=None, help="ticks per simulation")
    auto.add_argument(
        "--render-size",
        type=int,
        default=None,
        help="GIF/PNG side; match the server's render_size (default 300)",
    )
    auto.add_argument(
        "--frame-every",
        type=int,
        default=None,
        help="ticks per GIF frame; match the server's (default 10)",
    )
    auto.add_argument(
        "--workers",
        type=int,
        default=None,
        help="worker processes; 0 = in-process numba threads (default)",
    )
    add_scheduler_option(auto)
    auto.add_argument("--no-renders", action="store_true", help="skip the GIF/PNG renders")
    auto.add_argument("--no-progress", action="store_true", help="no progress bar")
    auto.set_defaults(func=run_automated)

    table = sub.add_parser("table", help="print Table I from the labels saved in a data folder")
    table.add_argument("--data-dir", type=Path, required=True, metavar="DATA")
    table.add_argument("--json", action="store_true", help="print the table as JSON")
    table.set_defaults(func=run_table)
    return exp


def config_from_args(args: argparse.Namespace) -> Any:
    from swarmatlas.experiments.plan import SweepConfig

    fields = (
        "representations",
        "sources",
        "methods",
        "seeds",
        "k",
        "population",
        "generations",
        "samples",
        "steps",
    )
    overrides = {f: getattr(args, f) for f in fields if getattr(args, f) is not None}
    if args.model is not None:
        from swarmatlas.capability import load_model

        overrides["model"] = load_model(args.model)  # InvalidInputError: a message, exit 2
    if args.render_size is not None:
        overrides["render_size"] = args.render_size
    if args.frame_every is not None:
        overrides["render_frame_every"] = args.frame_every
    return SweepConfig.quick(**overrides) if args.quick else SweepConfig(**overrides)


def run_automated(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from swarmatlas.experiments.driver import run_sweep
    from swarmatlas.experiments.plan import family
    from swarmatlas.experiments.sweep import total_simulations, write_json
    from swarmatlas.representations import get_representation

    started = time.perf_counter()
    try:
        config = config_from_args(args)
        for name in config.representations:  # fail at once (e.g. resnet without weights)
            try:
                get_representation(name, weight_files(), model=config.model)
            except ValueError as exc:
                others = ",".join(r for r in config.representations if family(r) != "resnet")
                hint = ""
                if family(name) == "resnet" and others:
                    hint = f" (or leave ResNet out: --representations {others})"
                raise ValueError(f"{exc}{hint}") from None
        bar = tqdm(
            total=total_simulations(config),
            desc="sweep",
            unit="sim",
            disable=args.no_progress,
            file=sys.stderr,
            dynamic_ncols=True,
        )

        def progress(slug: str, done: int) -> None:
            bar.set_postfix_str(slug)
            bar.update(done - bar.n)

        renders_dir = None if args.data_dir is None else args.data_dir / "renders"
        scheduler = scheduler_choice(args)
        workers = args.workers or 0
        with make_pool(workers, config.n_agents, config.steps, scheduler) as pool, bar:
            taxonomies, times = run_sweep(
                args.out,
                config,
                pool,
                renders=not args.no_renders,
                renders_dir=renders_dir,
                progress=progress,
                # in-process numba already uses every core within one batch
                runs_at_once=1 if workers == 0 and scheduler is None else None,
            )
        sessions: dict[str, int] = {}
        if args.data_dir is not None:
            from swarmatlas.experiments.sessions import create_sessions, open_store

            sessions = create_sessions(open_store(args.data_dir), config, taxonomies, args.out)
            write_json(
                args.out / "sessions.json",
                {"data_dir": str(args.data_dir.resolve()), "sessions": sessions},
            )
        write_json(
            args.out / "times.json",
            {**times.to_json(), "total": round(time.perf_counter() - started, 3)},
        )
    except (ValueError, OSError) as exc:
        return fail(str(exc))
    except WorkerError as exc:
        return compute_failed(
            str(exc),
            f"every finished run, generation, clustering and render is saved in {args.out}: "
            "run the same command again to continue from there",
        )
    where = f"; {len(sessions)} sessions in {args.data_dir}" if sessions else ""
    print(
        f"{len(taxonomies)} taxonomies in {args.out}{where} "
        f"({time.perf_counter() - started:.1f} s)",
        file=sys.stderr,
    )
    return 0


def run_table(args: argparse.Namespace) -> int:
    from swarmatlas.experiments.sessions import open_store
    from swarmatlas.experiments.table import format_table, sweep_table

    if not (args.data_dir / "swarmatlas.db").is_file():
        return fail(f"--data-dir: no swarmatlas.db in {args.data_dir}")
    table = sweep_table(open_store(args.data_dir))
    sys.stdout.write(json.dumps(table, indent=2) + "\n" if args.json else format_table(table))
    return 0

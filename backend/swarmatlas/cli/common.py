"""Helpers shared by the CLI commands: clean one-line errors and argument parsing."""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

SCHEDULER_ENV = "SWARMATLAS_DASK_SCHEDULER"


def weight_files() -> Any:
    """The weights files of this command: ``$SWARMATLAS_RESNET_WEIGHTS``,
    ``$SWARMATLAS_LEARNED_WEIGHTS`` and ``$SWARMATLAS_SSL_WEIGHTS``, read here, once."""
    from swarmatlas.representations.weights import WeightFiles

    return WeightFiles.from_environ()


def make_pool(workers: int, n_agents: int, steps: int, scheduler: str | None = None) -> Any:
    """A warmed pool of ``workers`` processes, or the in-process pool for 0 (``--workers``), or
    with ``scheduler`` (``--scheduler``) a :class:`~swarmatlas.workers.dask_pool.DaskPool`;
    representations built from :func:`weight_files`."""
    from swarmatlas.workers.pool import SerialPool, WorkerPool, dask_pool

    weights = weight_files()

    if workers < 0:
        raise ValueError(f"--workers must be >= 0 (0 = in-process), got {workers}")
    if scheduler is not None:
        if workers:
            raise ValueError(
                f"--workers {workers} asks for local worker processes and --scheduler "
                f"{scheduler} for a Dask cluster: give one of them"
            )
        dask = dask_pool(scheduler, n_agents=n_agents, steps=steps, weights=weights)
        try:
            dask.warm()
        except BaseException:
            dask.close()
            raise
        return dask
    if workers == 0:
        return SerialPool(n_agents=n_agents, steps=steps, weights=weights)
    pool = WorkerPool(workers, n_agents=n_agents, steps=steps, weights=weights)
    pool.warm()
    return pool


def _scheduler_arg(text: str) -> str:
    from swarmatlas.config import check_scheduler

    try:
        return check_scheduler(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_scheduler_option(p: argparse.ArgumentParser) -> None:
    """``--scheduler tcp://HOST:PORT|local:N``: run on a Dask cluster (the ``dask`` extra)."""
    p.add_argument(
        "--scheduler",
        type=_scheduler_arg,
        default=None,
        metavar="ADDRESS",
        help="run on a Dask cluster: tcp://HOST:PORT of a running `dask scheduler`, or local:N "
        f"for a LocalCluster of N worker processes (default ${SCHEDULER_ENV} when --workers is "
        "not given; needs the dask extra)",
    )


def scheduler_choice(args: argparse.Namespace) -> str | None:
    """``--scheduler``, else ``$SWARMATLAS_DASK_SCHEDULER`` unless ``--workers`` was given."""
    from swarmatlas.config import check_scheduler

    if args.scheduler is not None:
        return str(args.scheduler)
    env = os.environ.get(SCHEDULER_ENV, "").strip()
    if not env or args.workers is not None:
        return None
    try:
        return check_scheduler(env)
    except ValueError as exc:
        raise ValueError(f"{SCHEDULER_ENV}: {exc}") from None


def compute_failed(message: str, hint: str) -> int:
    """The pool could not finish (the Dask scheduler went away, workers kept dying): exit 1."""
    print(f"swarmatlas: error: {message}\n{hint}", file=sys.stderr)
    return 1


def fail(message: str) -> int:
    print(f"swarmatlas: error: {message}", file=sys.stderr)
    return 2


def parse_seeds(text: str) -> list[int]:
    """``"0"`` or ``"0,1,2"`` or a range ``"0-9"`` -> list of ints."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                lo, hi = part.split("-", 1)
                seeds.extend(range(int(lo), int(hi) + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            raise argparse.ArgumentTypeError(
                "--seed takes non-negative integers separated by commas (e.g. 0,1,2) "
                f"or a range such as 0-9, got {text!r}"
            ) from None
    if not seeds:
        raise argparse.ArgumentTypeError("--seed needs at least one integer")
    return seeds


def positive_int(name: str, lo: int, hi: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{name} must be in [{lo}, {hi}], got {value}")
        return value

    return parse


def render_default(name: str) -> Any:
    """The server's default of render setting ``name`` (one definition: ``config.Settings``)."""
    from swarmatlas.config import Settings

    return Settings.model_fields[name].default

"""``--model`` of ``train ssl-dataset`` and ``train ssl``: the ssl embeddings for a model.

``swarmatlas train ssl --model three-types --data DIR --out W.npz`` is one command: when DIR
holds no dataset yet it first simulates one under the model (``--genomes``, ``--dataset-seeds``,
``--ticks``), then trains both networks on it; the type-aware one reads the model's M channel
sets per slice, so ``representations.models.usable_representations(model, WeightFiles.of(
ssl=W.npz))`` lists ``ssl-aware`` for that model. A DIR that already holds a dataset must have
been built under the same model.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from swarmatlas.cli.common import fail, positive_int
from swarmatlas.genome import DEFAULT_STEPS, MAX_STEPS

MODEL_HELP = "a capability model: a preset name or FILE.json (default: the paper's)"


def add_dataset_model_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", default=None, metavar="NAME|FILE.json", help=MODEL_HELP)


def add_train_model_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--model",
        default=None,
        metavar="NAME|FILE.json",
        help=MODEL_HELP + "; builds the dataset in --data first when it holds none",
    )
    built = "with --model, of a dataset built here"
    parser.add_argument(
        "--genomes", type=positive_int("--genomes", 2, 1_000_000), default=8000, help=built
    )
    parser.add_argument(
        "--dataset-seeds", type=positive_int("--dataset-seeds", 1, 16), default=2, help=built
    )
    parser.add_argument(
        "--ticks", type=positive_int("--ticks", 2, MAX_STEPS), default=DEFAULT_STEPS, help=built
    )


def model_of(args: argparse.Namespace) -> Any:
    """The model ``--model`` names (the paper's without it); InvalidInputError when bad."""
    from swarmatlas.capability import PAPER_MODEL, load_model

    return PAPER_MODEL if args.model is None else load_model(args.model)


def prepare_dataset(args: argparse.Namespace) -> int | None:
    """For ``train ssl --model``: build the model's dataset in ``--data`` unless one is there
    (which must be of the same model). Returns an exit code on failure, else None."""
    from swarmatlas.capability.resolve import model_ref
    from swarmatlas.errors import InvalidInputError
    from swarmatlas.training.ssl_dataset import SslDatasetError, build_ssl_dataset, read_meta

    if args.model is None:
        return None
    try:
        model = model_of(args)
    except InvalidInputError as exc:
        return fail(f"--model: {exc}")
    if (args.data / "meta.json").exists():
        try:
            saved = read_meta(args.data).get("model", "paper")
        except SslDatasetError as exc:
            return fail(str(exc))
        if saved != model_ref(model):
            return fail(
                f"--data {args.data} holds a dataset of the model {saved!r}, not {args.model!r}: "
                "give another --data folder (it is built there) or the dataset's model"
            )
        if read_meta(args.data)["done"] == read_meta(args.data)["size"]:
            return None
    started = time.perf_counter()
    try:
        build_ssl_dataset(
            args.data,
            size=args.genomes,
            n_seeds=args.dataset_seeds,
            seed=args.seed,
            steps=args.ticks,
            threads=args.threads,
            model=model,
        )
    except (SslDatasetError, ValueError) as exc:
        return fail(str(exc))
    print(
        f"ssl dataset of {args.genomes} genomes under {model.name!r} in {args.data} "
        f"({time.perf_counter() - started:.1f} s)",
        file=sys.stderr,
    )
    return None


def model_command(args: argparse.Namespace) -> list[str]:
    """The ``--model ...`` part of the recorded command."""
    if args.model is None:
        return []
    return [
        "--model", str(args.model), "--genomes", str(args.genomes),
        "--dataset-seeds", str(args.dataset_seeds), "--ticks", str(args.ticks),
    ]  # fmt: skip

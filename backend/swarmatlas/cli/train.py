"""``swarmatlas train dataset`` and ``swarmatlas train embedding``: the learned embedding's weights.

``train dataset`` simulates random homogeneous controllers and stores their grey captures (no
PyTorch needed); ``train embedding`` trains the network on them (PyTorch needed: the optional
extra ``pip install "swarmatlas[torch]"``) and writes the NumPy weights file plus a JSON card.
"""

from __future__ import annotations

import argparse
import os
import platform
import shlex
import sys
import time
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import fail, positive_int
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, MAX_AGENTS, MAX_STEPS


def add_train_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``train dataset`` and ``train embedding``."""
    train = subparsers.add_parser("train", help="build the embedding dataset, train the embedding")
    sub = train.add_subparsers(dest="train_kind", required=True, metavar="{dataset,embedding}")

    ds = sub.add_parser(
        "dataset",
        help="simulate random homogeneous controllers and store their 50x50 grey captures",
    )
    ds.add_argument("--out", type=Path, required=True, metavar="DIR", help="dataset folder")
    ds.add_argument("--size", type=positive_int("--size", 1, 1_000_000), default=10_000)
    ds.add_argument("--seed", type=positive_int("--seed", 0, 2**32 - 1), default=0)
    ds.add_argument("--steps", type=positive_int("--steps", 2, MAX_STEPS), default=DEFAULT_STEPS)
    ds.add_argument(
        "--agents", type=positive_int("--agents", 2, MAX_AGENTS), default=DEFAULT_AGENTS
    )
    ds.add_argument("--threads", type=positive_int("--threads", 1, 64), default=None)
    ds.add_argument("--no-progress", action="store_true", help="no progress bar")
    ds.set_defaults(func=run_dataset)

    emb = sub.add_parser("embedding", help="triplet-train the learned embedding (needs PyTorch)")
    emb.add_argument("--data", type=Path, required=True, metavar="DIR", help="dataset folder")
    emb.add_argument("--out", type=Path, required=True, metavar="WEIGHTS.npz")
    emb.add_argument("--seed", type=positive_int("--seed", 0, 2**32 - 1), default=0)
    emb.add_argument("--epochs", type=positive_int("--epochs", 1, 10_000), default=80)
    emb.add_argument("--batch-size", type=positive_int("--batch-size", 2, 65_536), default=4096)
    emb.add_argument("--lr", type=float, default=3e-3, help="initial Adam learning rate")
    emb.add_argument("--threads", type=positive_int("--threads", 1, 64), default=2)
    emb.add_argument(
        "--labels",
        type=Path,
        metavar="EXPORT.json",
        help="a taxonomy export: fine-tune on its labelled discoveries afterwards",
    )
    emb.add_argument("--label-epochs", type=positive_int("--label-epochs", 1, 10_000), default=20)
    emb.add_argument(
        "--label-triplets",
        type=positive_int("--label-triplets", 1, 1_000_000),
        default=5000,
        help="triplets per epoch of the label stage (default: %(default)s)",
    )
    emb.add_argument("--no-progress", action="store_true", help="no per-epoch lines")
    emb.set_defaults(func=run_embedding)
    return train


def run_dataset(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from swarmatlas.genome import GenomeError
    from swarmatlas.training.dataset import DatasetError, build_dataset

    bar = tqdm(
        total=args.size,
        desc="captures",
        unit="sim",
        disable=args.no_progress,
        file=sys.stderr,
        dynamic_ncols=True,
    )
    try:
        build_dataset(
            args.out,
            size=args.size,
            seed=args.seed,
            n_agents=args.agents,
            steps=args.steps,
            threads=args.threads,
            on_block=lambda done, _size: bar.update(done - bar.n),
        )
    except (DatasetError, GenomeError) as exc:
        return fail(str(exc))
    finally:
        bar.close()
    print(f"dataset of {args.size} captures in {args.out}")
    return 0


def _command(args: argparse.Namespace) -> str:
    parts = [
        "swarmatlas",
        "train",
        "embedding",
        "--data",
        str(args.data),
        "--out",
        str(args.out),
        "--seed",
        str(args.seed),
        "--epochs",
        str(args.epochs),
        "--batch-size",
        str(args.batch_size),
        "--lr",
        repr(args.lr),
        "--threads",
        str(args.threads),
    ]
    if args.labels is not None:
        parts += [
            "--labels",
            str(args.labels),
            "--label-epochs",
            str(args.label_epochs),
            "--label-triplets",
            str(args.label_triplets),
        ]
    return " ".join(shlex.quote(p) for p in parts)


def run_embedding(args: argparse.Namespace) -> int:
    try:
        import torch
    except ImportError:
        return fail(
            'training needs PyTorch: pip install "swarmatlas[torch]" (or pip install torch==2.13.0)'
        )
    from swarmatlas.training.dataset import DatasetError, load_dataset
    from swarmatlas.training.labels import LabelsError, labelled_captures, read_export
    from swarmatlas.training.model import save_weights
    from swarmatlas.training.triplet import (
        LabelConfig,
        TrainingError,
        TripletConfig,
        train_self_supervised,
        train_with_labels,
    )

    def report(epoch: int, loss: float, lr: float) -> None:
        if not args.no_progress:
            print(f"epoch {epoch + 1}: loss {loss:.5f} lr {lr:.2e}", file=sys.stderr, flush=True)

    started = time.perf_counter()
    try:
        ds = load_dataset(args.data)
        runs = read_export(args.labels) if args.labels is not None else []
        cfg = TripletConfig(
            epochs=args.epochs, batch_size=args.batch_size, lr=args.lr, threads=args.threads
        )
        net, hist = train_self_supervised(ds.grey, seed=args.seed, config=cfg, on_epoch=report)
        card: dict[str, Any] = {
            "command": _command(args),
            "seed": args.seed,
            "dataset": {k: ds.meta[k] for k in ("size", "seed", "n_agents", "steps")},
            "stage1": {
                **cfg.__dict__,
                "epochs_run": len(hist.losses),
                "final_loss": hist.losses[-1],
                "stopped_early": hist.stopped_early,
                "seconds": round(hist.seconds, 1),
            },
            "torch": torch.__version__,
            "machine": f"{platform.machine()} {platform.processor() or ''}".strip(),
        }
        if runs:
            images, labels = labelled_captures(runs)
            lcfg = LabelConfig(
                epochs=args.label_epochs,
                triplets_per_epoch=args.label_triplets,
                threads=args.threads,
            )
            net, lhist = train_with_labels(
                net, images, labels, seed=args.seed, config=lcfg, on_epoch=report
            )
            card["stage2"] = {
                **lcfg.__dict__,
                "labelled": len(labels),
                "labels": sorted(set(labels)),
                "final_loss": lhist.losses[-1],
                "seconds": round(lhist.seconds, 1),
            }
    except (DatasetError, LabelsError, TrainingError) as exc:
        return fail(str(exc))
    card["seconds_total"] = round(time.perf_counter() - started, 1)
    card["load_average_1min_at_end"] = round(os.getloadavg()[0], 2)
    save_weights(args.out, net, card)
    print(f"weights written to {args.out} (card {args.out.with_suffix('.json')})")
    return 0

"""``swarmatlas train ...``: the weights of the learned embeddings.

``train dataset`` simulates random homogeneous controllers and stores their grey captures (no
PyTorch needed); ``train embedding`` trains the paper's network on them (PyTorch needed: the
optional extra ``pip install "swarmatlas[torch]"``) and writes the NumPy weights file plus a
JSON card. ``train ssl-dataset`` and ``train ssl`` do the same for the self-supervised ``ssl`` /
``ssl-aware`` embeddings (random heterogeneous genomes, two seeds each; SimCLR); with
``--model`` under a capability model (:mod:`swarmatlas.cli.train_model`).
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

from swarmatlas.cli import train_model as tm
from swarmatlas.cli.common import fail, positive_int
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, MAX_AGENTS, MAX_STEPS


def add_train_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``train dataset`` and ``train embedding``."""
    train = subparsers.add_parser("train", help="build the embedding dataset, train the embedding")
    sub = train.add_subparsers(
        dest="train_kind", required=True, metavar="{dataset,embedding,ssl-dataset,ssl}"
    )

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
    emb.add_argument(
        "--session",
        type=positive_int("--session", 1, 2**53 - 1),
        metavar="ID",
        help="fine-tune on the labels of this session's taxonomy (with --data-dir)",
    )
    emb.add_argument(
        "--data-dir", type=Path, metavar="DATA", help="the server's data folder (for --session)"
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
    _add_ssl_parsers(sub)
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
        parts += ["--labels", str(args.labels)]
    if args.session is not None:
        parts += ["--session", str(args.session), "--data-dir", str(args.data_dir)]
    if args.labels is not None or args.session is not None:
        parts += [
            "--label-epochs",
            str(args.label_epochs),
            "--label-triplets",
            str(args.label_triplets),
        ]
    return " ".join(shlex.quote(p) for p in parts)


def session_labels(data_dir: Path | None, session_id: int) -> list[Any]:
    """The labelled discoveries of a session's taxonomy, read from a data folder's database.

    Raises:
        LabelsError: no data folder, no database there, or no such session.
    """
    from sqlmodel import Session

    from swarmatlas.store import exchange
    from swarmatlas.store import sessions as session_rows
    from swarmatlas.store.db import make_engine
    from swarmatlas.store.errors import NotFoundError
    from swarmatlas.training.labels import LabelsError, parse_export

    if data_dir is None:
        raise LabelsError("--session needs --data-dir, the server's data folder")
    path = Path(data_dir) / "swarmatlas.db"
    if not path.is_file():
        raise LabelsError(f"--data-dir: no database {path}")
    engine = make_engine(f"sqlite:///{path.resolve()}")
    try:
        with Session(engine) as db:
            row = session_rows.get_session_row(db, session_id=session_id)
            export = exchange.export_json(db, taxonomy_id=row.taxonomy_id)
    except NotFoundError as exc:
        raise LabelsError(f"--session: {exc}") from None
    finally:
        engine.dispose()
    return parse_export(export)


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
        if args.session is not None:
            runs += session_labels(args.data_dir, args.session)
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


# --- the self-supervised ssl / ssl-aware embeddings (issue #13) --------------------------------
def _add_ssl_parsers(sub: Any) -> None:
    ds = sub.add_parser(
        "ssl-dataset",
        help="simulate random heterogeneous genomes (two seeds each) for the ssl embeddings",
    )
    ds.add_argument("--out", type=Path, required=True, metavar="DIR", help="dataset folder")
    ds.add_argument("--genomes", type=positive_int("--genomes", 2, 1_000_000), default=8000)
    ds.add_argument("--seeds", type=positive_int("--seeds", 1, 16), default=2)
    ds.add_argument("--homogeneous", type=float, default=0.2, help="share with B = A")
    ds.add_argument("--seed", type=positive_int("--seed", 0, 2**32 - 1), default=0)
    ds.add_argument("--steps", type=positive_int("--steps", 2, MAX_STEPS), default=DEFAULT_STEPS)
    ds.add_argument(
        "--agents", type=positive_int("--agents", 2, MAX_AGENTS), default=DEFAULT_AGENTS
    )
    ds.add_argument("--threads", type=positive_int("--threads", 1, 64), default=None)
    ds.add_argument("--no-progress", action="store_true", help="no progress bar")
    tm.add_dataset_model_option(ds)
    ds.set_defaults(func=run_ssl_dataset)

    tr = sub.add_parser("ssl", help="train the ssl and ssl-aware embeddings (needs PyTorch)")
    tr.add_argument("--data", type=Path, required=True, metavar="DIR", help="ssl dataset folder")
    tr.add_argument("--out", type=Path, required=True, metavar="WEIGHTS.npz")
    tr.add_argument("--seed", type=positive_int("--seed", 0, 2**32 - 1), default=0)
    tr.add_argument(
        "--steps", type=positive_int("--steps", 1, 1_000_000), default=1000, help="agnostic network"
    )
    tr.add_argument(
        "--aware-steps",
        type=positive_int("--aware-steps", 1, 1_000_000),
        default=400,
        help="steps of the type-aware network (default: %(default)s)",
    )
    tr.add_argument("--batch-size", type=positive_int("--batch-size", 2, 65_536), default=256)
    tr.add_argument("--lr", type=float, default=2e-3, help="peak AdamW learning rate")
    tr.add_argument("--temperature", type=float, default=0.1)
    tr.add_argument("--holdout", type=positive_int("--holdout", 0, 1_000_000), default=500)
    tr.add_argument("--variants", default="agnostic,aware", help="agnostic,aware or one of them")
    tr.add_argument("--threads", type=positive_int("--threads", 1, 64), default=2)
    tr.add_argument("--no-progress", action="store_true", help="no progress lines")
    tm.add_train_model_options(tr)
    tr.set_defaults(func=run_ssl)


def _quoted(parts: list[str]) -> str:
    return " ".join(shlex.quote(p) for p in parts)


def run_ssl_dataset(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from swarmatlas.genome import GenomeError
    from swarmatlas.training.ssl_dataset import SslDatasetError, build_ssl_dataset
    from swarmatlas.training.ssl_recipe import write_build_record

    if not 0.0 <= args.homogeneous <= 1.0:
        return fail(f"--homogeneous must be a share in [0, 1], got {args.homogeneous}")
    bar = tqdm(
        total=args.genomes,
        desc="genomes",
        unit="genome",
        disable=args.no_progress,
        file=sys.stderr,
        dynamic_ncols=True,
    )
    started = time.perf_counter()
    try:
        model = tm.model_of(args)
        build_ssl_dataset(
            args.out,
            size=args.genomes,
            n_seeds=args.seeds,
            seed=args.seed,
            homogeneous=args.homogeneous,
            n_agents=args.agents,
            steps=args.steps,
            threads=args.threads,
            on_block=lambda done, _size: bar.update(done - bar.n),
            model=model,
        )
    except (SslDatasetError, GenomeError, ValueError) as exc:
        return fail(str(exc))
    finally:
        bar.close()
    seconds = time.perf_counter() - started
    command = ["swarmatlas", "train", "ssl-dataset", "--out", str(args.out)]
    command += ["--genomes", str(args.genomes), "--seeds", str(args.seeds)]
    command += ["--homogeneous", repr(args.homogeneous), "--seed", str(args.seed)]
    command += ["--steps", str(args.steps), "--agents", str(args.agents)]
    if args.threads is not None:
        command += ["--threads", str(args.threads)]
    command += [] if args.model is None else ["--model", str(args.model)]
    write_build_record(args.out, _quoted(command), seconds)
    runs = args.genomes * args.seeds
    print(f"ssl dataset of {args.genomes} genomes x {args.seeds} seeds ({runs} runs) in {args.out}")
    print(f"built in {seconds:.1f} s (1-minute load {os.getloadavg()[0]:.2f})")
    return 0


def run_ssl(args: argparse.Namespace) -> int:
    try:
        import torch  # noqa: F401
    except ImportError:
        return fail(
            'training needs PyTorch: pip install "swarmatlas[torch]" (or pip install torch==2.13.0)'
        )
    from swarmatlas.training.contrastive import SslConfig, SslTrainingError
    from swarmatlas.training.ssl_dataset import SslDatasetError, load_ssl_dataset
    from swarmatlas.training.ssl_recipe import train_recipe

    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    code = tm.prepare_dataset(args)
    if code is not None:
        return code

    def report(variant: str, step: int, loss: float, lr: float) -> None:
        total = args.aware_steps if variant == "aware" else args.steps
        if not args.no_progress and (step % 50 == 0 or step == total - 1):
            print(
                f"{variant} step {step + 1}/{total}: loss {loss:.4f} lr {lr:.2e}",
                file=sys.stderr,
                flush=True,
            )

    command = ["swarmatlas", "train", "ssl", "--data", str(args.data), "--out", str(args.out)]
    command += ["--seed", str(args.seed), "--steps", str(args.steps)]
    command += ["--aware-steps", str(args.aware_steps)]
    command += ["--batch-size", str(args.batch_size), "--lr", repr(args.lr)]
    command += ["--temperature", repr(args.temperature), "--holdout", str(args.holdout)]
    command += ["--variants", ",".join(variants), "--threads", str(args.threads)]
    command += tm.model_command(args)
    try:
        ds = load_ssl_dataset(args.data)
        cfg = SslConfig(
            steps=args.steps,
            batch_size=args.batch_size,
            lr=args.lr,
            temperature=args.temperature,
            threads=args.threads,
        )
        card = train_recipe(
            ds,
            args.out,
            seed=args.seed,
            config=cfg,
            aware_steps=args.aware_steps,
            variants=variants,
            holdout=args.holdout,
            command=_quoted(command),
            dataset_folder=args.data,
            on_step=report,
        )
    except (SslDatasetError, SslTrainingError, ValueError) as exc:
        return fail(str(exc))
    for name, net in card["networks"].items():
        print(
            f"{name}: {net['steps_run']} steps in {net['seconds']} s, loss "
            f"{net['loss_last_50_steps']}, held-out same-genome 1-NN "
            f"{net['held_out_same_genome_1nn']}"
        )
    print(f"weights written to {args.out} (card {args.out.with_suffix('.json')})")
    return 0

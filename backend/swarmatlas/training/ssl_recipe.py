"""The whole ``swarmatlas train ssl`` recipe: both networks, a held-out check, the weights card.

Holds out the last ``holdout`` genomes of the dataset (never trained on), trains the agnostic
and the type-aware network one after the other on the rest, measures each one's same-genome
retrieval across seeds on the held-out genomes, and writes the ``.npz`` with a JSON card beside
it recording the command, seeds, dataset, settings, losses, times and machine. Imports torch.
"""

from __future__ import annotations

import dataclasses
import datetime
import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from swarmatlas.training.contrastive import SslConfig, held_out_retrieval, train_ssl
from swarmatlas.training.ssl_dataset import SslDataset
from swarmatlas.training.ssl_model import Architecture, SslNet, save_ssl_weights

VARIANTS: dict[str, bool] = {"agnostic": False, "aware": True}
BUILD_FILE = "build.json"


def dataset_build_record(folder: str | os.PathLike[str]) -> dict[str, Any]:
    """What ``train ssl-dataset`` recorded about building ``folder`` (command, seconds), if any."""
    path = Path(folder) / BUILD_FILE
    try:
        record: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except (FileNotFoundError, json.JSONDecodeError):
        return {}
    return record


def write_build_record(folder: str | os.PathLike[str], command: str, seconds: float) -> None:
    """Beside the dataset's deterministic files: how and how fast it was built."""
    record = {
        "command": command,
        "seconds": round(seconds, 1),
        "load_average_1min_at_end": round(os.getloadavg()[0], 2),
    }
    (Path(folder) / BUILD_FILE).write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")


def _mean_tail(losses: list[float], n: int = 50) -> float:
    return float(np.mean(losses[-n:])) if losses else float("nan")


def train_recipe(
    ds: SslDataset,
    out: str | os.PathLike[str],
    *,
    seed: int,
    config: SslConfig,
    aware_steps: int | None = None,
    variants: Sequence[str] = ("agnostic", "aware"),
    holdout: int = 500,
    command: str = "",
    dataset_folder: str | os.PathLike[str] | None = None,
    on_step: Callable[[str, int, float, float], None] | None = None,
) -> dict[str, Any]:
    """Train the networks ``variants`` and write ``out`` (.npz) and its card; returns the card.

    ``aware_steps`` (default ``config.steps``) is the step count of the type-aware network,
    which learns faster (its input tells the types apart).
    """
    unknown = [v for v in variants if v not in VARIANTS]
    if unknown or not variants:
        raise ValueError(f"variants must be among {sorted(VARIANTS)}, got {list(variants)}")
    if not 0 <= holdout <= len(ds) - 2:
        raise ValueError(f"holdout must be in [0, {len(ds) - 2}] for {len(ds)} genomes")
    started = time.perf_counter()
    cpu_start = time.process_time()
    load_start = os.getloadavg()[0]
    train_genomes = np.arange(len(ds) - holdout)
    held = np.arange(len(ds) - holdout, len(ds))
    nets: list[tuple[str, SslNet]] = []
    report: dict[str, Any] = {}
    for name in variants:
        arch = Architecture(aware=VARIANTS[name], n_types=ds.model.n_types)
        cfg = config
        if VARIANTS[name] and aware_steps is not None:
            cfg = dataclasses.replace(config, steps=aware_steps)

        def step(i: int, loss: float, lr: float, _name: str = name) -> None:
            if on_step is not None:
                on_step(_name, i, loss, lr)

        net, hist = train_ssl(ds, arch, seed=seed, config=cfg, genomes=train_genomes, on_step=step)
        nets.append((f"{name}.", net))
        report[name] = {
            "architecture": arch.meta(),
            "steps_run": len(hist.losses),
            "views_seen": 2 * len(hist.losses) * min(cfg.batch_size, int(train_genomes.size)),
            "loss_first_50_steps": round(float(np.mean(hist.losses[:50])), 4),
            "loss_last_50_steps": round(_mean_tail(hist.losses), 4),
            "seconds": round(hist.seconds, 1),
            "held_out_same_genome_1nn": (
                round(held_out_retrieval(ds, net, held), 4) if holdout else None
            ),
        }
    seconds = time.perf_counter() - started
    cpu_seconds = time.process_time() - cpu_start
    build = dataset_build_record(dataset_folder) if dataset_folder is not None else {}
    card: dict[str, Any] = {
        "what": "self-supervised embeddings ssl (agnostic) and ssl-aware (per type): SimCLR "
        "NT-Xent on time-sliced density captures, positives = same genome at another seed, "
        "window shifted in time, one of the arena's 8 symmetries",
        "command": command,
        "seed": seed,
        "dataset": {
            **{k: ds.meta[k] for k in ("size", "n_seeds", "seed", "homogeneous", "n_agents")},
            **{k: ds.meta[k] for k in ("steps", "tail_frames", "frame_stride")},
            **({"model": ds.meta["model"]} if "model" in ds.meta else {}),
            "runs": int(ds.meta["size"]) * int(ds.meta["n_seeds"]),
            "gallery_genomes_excluded": "model" not in ds.meta,
            **({"build": build} if build else {}),
        },
        "training": {
            **config.__dict__,
            "steps": {
                name: (aware_steps if VARIANTS[name] and aware_steps is not None else config.steps)
                for name in variants
            },
            "trained_genomes": int(train_genomes.size),
            "held_out_genomes": int(holdout),
        },
        "networks": report,
        "seconds_training": round(seconds, 1),
        "cpu_seconds_training": round(cpu_seconds, 1),
        "seconds_total_with_dataset": (
            round(seconds + float(build["seconds"]), 1) if "seconds" in build else None
        ),
        "load_average_1min": {"start": round(load_start, 2), "end": round(os.getloadavg()[0], 2)},
        "torch": torch.__version__,
        "threads": config.threads,
        "machine": f"{platform.machine()} {platform.processor() or ''}".strip(),
        "cpus": os.cpu_count(),
        "date": datetime.date.today().isoformat(),
        "figures": "gallery 1-NN / triplet accuracy: data/representation_quality.json "
        "(benchmarks/bench_representations.py)",
    }
    save_ssl_weights(out, nets, card)
    return card

"""Self-supervised training of the ``ssl`` embeddings: SimCLR's NT-Xent loss. Imports torch.

A step draws ``batch_size`` genomes of the dataset (:mod:`swarmatlas.training.ssl_dataset`)
and makes two views of each: the same genome at two *different placement seeds* (a positive
pair: what a genome does, not where its agents happened to start), each with its input window
shifted back in time by a random 0..80 frames = 0..160 ticks (when ``time_shift``) and turned
by a random one of the arena's 8 symmetries (applied to the agents' positions before the
capture is made, :mod:`swarmatlas.training.symmetry`; types are never swapped).
The other 2B - 2 views of the batch are the negatives. Loss: cross-entropy over cosine
similarities / ``temperature``. AdamW, a linear warm-up then a cosine decay of the learning rate.

Determinism: the network is initialised under ``torch.manual_seed(seed)``, every draw comes from
``derive_rng(seed, Purpose.TRAINING_SSL)``, deterministic algorithms are requested and the
thread count is fixed; with the same torch build, thread count and CPU the weights come out
with the same bytes.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import torch
from torch.nn import functional as F  # noqa: N812 (the usual torch alias)

from swarmatlas.render.motion import WINDOW_FRAMES, density_slices_batch
from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.training.ssl_dataset import SslDataset
from swarmatlas.training.ssl_model import Architecture, SslNet, new_net
from swarmatlas.training.symmetry import N_SYMMETRIES


class SslTrainingError(ValueError):
    """Bad training settings or data; the message names the field."""


@dataclass(frozen=True)
class SslConfig:
    """Training settings (defaults: the shipped recipe, inside the 30-minute budget)."""

    steps: int = 1000
    batch_size: int = 256
    lr: float = 2e-3
    weight_decay: float = 1e-4
    warmup: float = 0.05
    temperature: float = 0.1
    time_shift: bool = True
    threads: int = 2

    def __post_init__(self) -> None:
        for name in ("steps", "batch_size", "threads"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise SslTrainingError(f"{name} must be an integer >= 1, got {value!r}")
        for name in ("lr", "temperature"):
            if not getattr(self, name) > 0:
                raise SslTrainingError(f"{name} must be > 0, got {getattr(self, name)!r}")
        if not 0 <= self.weight_decay < 1 or not 0 <= self.warmup < 1:
            raise SslTrainingError("weight_decay and warmup must be in [0, 1)")

    def lr_at(self, step: int) -> float:
        """Learning rate of ``step``: linear warm-up, then cosine decay to 0."""
        warm = max(1, round(self.warmup * self.steps))
        if step < warm:
            return self.lr * (step + 1) / warm
        done = (step - warm) / max(1, self.steps - warm)
        return self.lr * 0.5 * (1.0 + math.cos(math.pi * done))


@dataclass
class SslHistory:
    """The loss of every step and the wall time."""

    losses: list[float] = field(default_factory=list)
    seconds: float = 0.0

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


def nt_xent(z: torch.Tensor, temperature: float) -> torch.Tensor:
    """NT-Xent of ``(2B, D)`` unit vectors whose rows b and b + B are the positive pairs."""
    n = z.shape[0] // 2
    sim = z @ z.T / temperature
    sim = sim.masked_fill(torch.eye(2 * n, dtype=torch.bool), float("-inf"))
    target = torch.cat([torch.arange(n, 2 * n), torch.arange(0, n)])
    return F.cross_entropy(sim, target)


def views(
    ds: SslDataset,
    index: np.ndarray,
    seed_index: np.ndarray,
    ends: np.ndarray,
    aware: bool,
    arch: Architecture,
    symmetries: np.ndarray | None = None,
) -> torch.Tensor:
    """Inputs ``(B, C, G, G)`` of runs ``(index[b], seed_index[b])``, windows ending at ``ends``,
    each turned by ``symmetries[b]`` (0..7; default none) in the world before it is captured."""
    sym = np.zeros(len(index), dtype=np.int64) if symmetries is None else symmetries
    if aware and arch.n_types != 2:  # another model's types: M channel sets per slice
        from swarmatlas.representations.typed_motion import typed_density_slices_batch

        return torch.from_numpy(
            typed_density_slices_batch(
                ds.world_positions(index, seed_index),
                np.ascontiguousarray(ds.types[index]),
                np.ascontiguousarray(ends, dtype=np.int64),
                WINDOW_FRAMES,
                arch.n_types,
                arch.slices,
                arch.grid,
                np.ascontiguousarray(sym, dtype=np.int64),
            )
        )
    x = density_slices_batch(
        ds.world_positions(index, seed_index),
        np.ascontiguousarray(ds.types[index]),
        np.ascontiguousarray(ends, dtype=np.int64),
        WINDOW_FRAMES,
        aware,
        arch.slices,
        arch.grid,
        np.ascontiguousarray(sym, dtype=np.int64),
    )
    return torch.from_numpy(x)


def _draw(
    ds: SslDataset, pool: np.ndarray, cfg: SslConfig, rng: np.random.Generator, batch: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The 2B views of a step: genome indices, seed indices and window ends, ``(2B,)`` each.

    Views b and b + B are the same genome at two different seeds (when there are several).
    """
    n_seeds, frames = ds.positions.shape[1], ds.positions.shape[2]
    index = pool[rng.choice(pool.size, size=batch, replace=False)]
    first = rng.integers(0, n_seeds, size=batch)
    second = (first + rng.integers(1, n_seeds, size=batch)) % n_seeds if n_seeds > 1 else first
    lo = WINDOW_FRAMES if cfg.time_shift else frames
    ends = rng.integers(lo, frames + 1, size=2 * batch)
    return np.concatenate([index, index]), np.concatenate([first, second]), ends


def train_ssl(
    ds: SslDataset,
    arch: Architecture,
    *,
    seed: int = 0,
    config: SslConfig | None = None,
    genomes: np.ndarray | None = None,
    on_step: Callable[[int, float, float], None] | None = None,
) -> tuple[SslNet, SslHistory]:
    """Train one network (``arch.aware`` picks the variant) on ``ds``.

    Args:
        genomes: indices of the genomes to train on (default all; the CLI holds some out).
        on_step: ``on_step(step, loss, lr)`` after every step.
    """
    cfg = config or SslConfig()
    pool = np.arange(len(ds)) if genomes is None else np.asarray(genomes, dtype=np.int64)
    if ds.positions.shape[2] < WINDOW_FRAMES:
        raise SslTrainingError(f"dataset runs hold fewer than {WINDOW_FRAMES} frames")
    batch = min(cfg.batch_size, pool.size)
    if batch < 2:
        raise SslTrainingError(f"need at least 2 genomes to train, got {pool.size}")
    torch.set_num_threads(cfg.threads)
    torch.use_deterministic_algorithms(True, warn_only=True)
    net = new_net(arch, seed)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    rng = derive_rng(seed, Purpose.TRAINING_SSL)
    hist = SslHistory()
    start = time.perf_counter()
    net.train()
    for step in range(cfg.steps):
        lr = cfg.lr_at(step)
        for group in opt.param_groups:
            group["lr"] = lr
        index, seed_index, ends = _draw(ds, pool, cfg, rng, batch)
        turns = rng.integers(0, N_SYMMETRIES, size=2 * batch)
        x = views(ds, index, seed_index, ends, arch.aware, arch, turns)
        loss = nt_xent(net(x), cfg.temperature)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        value = float(loss.detach())
        hist.losses.append(value)
        if on_step is not None:
            on_step(step, value, lr)
    net.eval()
    hist.seconds = time.perf_counter() - start
    return net, hist


def retrieval_accuracy(vectors: np.ndarray, groups: np.ndarray) -> float:
    """Leave-one-out 1-NN accuracy of recovering each row's group: ``(M, D)``, ``(M,)``."""
    d = ((vectors[:, None, :] - vectors[None, :, :]) ** 2).sum(-1)
    np.fill_diagonal(d, np.inf)
    return float(np.mean(groups[np.argmin(d, axis=1)] == groups))


def held_out_retrieval(ds: SslDataset, net: SslNet, genomes: np.ndarray) -> float:
    """Same-genome retrieval across seeds on held-out genomes (final windows, no augmentation)."""
    n_seeds, frames = ds.positions.shape[1], ds.positions.shape[2]
    index = np.repeat(np.asarray(genomes, dtype=np.int64), n_seeds)
    seed_index = np.tile(np.arange(n_seeds), len(genomes))
    ends = np.full(index.size, frames)
    with torch.no_grad():
        v = net(views(ds, index, seed_index, ends, net.arch.aware, net.arch)).numpy()
    return retrieval_accuracy(v, index)

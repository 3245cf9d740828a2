"""Triplet training of the learned embedding (spec §9.3). Imports torch.

Stage 1, self-supervised: anchors are random dataset captures, the positive is the augmented
anchor (:mod:`swarmatlas.training.augment`), the negative another capture of the same batch
(a different index); triplet margin loss (L2, margin 1.0), Adam (eps 1e-6), the learning rate
multiplied by 0.75 every 11 epochs down to 2e-4 (what the reference's plateau scheduler did in
practice), early stop when the mean loss of the last 3 epochs is below 1e-4.

Stage 2, optional, human labels: anchor and positive share a label, the negative has another;
the "Random" class is never an anchor or a negative. The positive is the augmented anchor with
probability ``p_augment`` and otherwise a same-label capture with random flips.

Determinism: one ``torch.Generator`` and one NumPy generator seeded from ``seed`` drive every
draw, the model is initialised under ``torch.manual_seed(seed)``, deterministic algorithms are
requested and the thread count is fixed; with the same torch build, thread count and CPU the
weights come out with the same bytes (other CPUs or thread counts can differ in the last bits).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import torch
from torch.nn import functional as F  # noqa: N812 (the usual torch alias)

from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.training.augment import augment, random_flips
from swarmatlas.training.model import EmbeddingNet, new_model


class TrainingError(ValueError):
    """Bad training settings or data; the message names the field."""


@dataclass(frozen=True)
class TripletConfig:
    """Stage-1 settings (defaults: fits the 30-minute budget on 2 CPU cores)."""

    epochs: int = 80
    batch_size: int = 4096
    batches_per_epoch: int = 3
    lr: float = 3e-3
    lr_decay: float = 0.75
    lr_decay_every: int = 11
    min_lr: float = 2e-4
    margin: float = 1.0
    eps: float = 1e-6
    stop_loss: float = 1e-4
    threads: int = 2

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "batches_per_epoch", "lr_decay_every", "threads"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise TrainingError(f"{name} must be an integer >= 1, got {value!r}")
        for name in ("lr", "min_lr", "margin", "eps"):
            if not getattr(self, name) > 0:
                raise TrainingError(f"{name} must be > 0, got {getattr(self, name)!r}")
        if not 0 < self.lr_decay <= 1:
            raise TrainingError(f"lr_decay must be in (0, 1], got {self.lr_decay!r}")


@dataclass(frozen=True)
class LabelConfig:
    """Stage-2 settings (spec §9.3: 5,000 triplets per epoch)."""

    epochs: int = 20
    triplets_per_epoch: int = 5000
    batch_size: int = 1024
    lr: float = 1e-3
    margin: float = 1.0
    eps: float = 1e-6
    p_augment: float = 0.05
    threads: int = 2
    random_label: str = "Random"


@dataclass
class History:
    """Per-epoch mean losses and the wall time of a training stage."""

    losses: list[float] = field(default_factory=list)
    seconds: float = 0.0
    stopped_early: bool = False

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


def _setup(seed: int, threads: int) -> tuple[torch.Generator, np.random.Generator]:
    torch.set_num_threads(threads)
    torch.use_deterministic_algorithms(True, warn_only=True)
    gen = torch.Generator().manual_seed(seed)
    return gen, derive_rng(seed, Purpose.TRAINING_TRIPLETS)


def _tensor(images: np.ndarray) -> torch.Tensor:
    x = np.asarray(images)
    if x.ndim != 3 or x.shape[1:] != (50, 50):
        raise TrainingError(f"images must be (N, 50, 50), got {x.shape}")
    return torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32)).unsqueeze(1)


def train_self_supervised(
    images: np.ndarray,
    *,
    seed: int = 0,
    config: TripletConfig | None = None,
    model: EmbeddingNet | None = None,
    on_epoch: Callable[[int, float, float], None] | None = None,
) -> tuple[EmbeddingNet, History]:
    """Stage 1 on ``images (N, 50, 50)`` captures; returns the model and its history.

    ``on_epoch(epoch, mean_loss, lr)`` is called after every epoch.
    """
    cfg = config or TripletConfig()
    data = _tensor(images)
    n = data.shape[0]
    if n < 2:
        raise TrainingError(f"images: need at least 2 captures, got {n}")
    gen, _ = _setup(seed, cfg.threads)
    net = model if model is not None else new_model(seed)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, eps=cfg.eps)
    batch = min(cfg.batch_size, n)
    hist = History()
    start = time.perf_counter()
    net.train()
    for epoch in range(cfg.epochs):
        lr = max(cfg.min_lr, cfg.lr * cfg.lr_decay ** (epoch // cfg.lr_decay_every))
        for group in opt.param_groups:
            group["lr"] = lr
        total = 0.0
        for _ in range(cfg.batches_per_epoch):
            idx = torch.randperm(n, generator=gen)[:batch]
            anchor = data[idx]
            with torch.no_grad():
                positive = augment(anchor, gen)
            shift = int(torch.randint(1, batch, (1,), generator=gen))
            emb = net(torch.cat([anchor, positive]))
            emb_a, emb_p = emb[:batch], emb[batch:]
            # the negative of anchor i is anchor i - shift: another index of the same batch
            # (its embedding is the rolled anchor embeddings, no third forward pass needed)
            loss = F.triplet_margin_loss(
                emb_a, emb_p, emb_a.roll(shift, dims=0), margin=cfg.margin, p=2
            )
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += float(loss.detach())
        mean = total / cfg.batches_per_epoch
        hist.losses.append(mean)
        if on_epoch is not None:
            on_epoch(epoch, mean, lr)
        if len(hist.losses) >= 3 and float(np.mean(hist.losses[-3:])) < cfg.stop_loss:
            hist.stopped_early = True
            break
    net.eval()
    hist.seconds = time.perf_counter() - start
    return net, hist


def _class_triplets(
    classes: np.ndarray, random_class: int | None, count: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``count`` (anchor, same-class, other-class) index triples ``(count,)`` each."""
    usable = np.array([c for c in np.unique(classes) if c != random_class])
    if usable.size < 2:
        raise TrainingError(
            "labels: need at least two labels besides the random class to form triplets, "
            f"got {usable.size}"
        )
    members = {int(c): np.nonzero(classes == c)[0] for c in usable}
    pool = np.concatenate([members[int(c)] for c in usable])
    anchors = rng.choice(pool, size=count)
    positives = np.empty(count, dtype=np.int64)
    negatives = np.empty(count, dtype=np.int64)
    for i, a in enumerate(anchors):
        c = int(classes[a])
        positives[i] = rng.choice(members[c])
        other = usable[usable != c]
        negatives[i] = rng.choice(members[int(rng.choice(other))])
    return anchors, positives, negatives


def train_with_labels(
    model: EmbeddingNet,
    images: np.ndarray,
    labels: list[str],
    *,
    seed: int = 0,
    config: LabelConfig | None = None,
    on_epoch: Callable[[int, float, float], None] | None = None,
) -> tuple[EmbeddingNet, History]:
    """Stage 2: fine-tune ``model`` on labelled captures ``images (M, 50, 50)``, ``labels (M,)``."""
    cfg = config or LabelConfig()
    data = _tensor(images)
    if len(labels) != data.shape[0]:
        raise TrainingError(f"labels: {len(labels)} labels for {data.shape[0]} captures")
    names = sorted(set(labels))
    classes = np.array([names.index(x) for x in labels])
    random_class = names.index(cfg.random_label) if cfg.random_label in names else None
    gen, rng = _setup(seed, cfg.threads)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, eps=cfg.eps)
    hist = History()
    start = time.perf_counter()
    model.train()
    for epoch in range(cfg.epochs):
        a_idx, p_idx, n_idx = _class_triplets(classes, random_class, cfg.triplets_per_epoch, rng)
        total, batches = 0.0, 0
        for lo in range(0, cfg.triplets_per_epoch, cfg.batch_size):
            sl = slice(lo, lo + cfg.batch_size)
            anchor = data[torch.from_numpy(a_idx[sl])]
            with torch.no_grad():
                if rng.random() < cfg.p_augment:
                    positive = augment(anchor, gen)
                else:
                    positive = random_flips(data[torch.from_numpy(p_idx[sl])], gen)
            negative = data[torch.from_numpy(n_idx[sl])]
            loss = F.triplet_margin_loss(
                model(anchor), model(positive), model(negative), margin=cfg.margin, p=2
            )
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += float(loss.detach())
            batches += 1
        hist.losses.append(total / batches)
        if on_epoch is not None:
            on_epoch(epoch, hist.losses[-1], cfg.lr)
    model.eval()
    hist.seconds = time.perf_counter() - start
    return model, hist

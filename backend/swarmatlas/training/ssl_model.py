"""The self-supervised embedding's network in torch, and its export to the NumPy weights file.

:class:`SslNet` is the architecture :mod:`swarmatlas.representations._convnet` runs without
torch: 3 x 3 convolutions (padding 1, ReLU), per-channel spatial mean and max concatenated,
dense layers with ReLU between them, and the output divided by its norm. The parameter names
(``conv1.weight`` ... ``fc2.bias``) are the ones the NumPy side reads, under a prefix per
network. Imports torch.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F  # noqa: N812 (the usual torch alias)

from swarmatlas.render.motion import GRID, SLICES, n_channels


@dataclass(frozen=True)
class Architecture:
    """Layer sizes of one network (the defaults are the shipped ones).

    ``n_types``: the type count M of a type-aware network's input (``M * slices`` channels,
    :mod:`swarmatlas.representations.typed_motion`); 2 is the paper's.
    """

    aware: bool
    widths: tuple[int, ...] = (16, 32, 48)
    strides: tuple[int, ...] = (2, 2, 1)
    hidden: tuple[int, ...] = (128,)
    dim: int = 32
    grid: int = GRID
    slices: int = SLICES
    n_types: int = 2

    @property
    def in_channels(self) -> int:
        if self.aware and self.n_types != 2:
            return self.n_types * self.slices
        return n_channels(self.aware, self.slices)

    def meta(self) -> dict[str, Any]:
        """What the NumPy side needs besides the arrays (stored as ``{prefix}meta``); the
        paper's two types leave ``n_types`` out (the meta of the shipped weights)."""
        meta = {**asdict(self), "normalise": True, "in_channels": self.in_channels}
        if self.n_types == 2:
            del meta["n_types"]
        return meta


class SslNet(nn.Module):
    """``(B, C, G, G)`` time-sliced captures -> ``(B, dim)`` unit vectors."""

    def __init__(self, arch: Architecture) -> None:
        super().__init__()
        if len(arch.widths) != len(arch.strides):
            raise ValueError("one stride per convolution")
        self.arch = arch
        channels = arch.in_channels
        for i, (width, stride) in enumerate(zip(arch.widths, arch.strides, strict=True), 1):
            setattr(self, f"conv{i}", nn.Conv2d(channels, width, 3, stride=stride, padding=1))
            channels = width
        width = 2 * channels
        for j, out in enumerate((*arch.hidden, arch.dim), 1):
            setattr(self, f"fc{j}", nn.Linear(width, out))
            width = out

    def _layers(self, kind: str, count: int) -> list[nn.Module]:
        return [getattr(self, f"{kind}{i}") for i in range(1, count + 1)]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        for conv in self._layers("conv", len(self.arch.widths)):
            x = F.relu(conv(x))
        h = torch.cat([x.mean(dim=(2, 3)), x.amax(dim=(2, 3))], dim=1)
        dense = self._layers("fc", len(self.arch.hidden) + 1)
        for j, fc in enumerate(dense):
            h = fc(h)
            if j < len(dense) - 1:
                h = F.relu(h)
        return F.normalize(h, dim=1, eps=1e-12)


def new_net(arch: Architecture, seed: int) -> SslNet:
    """A freshly initialised network (torch's default init) from ``seed``."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return SslNet(arch)


def export_params(net: SslNet, prefix: str) -> dict[str, np.ndarray]:
    """``{prefix}{name}`` -> float32 arrays, plus ``{prefix}meta`` (a JSON string)."""
    out: dict[str, np.ndarray] = {
        f"{prefix}{name}": t.detach().cpu().numpy().astype(np.float32)
        for name, t in net.state_dict().items()
    }
    out[f"{prefix}meta"] = np.array(json.dumps(net.arch.meta(), sort_keys=True))
    return out


def import_net(params: Mapping[str, np.ndarray], prefix: str) -> SslNet:
    """Rebuild the torch network ``prefix`` from exported parameters (strict)."""
    meta = json.loads(str(np.asarray(params[f"{prefix}meta"])))
    arch = Architecture(
        aware=bool(meta["aware"]),
        widths=tuple(meta["widths"]),
        strides=tuple(meta["strides"]),
        hidden=tuple(meta["hidden"]),
        dim=int(meta["dim"]),
        grid=int(meta["grid"]),
        slices=int(meta["slices"]),
        n_types=int(meta.get("n_types", 2)),
    )
    net = SslNet(arch)
    state = {
        k[len(prefix) :]: torch.from_numpy(np.asarray(v))
        for k, v in params.items()
        if k.startswith(prefix) and k != f"{prefix}meta"
    }
    net.load_state_dict(state)
    return net.eval()


def save_ssl_weights(
    path: str | os.PathLike[str],
    nets: Sequence[tuple[str, SslNet]],
    card: dict[str, Any] | None = None,
) -> Path:
    """Write the ``.npz`` of ``(prefix, net)`` pairs and, with ``card``, the ``.json`` beside it."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    params: dict[str, np.ndarray] = {}
    for prefix, net in nets:
        params.update(export_params(net, prefix))
    with open(out, "wb") as fh:
        np.savez_compressed(fh, **params)  # type: ignore[arg-type]
    if card is not None:
        out.with_suffix(".json").write_text(
            json.dumps(card, indent=2, sort_keys=True) + "\n", encoding="utf-8"
        )
    return out

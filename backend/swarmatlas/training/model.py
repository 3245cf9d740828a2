"""The learned embedding network in torch (spec §9.1) and its export to the NumPy weights file.

The parameter names are the ones :mod:`swarmatlas.representations._cnn` reads, so the exported
``.npz`` runs without PyTorch. Imports torch.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from swarmatlas.representations._cnn import (
    EMBED_DIM,
    FLAT,
    HIDDEN,
    INPUT_SCALE,
    LEAKY_SLOPE,
    PARAM_SHAPES,
)


class EmbeddingNet(nn.Module):
    """``(B, 1, 50, 50)`` captures (0..255) -> ``(B, 5)`` embeddings."""

    def __init__(self) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(1, 1, 3)
        self.conv2 = nn.Conv2d(1, 1, 3)
        self.conv3 = nn.Conv2d(1, 1, 3)
        self.fc1 = nn.Linear(FLAT, HIDDEN[0])
        self.fc2 = nn.Linear(HIDDEN[0], HIDDEN[1])
        self.fc3 = nn.Linear(HIDDEN[1], EMBED_DIM)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = x * INPUT_SCALE
        for conv in (self.conv1, self.conv2, self.conv3):
            assert conv.bias is not None
            x = nn.functional.leaky_relu(_conv3x3(x, conv.weight, conv.bias), LEAKY_SLOPE)
        x = torch.flatten(x, 1)
        x = torch.relu(self.fc1(x))
        x = torch.relu(self.fc2(x))
        return self.fc3(x)


def _conv3x3(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
    """Valid 3 x 3 cross-correlation of ``(B, 1, H, W)`` with one kernel.

    Runs as a depthwise convolution (the batch as channels, the one kernel shared), which is
    the same operation as ``Conv2d(1, 1, 3)`` but about 3x faster on this CPU build of torch.
    """
    b, _, h, w = x.shape
    y = nn.functional.conv2d(
        x.reshape(1, b, h, w), weight.expand(b, 1, 3, 3), bias.expand(b), groups=b
    )
    return y.reshape(b, 1, h - 2, w - 2)


def init_weights(model: EmbeddingNet) -> EmbeddingNet:
    """Start from smoothing kernels (positive, summing to about 1) and He-initialised layers.

    torch's default init makes this network nearly constant on the mostly-black captures (the
    embeddings of different captures differ by ~1e-7 and triplet training stalls at loss =
    margin); a blur-like start keeps the lit pixels' signal through the three convolutions.
    """
    with torch.no_grad():
        for conv in (model.conv1, model.conv2, model.conv3):
            conv.weight.uniform_(0.5 / 9, 1.5 / 9)
            assert conv.bias is not None
            conv.bias.zero_()
        for fc in (model.fc1, model.fc2, model.fc3):
            nn.init.kaiming_normal_(fc.weight, nonlinearity="relu")
            fc.bias.zero_()
    return model


def new_model(seed: int) -> EmbeddingNet:
    """A freshly initialised network (:func:`init_weights`) from ``seed``."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return init_weights(EmbeddingNet())


def export_params(model: EmbeddingNet) -> dict[str, np.ndarray]:
    """The parameters as float32 NumPy arrays, keyed as :data:`PARAM_SHAPES`."""
    state = model.state_dict()
    out = {name: state[name].detach().cpu().numpy().astype(np.float32) for name in PARAM_SHAPES}
    for name, shape in PARAM_SHAPES.items():
        assert out[name].shape == shape, name
    return out


def load_params(model: EmbeddingNet, params: dict[str, np.ndarray]) -> EmbeddingNet:
    """Copy NumPy parameters (e.g. a shipped ``.npz``) into ``model``; strict."""
    model.load_state_dict({k: torch.from_numpy(np.asarray(v)) for k, v in params.items()})
    return model


def save_weights(
    path: str | os.PathLike[str], model: EmbeddingNet, card: dict[str, Any] | None = None
) -> Path:
    """Write the ``.npz`` (and, with ``card``, a ``.json`` card beside it with the same stem)."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "wb") as fh:
        np.savez_compressed(fh, **export_params(model))  # type: ignore[arg-type]
    if card is not None:
        out.with_suffix(".json").write_text(
            json.dumps(card, indent=2, sort_keys=True) + "\n", encoding="utf-8"
        )
    return out

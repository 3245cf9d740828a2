"""NumPy inference of the self-supervised embedding's small CNN, no PyTorch needed.

Architecture (read from the weights): convolutions ``conv1 .. convL``, each 3 x 3 with padding 1
and its own stride, followed by ReLU; then per channel the spatial mean and the spatial max,
concatenated (``[mean(C), max(C)]``); then dense layers ``fc1 .. fcM`` with ReLU between them
(none after the last); then, when the weights say so, division by the Euclidean norm.

Parameters carry the torch names of :class:`swarmatlas.training.ssl_model.SslNet`, with a prefix
per network (``"agnostic."`` or ``"aware."``) so one ``.npz`` holds both: ``conv{i}.weight
(Co, Ci, 3, 3)``, ``conv{i}.bias (Co,)``, ``fc{j}.weight (Out, In)``, ``fc{j}.bias (Out,)``;
plus ``{prefix}meta``: a JSON string ``{"strides": [...], "grid": G, "slices": K,
"normalise": bool, ...}``.

Every matrix product is one BLAS call per input with fixed shapes (stacked ``np.matmul``), and
every reduction runs along one input's own axis, so an input's vector never depends on the rest
of the batch (the representation contract); the module is tested against the slow
:func:`forward_reference` and against torch's forward.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view


class ConvNetError(ValueError):
    """Weights or inputs that do not fit; the message names the parameter."""


@dataclass(frozen=True)
class ConvLayer:
    """``weight (9 Ci, Co) float32`` in (ci, i, j) row order, ``bias (Co,)``, ``stride``."""

    weight: np.ndarray
    bias: np.ndarray
    stride: int


@dataclass(frozen=True)
class ConvNet:
    """A validated network: ``in_channels`` x ``grid`` x ``grid`` inputs -> ``dim`` numbers."""

    convs: tuple[ConvLayer, ...]
    dense: tuple[tuple[np.ndarray, np.ndarray], ...]  # (weight.T (In, Out), bias (Out,))
    in_channels: int
    grid: int
    normalise: bool
    meta: dict[str, Any]

    @property
    def dim(self) -> int:
        return int(self.dense[-1][1].shape[0])


def _array(params: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    if name not in params:
        raise ConvNetError(f"ssl weights: missing parameter {name!r}")
    a = np.asarray(params[name], dtype=np.float32)
    if not np.all(np.isfinite(a)):
        raise ConvNetError(f"ssl weights: {name} holds NaN or infinite values")
    return a


def _count(params: Mapping[str, np.ndarray], prefix: str, kind: str) -> int:
    n = 0
    while f"{prefix}{kind}{n + 1}.weight" in params:
        n += 1
    return n


def check_net(params: Mapping[str, np.ndarray], prefix: str) -> ConvNet:
    """Validate the network ``prefix`` of a name -> array mapping (see module doc).

    Raises:
        ConvNetError: a missing parameter or meta, shapes that do not chain, non-finite values.
    """
    key = f"{prefix}meta"
    if key not in params:
        raise ConvNetError(f"ssl weights: no network {prefix.rstrip('.')!r} ({key} missing)")
    try:
        meta = json.loads(str(np.asarray(params[key])))
        strides = [int(s) for s in meta["strides"]]
        grid = int(meta["grid"])
    except (ValueError, KeyError, TypeError) as exc:
        raise ConvNetError(f"ssl weights: {key} is not valid: {exc}") from None
    n_conv, n_fc = _count(params, prefix, "conv"), _count(params, prefix, "fc")
    if n_conv != len(strides) or n_conv < 1 or n_fc < 1:
        raise ConvNetError(
            f"ssl weights: {prefix!r} has {n_conv} convolutions for {len(strides)} strides "
            f"and {n_fc} dense layers"
        )
    convs = []
    channels = in_channels = -1
    for i, stride in enumerate(strides, start=1):
        w = _array(params, f"{prefix}conv{i}.weight")
        b = _array(params, f"{prefix}conv{i}.bias")
        if w.ndim != 4 or w.shape[2:] != (3, 3) or b.shape != (w.shape[0],) or stride < 1:
            raise ConvNetError(f"ssl weights: {prefix}conv{i} has shape {w.shape} / {b.shape}")
        if channels not in (-1, w.shape[1]):
            raise ConvNetError(f"ssl weights: {prefix}conv{i} takes {w.shape[1]}, got {channels}")
        in_channels = w.shape[1] if in_channels < 0 else in_channels
        channels = w.shape[0]
        flat = np.ascontiguousarray(w.reshape(w.shape[0], -1).T)  # (Ci * 9, Co)
        convs.append(ConvLayer(flat, b, stride))
    dense = []
    width = 2 * channels
    for j in range(1, n_fc + 1):
        w = _array(params, f"{prefix}fc{j}.weight")
        b = _array(params, f"{prefix}fc{j}.bias")
        if w.ndim != 2 or w.shape[1] != width or b.shape != (w.shape[0],):
            raise ConvNetError(
                f"ssl weights: {prefix}fc{j} has shape {w.shape}, expected (*, {width})"
            )
        dense.append((np.ascontiguousarray(w.T), b))
        width = w.shape[0]
    return ConvNet(
        tuple(convs), tuple(dense), in_channels, grid, bool(meta.get("normalise", False)), meta
    )


def check_inputs(net: ConvNet, images: np.ndarray) -> np.ndarray:
    """``(B, C, G, G)`` inputs as a contiguous float32 array (raises ConvNetError otherwise)."""
    x = np.asarray(images)
    want = (net.in_channels, net.grid, net.grid)
    if x.ndim != 4 or x.shape[1:] != want:
        raise ConvNetError(
            f"inputs must have shape (B, {', '.join(map(str, want))}), got {x.shape}"
        )
    if not np.issubdtype(x.dtype, np.floating) and not np.issubdtype(x.dtype, np.integer):
        raise ConvNetError(f"inputs must be numbers, got dtype {x.dtype}")
    return np.ascontiguousarray(x, dtype=np.float32)


#: Inputs embedded per chunk (bounds the im2col buffers: ~100 KB an input).
CHUNK = 128


def _conv(x: np.ndarray, layer: ConvLayer) -> np.ndarray:
    """``(B, H, W, Ci) -> (B, Ho, Wo, Co)`` channels last: 3 x 3 convolution, padding 1, ReLU.

    One ``(Ho Wo, 9 Ci) @ (9 Ci, Co)`` product per input (a stacked ``np.matmul`` calls BLAS
    once per input with the same shapes whatever the batch, so a row never depends on the
    rest of the batch).
    """
    s = layer.stride
    padded = np.pad(x, ((0, 0), (1, 1), (1, 1), (0, 0)))
    win = sliding_window_view(padded, (3, 3), axis=(1, 2))[:, ::s, ::s]  # (B, Ho, Wo, Ci, 3, 3)
    b, ho, wo = win.shape[:3]
    y = np.matmul(win.reshape(b, ho * wo, -1), layer.weight)
    y += layer.bias
    np.maximum(y, 0.0, out=y)
    return y.reshape(b, ho, wo, -1)


def _chunk(net: ConvNet, x: np.ndarray) -> np.ndarray:
    """``(B, C, G, G)`` float32 -> ``(B, dim)`` float32."""
    h = np.ascontiguousarray(x.transpose(0, 2, 3, 1))
    for layer in net.convs:
        h = _conv(h, layer)
    flat = h.reshape(h.shape[0], -1, h.shape[3])
    v = np.concatenate([flat.mean(axis=1), flat.max(axis=1)], axis=1)
    for j, (wt, bias) in enumerate(net.dense):
        v = np.matmul(v[:, None, :], wt)[:, 0] + bias
        if j < len(net.dense) - 1:
            v = np.maximum(v, 0.0)
    if net.normalise:
        v = v / np.maximum(np.sqrt(np.sum(v * v, axis=1, keepdims=True)), 1e-12)
    return v


def forward(net: ConvNet, images: np.ndarray) -> np.ndarray:
    """Embed inputs: ``(B, C, G, G)`` -> ``(B, dim) float64`` (computed in float32)."""
    x = check_inputs(net, images)
    out = np.empty((x.shape[0], net.dim))
    for lo in range(0, x.shape[0], CHUNK):
        out[lo : lo + CHUNK] = _chunk(net, x[lo : lo + CHUNK])
    return out


def forward_reference(net: ConvNet, images: np.ndarray) -> np.ndarray:
    """Slow, obviously-correct float64 version of :func:`forward` (tests only)."""
    x = check_inputs(net, images).astype(np.float64)
    for layer in net.convs:
        co = layer.weight.shape[1]
        k = layer.weight.T.reshape(co, -1, 3, 3).astype(np.float64)
        padded = np.pad(x, ((0, 0), (0, 0), (1, 1), (1, 1)))
        s = layer.stride
        h = (x.shape[2] - 1) // s + 1
        w = (x.shape[3] - 1) // s + 1
        y = np.zeros((x.shape[0], co, h, w))
        for r in range(h):
            for c in range(w):
                patch = padded[:, :, r * s : r * s + 3, c * s : c * s + 3]
                y[:, :, r, c] = np.einsum("bkij,okij->bo", patch, k)
        x = np.maximum(y + layer.bias[None, :, None, None], 0.0)
    hid = np.concatenate([x.mean(axis=(2, 3)), x.max(axis=(2, 3))], axis=1)
    for j, (wt, b) in enumerate(net.dense):
        hid = hid @ wt.astype(np.float64) + b
        if j < len(net.dense) - 1:
            hid = np.maximum(hid, 0.0)
    if net.normalise:
        hid = hid / np.maximum(np.linalg.norm(hid, axis=1, keepdims=True), 1e-12)
    return hid

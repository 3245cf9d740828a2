"""NumPy/numba inference of the learned embedding network (spec §9.1), no PyTorch needed.

Architecture (input one 50 x 50 channel, scaled by :data:`INPUT_SCALE`):
three Conv2d(1 -> 1, 3 x 3, stride 1, no padding) each followed by LeakyReLU(0.01)
(50 -> 48 -> 46 -> 44), flatten to 1,936 (row-major, as torch's ``flatten``), then
Linear(1936, 256) + ReLU, Linear(256, 64) + ReLU, Linear(64, 5).

The forward pass is one ``@njit`` kernel, parallel over images. Each image is computed alone in a
fixed summation order, so an image's vector never depends on the rest of the batch or on the
thread count (the representation contract), and the kernel is tested against the slow,
obviously-correct :func:`forward_reference` and against torch's forward of the same weights.

Weights are a mapping with the torch parameter names of
:class:`swarmatlas.training.model.EmbeddingNet`: ``conv1.weight (1, 1, 3, 3)``, ``conv1.bias
(1,)`` (same for conv2, conv3), ``fc1.weight (256, 1936)``, ``fc1.bias (256,)``, ``fc2.weight
(64, 256)``, ``fc2.bias (64,)``, ``fc3.weight (5, 64)``, ``fc3.bias (5,)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

IMAGE_SIZE = 50
EMBED_DIM = 5
#: Captures (0..255) are multiplied by this before the first convolution. The reference fed raw
#: 0..255 values; we retrain, and unit-range inputs train stably (docs/tasks/train.md).
INPUT_SCALE = 1.0 / 255.0
LEAKY_SLOPE = 0.01
HIDDEN = (256, 64)
FLAT = (IMAGE_SIZE - 6) ** 2  # 44 * 44 = 1936

#: name -> shape of every parameter the network needs.
PARAM_SHAPES: dict[str, tuple[int, ...]] = {
    "conv1.weight": (1, 1, 3, 3),
    "conv1.bias": (1,),
    "conv2.weight": (1, 1, 3, 3),
    "conv2.bias": (1,),
    "conv3.weight": (1, 1, 3, 3),
    "conv3.bias": (1,),
    "fc1.weight": (HIDDEN[0], FLAT),
    "fc1.bias": (HIDDEN[0],),
    "fc2.weight": (HIDDEN[1], HIDDEN[0]),
    "fc2.bias": (HIDDEN[1],),
    "fc3.weight": (EMBED_DIM, HIDDEN[1]),
    "fc3.bias": (EMBED_DIM,),
}


class WeightsError(ValueError):
    """Weights that do not fit the architecture; the message names the parameter."""


@dataclass(frozen=True)
class CnnWeights:
    """Validated float64 weights, laid out for the kernel.

    Attributes:
        conv: ``(3, 3, 3)`` the three 3 x 3 kernels; conv_bias: ``(3,)``.
        w1t: ``(1936, 256)`` = fc1.weight transposed (so the kernel reads rows contiguously);
        b1: ``(256,)``; w2t: ``(256, 64)``; b2: ``(64,)``; w3t: ``(64, 5)``; b3: ``(5,)``.
    """

    conv: np.ndarray
    conv_bias: np.ndarray
    w1t: np.ndarray
    b1: np.ndarray
    w2t: np.ndarray
    b2: np.ndarray
    w3t: np.ndarray
    b3: np.ndarray


def check_weights(params: Mapping[str, np.ndarray]) -> CnnWeights:
    """Validate a name -> array mapping and return kernel-ready :class:`CnnWeights`.

    Raises:
        WeightsError: a missing or extra parameter, a wrong shape, or non-finite values.
    """
    missing = sorted(set(PARAM_SHAPES) - set(params))
    extra = sorted(set(params) - set(PARAM_SHAPES))
    if missing or extra:
        raise WeightsError(
            f"embedding weights: missing {missing or 'none'}, unexpected {extra or 'none'}; "
            f"expected exactly {sorted(PARAM_SHAPES)}"
        )
    arrays: dict[str, np.ndarray] = {}
    for name, shape in PARAM_SHAPES.items():
        a = np.asarray(params[name], dtype=np.float64)
        if a.shape != shape:
            raise WeightsError(f"embedding weights: {name} has shape {a.shape}, expected {shape}")
        if not np.all(np.isfinite(a)):
            raise WeightsError(f"embedding weights: {name} holds NaN or infinite values")
        arrays[name] = a
    conv = np.stack([arrays[f"conv{i}.weight"][0, 0] for i in (1, 2, 3)])
    conv_bias = np.array([arrays[f"conv{i}.bias"][0] for i in (1, 2, 3)])
    return CnnWeights(
        conv=np.ascontiguousarray(conv),
        conv_bias=conv_bias,
        w1t=np.ascontiguousarray(arrays["fc1.weight"].T),
        b1=arrays["fc1.bias"],
        w2t=np.ascontiguousarray(arrays["fc2.weight"].T),
        b2=arrays["fc2.bias"],
        w3t=np.ascontiguousarray(arrays["fc3.weight"].T),
        b3=arrays["fc3.bias"],
    )


def load_weights(path: object) -> CnnWeights:
    """Read an ``.npz`` of the parameters (see module doc) and validate it."""
    try:
        with np.load(path, allow_pickle=False) as data:  # type: ignore[arg-type]
            params = {k: data[k] for k in data.files}
    except FileNotFoundError:
        raise WeightsError(f"embedding weights file {path} does not exist") from None
    except (OSError, ValueError) as exc:
        raise WeightsError(f"embedding weights file {path} is not a readable .npz: {exc}") from None
    return check_weights(params)


@njit(cache=True)
def _conv_leaky(x: np.ndarray, k: np.ndarray, bias: float, slope: float) -> np.ndarray:
    """``(H, W) -> (H - 2, W - 2)`` valid 3 x 3 cross-correlation + bias + LeakyReLU."""
    h, w = x.shape
    out = np.empty((h - 2, w - 2))
    for r in range(h - 2):
        for c in range(w - 2):
            acc = bias
            for i in range(3):
                for j in range(3):
                    acc += k[i, j] * x[r + i, c + j]
            out[r, c] = acc if acc >= 0.0 else slope * acc
    return out


@njit(cache=True)
def _dense(x: np.ndarray, wt: np.ndarray, b: np.ndarray, relu: bool) -> np.ndarray:
    """``(K,) @ (K, M) + (M,)``, summed over K in order (vectorised over M, no reassociation)."""
    n_in, n_out = wt.shape
    acc = b.copy()
    for k in range(n_in):
        xk = x[k]
        if xk != 0.0:
            for m in range(n_out):
                acc[m] += xk * wt[k, m]
    if relu:
        for m in range(n_out):
            if acc[m] < 0.0:
                acc[m] = 0.0
    return acc


@njit(cache=True, parallel=True)
def _forward(  # pragma: no cover - compiled
    images: np.ndarray,
    scale: float,
    slope: float,
    conv: np.ndarray,
    conv_bias: np.ndarray,
    w1t: np.ndarray,
    b1: np.ndarray,
    w2t: np.ndarray,
    b2: np.ndarray,
    w3t: np.ndarray,
    b3: np.ndarray,
) -> np.ndarray:
    n = images.shape[0]
    out = np.empty((n, w3t.shape[1]))
    for i in prange(n):
        x = images[i].astype(np.float64) * scale
        for layer in range(3):
            x = _conv_leaky(x, conv[layer], conv_bias[layer], slope)
        h = _dense(x.ravel(), w1t, b1, True)
        h = _dense(h, w2t, b2, True)
        out[i] = _dense(h, w3t, b3, False)
    return out


def check_images(images: np.ndarray) -> np.ndarray:
    """``(B, 50, 50)`` captures (any real dtype, values 0..255) as a contiguous array."""
    x = np.asarray(images)
    if x.ndim != 3 or x.shape[1:] != (IMAGE_SIZE, IMAGE_SIZE):
        raise WeightsError(
            f"images must have shape (B, {IMAGE_SIZE}, {IMAGE_SIZE}), got {tuple(x.shape)}"
        )
    if not (np.issubdtype(x.dtype, np.integer) or np.issubdtype(x.dtype, np.floating)):
        raise WeightsError(f"images must be numbers, got dtype {x.dtype}")
    return np.ascontiguousarray(x, dtype=np.float64)


def forward(weights: CnnWeights, images: np.ndarray) -> np.ndarray:
    """Embed captures: ``(B, 50, 50)`` values 0..255 -> ``(B, 5) float64``."""
    x = check_images(images)
    if x.shape[0] == 0:
        return np.zeros((0, EMBED_DIM))
    return _forward(
        x,
        INPUT_SCALE,
        LEAKY_SLOPE,
        weights.conv,
        weights.conv_bias,
        weights.w1t,
        weights.b1,
        weights.w2t,
        weights.b2,
        weights.w3t,
        weights.b3,
    )


def forward_reference(weights: CnnWeights, images: np.ndarray) -> np.ndarray:
    """Slow, obviously-correct NumPy version of :func:`forward` (tests only)."""
    x = check_images(images) * INPUT_SCALE
    for layer in range(3):
        k = weights.conv[layer]
        h, w = x.shape[1] - 2, x.shape[2] - 2
        y = np.full((x.shape[0], h, w), weights.conv_bias[layer])
        for i in range(3):
            for j in range(3):
                y = y + k[i, j] * x[:, i : i + h, j : j + w]
        x = np.where(y >= 0, y, LEAKY_SLOPE * y)
    flat = x.reshape(x.shape[0], -1)
    h1 = np.maximum(flat @ weights.w1t + weights.b1, 0.0)
    h2 = np.maximum(h1 @ weights.w2t + weights.b2, 0.0)
    return h2 @ weights.w3t + weights.b3

"""ResNet18 representations (spec §9.4 and the decisions table): 512-d ImageNet features.

- ``resnet``: the 50 x 50 grey capture repeated to 3 channels;
- ``resnet-aware``: the 50 x 50 RGB colour capture.

Preprocessing: 4x nearest-neighbour upscale to 200 x 200 (what an area resize does when
enlarging by an integer factor, spec §5.3), values / 255, ImageNet mean/std normalisation, the
network in eval mode (decisions table; the reference's train-mode BatchNorm is not copied),
output = the 512 global-average-pooled features. Images go through the network in chunks of
:data:`CHUNK`; in eval mode a row depends only on its image (checked in the tests: a batch and
its rows run alone give the same bytes on this CPU build of torch).

Needs PyTorch (``pip install "swarmatlas[torch]"`` or ``pip install torch==2.13.0``) and a
torchvision ResNet18 state-dict file (e.g. ``resnet18-f37072fd.pth``; nothing is downloaded),
given as ``weights=`` (a server's ``resnet_weights`` setting, the CLI's
``$SWARMATLAS_RESNET_WEIGHTS``: see :mod:`swarmatlas.representations.weights`). Without it,
building the representation fails at once with a message that says what to do.
"""

from __future__ import annotations

import importlib.util
import os
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swarmatlas.representations.base import RepresentationError, check_vectors
from swarmatlas.representations.weights import RESNET_ENV

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch

WEIGHTS_ENV = RESNET_ENV
FEATURE_DIM = 512
UPSCALE = 4  # 50 -> 200 pixels
CHUNK = 32
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)

INSTALL_HINT = (
    'install the optional extra: pip install "swarmatlas[torch]" (or pip install torch==2.13.0)'
)
WEIGHTS_HINT = (
    "put a torchvision ResNet18 ImageNet state-dict file (e.g. resnet18-f37072fd.pth) on this "
    f"machine and set {WEIGHTS_ENV}=/path/to/resnet18.pth (server setting: resnet_weights)"
)


def torch_available() -> bool:
    """Whether ``import torch`` can work (without importing it)."""
    try:
        return importlib.util.find_spec("torch") is not None
    except (ImportError, ValueError):
        return False


#: Torch threads of this process (None: torch's own choice); a worker sets 1 (one core).
_torch_threads: int | None = None


def limit_torch_threads(threads: int) -> None:
    """Run torch on ``threads`` threads in this process (a worker's initialiser: one core)."""
    global _torch_threads
    _torch_threads = int(threads)


def resolve_weights_path(weights: str | os.PathLike[str] | None) -> Path:
    """The state-dict file ``weights``.

    Raises:
        RepresentationError: none given, or the file does not exist (the message says how to
            provide it).
    """
    text = "" if weights is None else str(weights)
    if not text:
        raise RepresentationError(f"the resnet representations need weights: {WEIGHTS_HINT}")
    path = Path(text)
    if not path.is_file():
        raise RepresentationError(f"ResNet18 weights file {path} does not exist: {WEIGHTS_HINT}")
    return path


def _require_torch() -> Any:
    try:
        import torch
    except ImportError:
        raise RepresentationError(
            f"the resnet representations need PyTorch: {INSTALL_HINT}"
        ) from None
    # A worker process is one core (workers.tasks.init_worker says so): keep torch to it too.
    threads = _torch_threads
    if threads and torch.get_num_threads() != threads:
        torch.set_num_threads(threads)
    return torch


def load_state_dict_file(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a torchvision-format state dict (tensors only, ``weights_only=True``)."""
    torch = _require_torch()
    try:
        state = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a bad file
        raise RepresentationError(f"cannot read ResNet18 weights {path}: {exc}") from None
    if isinstance(state, dict) and "state_dict" in state and isinstance(state["state_dict"], dict):
        state = state["state_dict"]
    if not isinstance(state, dict):
        raise RepresentationError(f"{path} does not hold a state dict (got {type(state).__name__})")
    return dict(state)


def build_network(path: str | os.PathLike[str]) -> Any:
    """A :class:`~swarmatlas.representations._resnet18.ResNet18` in eval mode with the file's
    weights, loaded strictly (every torchvision name must be present, nothing extra)."""
    _require_torch()
    from swarmatlas.representations._resnet18 import ResNet18

    state = load_state_dict_file(path)
    fc = state.get("fc.weight")
    net = ResNet18(num_classes=int(fc.shape[0]) if fc is not None else 1000)
    try:
        net.load_state_dict(state, strict=True)
    except RuntimeError as exc:
        raise RepresentationError(
            f"{path} is not a torchvision ResNet18 state dict: {str(exc).splitlines()[0]}"
        ) from None
    net.eval()
    return net


@cache
def _cached_network(path: str, mtime_ns: int) -> Any:
    return build_network(path)


def write_random_state_dict(path: str | os.PathLike[str], *, seed: int = 0) -> Path:
    """Save a randomly initialised ResNet18 in the torchvision state-dict format (tests, CI)."""
    torch = _require_torch()
    from swarmatlas.representations._resnet18 import ResNet18

    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        net = ResNet18()
        # Non-trivial running statistics, so eval-mode normalisation is really exercised.
        for m in net.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.running_mean.uniform_(-0.1, 0.1)
                m.running_var.uniform_(0.5, 1.5)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.save(net.state_dict(), str(out))
    return out


def preprocess(images: np.ndarray) -> np.ndarray:
    """Captures -> network input ``(B, 3, 200, 200) float32``.

    Args:
        images: ``(B, 50, 50)`` grey (repeated to 3 channels) or ``(B, 50, 50, 3)`` RGB, 0..255.
    """
    x = np.asarray(images)
    if x.ndim == 3:
        x = np.repeat(x[..., None], 3, axis=-1)
    if x.ndim != 4 or x.shape[-1] != 3:
        raise RepresentationError(
            f"images must be (B, H, W) grey or (B, H, W, 3) RGB, got {tuple(x.shape)}"
        )
    x = x.astype(np.float32) / np.float32(255.0)
    x = np.repeat(np.repeat(x, UPSCALE, axis=1), UPSCALE, axis=2)
    mean = np.asarray(IMAGENET_MEAN, dtype=np.float32)
    std = np.asarray(IMAGENET_STD, dtype=np.float32)
    x = (x - mean) / std
    return np.ascontiguousarray(x.transpose(0, 3, 1, 2))


@dataclass(frozen=True)
class ResNetRepresentation:
    """ResNet18 features of the grey (``resnet``) or colour (``resnet-aware``) capture."""

    name: str
    type_aware: bool
    weights_path: str
    dim: int = FEATURE_DIM
    requires: frozenset[str] = field(default=frozenset({"trajectory", "capture"}))

    def network(self) -> Any:
        path = Path(self.weights_path)
        return _cached_network(str(path), path.stat().st_mtime_ns)

    def embed_images(self, images: np.ndarray) -> np.ndarray:
        """Captures (grey ``(B, 50, 50)`` or colour ``(B, 50, 50, 3)``) -> ``(B, 512) float64``."""
        torch = _require_torch()
        x = preprocess(images)
        net = self.network()
        out = np.empty((x.shape[0], self.dim))
        with torch.inference_mode():
            for i in range(0, x.shape[0], CHUNK):
                chunk = torch.from_numpy(x[i : i + CHUNK])
                out[i : i + CHUNK] = net.features(chunk).double().numpy()
        return check_vectors(self, out, x.shape[0])

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        from swarmatlas.representations.learned import batch_captures

        return self.embed_images(batch_captures(batch, colour=self.type_aware))


def _make(name: str, aware: bool, weights: str | os.PathLike[str] | None) -> ResNetRepresentation:
    _require_torch()
    path = resolve_weights_path(weights)
    rep = ResNetRepresentation(name, aware, str(path))
    rep.network()  # fail now, not at the first batch
    return rep


def resnet(weights: str | os.PathLike[str] | None = None) -> ResNetRepresentation:
    """The ``resnet`` representation (grey capture, 512-d) with the state dict ``weights``."""
    return _make("resnet", False, weights)


def resnet_aware(weights: str | os.PathLike[str] | None = None) -> ResNetRepresentation:
    """The ``resnet-aware`` representation (colour capture, 512-d) with the state dict
    ``weights``."""
    return _make("resnet-aware", True, weights)

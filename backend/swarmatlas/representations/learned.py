"""The learned embedding of Mattson & Brown (spec §9), retrained here, run in NumPy/numba.

- ``learned``: the 50 x 50 grey "timeless" capture -> the network -> 5 numbers.
- ``learned-aware`` (spec §9.4): from the 50 x 50 colour capture, R and G each with every value
  below :data:`AWARE_THRESHOLD` set to 0, C = R | G (bitwise OR of the uint8 channels); the
  vector is ``[emb(R) (5), emb(G) (5), emb(C) (5)]``.

The weights ship with the package (``data/learned_embedding.npz``, trained by
``swarmatlas train embedding``; its card ``data/learned_embedding.json`` says how). Another file
can be used by passing ``weights=`` (a server's ``learned_weights`` setting, the CLI's
``$SWARMATLAS_LEARNED_WEIGHTS``). PyTorch is never imported here.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING, Any

import numpy as np

from swarmatlas.representations._cnn import (
    EMBED_DIM,
    CnnWeights,
    WeightsError,
    forward,
    load_weights,
)
from swarmatlas.representations.base import RepresentationError, check_vectors
from swarmatlas.representations.shipped import ShippedWeights
from swarmatlas.representations.weights import LEARNED_ENV

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch

WEIGHTS_ENV = LEARNED_ENV
SHIPPED_WEIGHTS = "data/learned_embedding.npz"
SHIPPED_CARD = "data/learned_embedding.json"
#: Colour-channel threshold of the type-aware variant, applied after the 50 x 50 downsampling.
AWARE_THRESHOLD = 100


FILES = ShippedWeights(WEIGHTS_ENV, SHIPPED_WEIGHTS, SHIPPED_CARD)
shipped_weights_path = FILES.shipped_path
shipped_card = FILES.shipped_card
resolve_weights_path = FILES.resolve


@cache
def _cached_weights(path: str, mtime_ns: int) -> CnnWeights:
    return load_weights(path)


def get_weights(weights: str | os.PathLike[str] | None = None) -> CnnWeights:
    """Load (once per file version) and validate the embedding weights.

    Raises:
        RepresentationError: the file is missing or does not fit the architecture.
    """
    path = resolve_weights_path(weights)
    try:
        return _cached_weights(str(path), path.stat().st_mtime_ns)
    except FileNotFoundError:
        raise RepresentationError(
            f"learned embedding weights {path} not found; pass another file or set {WEIGHTS_ENV}"
        ) from None
    except WeightsError as exc:
        raise RepresentationError(str(exc)) from None


def aware_channels(colour: np.ndarray) -> np.ndarray:
    """Threshold the colour captures: ``(B, 50, 50, 3) uint8 -> (B, 3, 50, 50) uint8`` = R, G, R|G.

    Values below :data:`AWARE_THRESHOLD` in the red and green channels become 0 (spec §9.4).
    """
    c = np.asarray(colour)
    if c.ndim != 4 or c.shape[-1] != 3 or c.dtype != np.uint8:
        raise RepresentationError(
            f"colour captures must be (B, H, W, 3) uint8, got {c.shape} {c.dtype}"
        )
    red = np.where(c[..., 0] < AWARE_THRESHOLD, 0, c[..., 0]).astype(np.uint8)
    green = np.where(c[..., 1] < AWARE_THRESHOLD, 0, c[..., 1]).astype(np.uint8)
    return np.stack([red, green, red | green], axis=1)


def embed_grey(images: np.ndarray, weights: CnnWeights) -> np.ndarray:
    """``(B, 50, 50)`` grey captures -> ``(B, 5) float64``."""
    return forward(weights, images)


def embed_colour(colour: np.ndarray, weights: CnnWeights) -> np.ndarray:
    """``(B, 50, 50, 3) uint8`` colour captures -> ``(B, 15) float64`` [R(5), G(5), R|G(5)]."""
    chans = aware_channels(colour)
    b = chans.shape[0]
    flat = forward(weights, chans.reshape(b * 3, *chans.shape[2:]))
    return flat.reshape(b, 3 * EMBED_DIM)


def batch_captures(batch: SimulationBatch, *, colour: bool) -> np.ndarray:
    """The captures of a batch's trajectories: ``(B, 50, 50)`` grey or ``(B, 50, 50, 3)`` colour."""
    from swarmatlas.render.capture import capture_colour, capture_grey

    if batch.trajectories is None:
        raise RepresentationError(
            "this representation needs captures: simulate with trajectory=True"
        )
    grab = capture_colour if colour else capture_grey
    shape = (0, 50, 50, 3) if colour else (0, 50, 50)
    if not batch.trajectories:
        return np.zeros(shape, dtype=np.uint8)
    return np.stack([grab(capturable(t, colour=colour)) for t in batch.trajectories])


@dataclass(frozen=True)
class _CaptureView:
    positions: np.ndarray
    headings: np.ndarray
    sensors: np.ndarray
    types: np.ndarray


def capturable(traj: Any, *, colour: bool = False) -> Any:
    """The trajectory as the capture draws it (two types, one sensor bit).

    The capture draws one sensor ray along the heading, red when off and green when on, and a
    body per agent (white in the grey capture, whatever the type). A run of another capability
    model may have sensor states 0..3 (two sensors: the ray shows sensor 0's bit) and, in the
    grey capture, more than two types (drawn alike, so they are drawn as type A). A paper run
    (0/1 everywhere) is returned as it is, so its captures keep every byte. The colour capture
    is only used where the model has 2 types (representations.models).
    """
    sensors = np.asarray(traj.sensors)
    types = np.asarray(traj.types)
    wide_sensors = sensors.size > 0 and int(sensors.max()) > 1
    wide_types = types.size > 0 and int(types.max()) > 1
    if not (wide_sensors or wide_types):
        return traj
    if wide_types and colour:
        raise RepresentationError(
            "the colour capture draws type A red and type B green: it cannot show a run "
            f"with {int(types.max()) + 1} types (use a type-agnostic representation)"
        )
    return _CaptureView(
        np.asarray(traj.positions),
        np.asarray(traj.headings),
        (sensors & 1).astype(np.uint8) if wide_sensors else sensors,
        np.zeros_like(types) if wide_types else types,
    )


@dataclass(frozen=True)
class LearnedRepresentation:
    """The learned embedding; ``type_aware`` picks the 15-d colour variant."""

    name: str
    dim: int
    type_aware: bool
    weights_path: str | None = None
    requires: frozenset[str] = field(default=frozenset({"trajectory", "capture"}))

    def weights(self) -> CnnWeights:
        return get_weights(self.weights_path)

    def embed_images(self, images: np.ndarray) -> np.ndarray:
        """Captures -> ``(B, dim)``: grey ``(B, 50, 50)`` or, type-aware, ``(B, 50, 50, 3)``."""
        w = self.weights()
        out = embed_colour(images, w) if self.type_aware else embed_grey(images, w)
        return check_vectors(self, out, out.shape[0])

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        """``(B, dim) float64`` from the batch's trajectories (captured here)."""
        return self.embed_images(batch_captures(batch, colour=self.type_aware))


def learned(weights: str | os.PathLike[str] | None = None) -> LearnedRepresentation:
    """The ``learned`` representation (5-d); checks the weights load."""
    rep = LearnedRepresentation("learned", EMBED_DIM, False, _opt(weights))
    rep.weights()
    return rep


def learned_aware(weights: str | os.PathLike[str] | None = None) -> LearnedRepresentation:
    """The ``learned-aware`` representation (15-d); checks the weights load."""
    rep = LearnedRepresentation("learned-aware", 3 * EMBED_DIM, True, _opt(weights))
    rep.weights()
    return rep


def _opt(weights: str | os.PathLike[str] | None) -> str | None:
    return None if weights is None else str(weights)

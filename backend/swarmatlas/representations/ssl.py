"""The self-supervised embeddings ``ssl`` and ``ssl-aware``, run in NumPy.

Input: the time-sliced density capture of the run's last 160 ticks
(:mod:`swarmatlas.render.motion`): 8 slices of 20 ticks of every agent (``ssl``), or 8 slices
per type with type A and type B in their own channels (``ssl-aware``). A small CNN (trained
with SimCLR on random heterogeneous and homogeneous genomes,
:mod:`swarmatlas.training.contrastive`) maps it to a unit vector of 32 numbers; Euclidean
distances between them are what the search sees.

The weights of both networks ship with the package in one file (``data/ssl_embedding.npz``;
its card ``data/ssl_embedding.json`` says how they were made). Another file can be used by
passing ``weights=`` (a server's ``ssl_weights`` setting, the CLI's ``$SWARMATLAS_SSL_WEIGHTS``).
PyTorch is never imported here.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from swarmatlas.representations._convnet import ConvNet, ConvNetError, check_net, forward
from swarmatlas.representations.base import RepresentationError, check_vectors
from swarmatlas.representations.shipped import ShippedWeights
from swarmatlas.representations.weights import SSL_ENV

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch

WEIGHTS_ENV = SSL_ENV
SHIPPED_WEIGHTS = "data/ssl_embedding.npz"
SHIPPED_CARD = "data/ssl_embedding.json"
#: Network prefix in the weights file per variant.
PREFIX = {False: "agnostic.", True: "aware."}


FILES = ShippedWeights(WEIGHTS_ENV, SHIPPED_WEIGHTS, SHIPPED_CARD)
shipped_weights_path = FILES.shipped_path
shipped_card = FILES.shipped_card
resolve_weights_path = FILES.resolve


@cache
def _cached(path: str, mtime_ns: int, aware: bool) -> ConvNet:
    try:
        with np.load(path, allow_pickle=False) as data:
            params = {k: data[k] for k in data.files}
    except (OSError, ValueError) as exc:
        raise ConvNetError(f"ssl weights file {path} is not a readable .npz: {exc}") from None
    net = check_net(params, PREFIX[aware])
    if bool(net.meta.get("aware", aware)) != aware:
        raise ConvNetError(
            f"ssl weights: network {PREFIX[aware]!r} was trained for the other variant"
        )
    return net


def get_net(aware: bool, weights: str | os.PathLike[str] | None = None) -> ConvNet:
    """Load (once per file version) and validate one network of the weights file.

    Raises:
        RepresentationError: the file is missing or does not fit the architecture.
    """
    path = resolve_weights_path(weights)
    try:
        return _cached(str(path), path.stat().st_mtime_ns, aware)
    except FileNotFoundError:
        raise RepresentationError(
            f"ssl embedding weights {path} not found; pass another file or set {WEIGHTS_ENV}"
        ) from None
    except ConvNetError as exc:
        raise RepresentationError(str(exc)) from None


def batch_inputs(batch: SimulationBatch, *, aware: bool, net: ConvNet | None = None) -> np.ndarray:
    """The time-sliced captures of a batch's trajectories: ``(B, C, G, G) float32``.

    ``net`` (default: the shipped one of the variant) sets the slice count and grid.
    """
    from swarmatlas.render.motion import GRID, SLICES, motion_captures

    if batch.trajectories is None:
        raise RepresentationError(
            "this representation needs trajectories: simulate with trajectory=True"
        )
    slices = int(net.meta.get("slices", SLICES)) if net is not None else SLICES
    grid = net.grid if net is not None else GRID
    trajs = list(batch.trajectories)
    if aware:
        m = 2 if net is None else net_types(net)
        top = max((int(np.max(t.types)) for t in trajs if np.size(t.types)), default=0)
        if top >= m:
            raise RepresentationError(
                f"this ssl-aware network was trained for {m} types; the batch has type index "
                f"{top}: retrain it for the model (swarmatlas train ssl --model NAME)"
            )
        if m != 2:  # the paper's two types stay on render.motion's kernel (same bytes)
            from swarmatlas.representations.typed_motion import typed_motion_captures

            return typed_motion_captures(trajs, n_types=m, slices=slices, grid=grid)
    return motion_captures(trajs, aware=aware, slices=slices, grid=grid)


def net_types(net: ConvNet) -> int:
    """The number of types M an ssl-aware network's input holds (``M K`` channels of K slices);
    1 for an agnostic network (every agent in one channel set)."""
    slices = int(net.meta.get("slices", 8))
    if not bool(net.meta.get("aware", False)):
        return 1
    return max(1, net.in_channels // max(1, slices))


@dataclass(frozen=True)
class SslRepresentation:
    """A self-supervised embedding; ``type_aware`` picks the per-type network."""

    name: str
    dim: int
    type_aware: bool
    weights_path: str | None = None
    requires: frozenset[str] = field(default=frozenset({"trajectory"}))

    def net(self) -> ConvNet:
        return get_net(self.type_aware, self.weights_path)

    def embed_inputs(self, inputs: np.ndarray) -> np.ndarray:
        """Time-sliced captures ``(B, C, 25, 25)`` -> ``(B, dim) float64``."""
        try:
            out = forward(self.net(), inputs)
        except ConvNetError as exc:
            raise RepresentationError(str(exc)) from None
        return check_vectors(self, out, out.shape[0])

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        """``(B, dim) float64`` from the batch's trajectories (captured here)."""
        return self.embed_inputs(batch_inputs(batch, aware=self.type_aware, net=self.net()))


def _build(name: str, aware: bool, weights: str | os.PathLike[str] | None) -> SslRepresentation:
    path = None if weights is None else str(weights)
    net = get_net(aware, path)
    return SslRepresentation(name, net.dim, aware, path)


def ssl(weights: str | os.PathLike[str] | None = None) -> SslRepresentation:
    """The ``ssl`` representation (type-agnostic); checks the weights load."""
    return _build("ssl", False, weights)


def ssl_aware(weights: str | os.PathLike[str] | None = None) -> SslRepresentation:
    """The ``ssl-aware`` representation (one channel set per type); checks the weights load."""
    return _build("ssl-aware", True, weights)

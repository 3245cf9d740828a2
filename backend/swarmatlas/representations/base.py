"""The behaviour-representation protocol: simulation outputs in, behaviour vectors out.

A representation maps a batch of simulation outputs (``swarmatlas.sim.simulate.SimulationBatch``)
to one behaviour vector per genome. The search code only ever sees ``name``, ``dim`` and the
``(B, dim)`` vectors, so new representations (learned embedding, ResNet18) plug in through the
registry without touching it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch

#: What a representation may ask the simulator for.
#: ``features``: the hand-crafted per-genome features (always computed by the simulator);
#: ``trajectory``: full trajectories (``simulate_batch(..., trajectory=True)``);
#: ``capture``: the 50x50 "timeless" image, which is made from the trajectory, so it implies
#: ``trajectory``.
REQUIREMENTS: frozenset[str] = frozenset({"features", "trajectory", "capture"})


class RepresentationError(ValueError):
    """Unknown representation name, a bad registration, or a batch a representation cannot use."""


@runtime_checkable
class Representation(Protocol):
    """A behaviour representation.

    Attributes:
        name: registry key, e.g. ``"handcrafted-aware"``; also used in JSON and the CLI.
        dim: length D of every behaviour vector it returns.
        type_aware: True when the vector distinguishes type A from type B.
        requires: a subset of :data:`REQUIREMENTS`: the simulation outputs ``embed`` reads.
    """

    @property
    def name(self) -> str: ...

    @property
    def dim(self) -> int: ...

    @property
    def type_aware(self) -> bool: ...

    @property
    def requires(self) -> frozenset[str]: ...

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        """Behaviour vectors of a batch of B simulations: ``(B, dim) float64``, finite.

        Row b depends only on simulation b of the batch (never on the rest of the batch), so
        splitting a batch across workers does not change any vector.
        """
        ...


def needs_trajectory(rep: Representation) -> bool:
    """Whether ``rep`` needs ``simulate_batch(..., trajectory=True)``."""
    return bool(rep.requires & {"trajectory", "capture"})


def check_vectors(rep: Representation, vectors: np.ndarray, batch_size: int) -> np.ndarray:
    """Return ``vectors`` as ``(batch_size, rep.dim) float64`` or raise RepresentationError."""
    out = np.ascontiguousarray(vectors, dtype=np.float64)
    if out.shape != (batch_size, rep.dim):
        raise RepresentationError(
            f"representation {rep.name!r} returned shape {out.shape}, "
            f"expected ({batch_size}, {rep.dim})"
        )
    if not np.all(np.isfinite(out)):
        raise RepresentationError(f"representation {rep.name!r} returned NaN or infinite values")
    return out

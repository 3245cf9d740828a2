"""Hand-crafted behaviour features of Brown et al. (spec §6), read off the simulator's batch.

The simulator computes the features itself (mean of the last 100 ticks); these representations
only select the right block:

- ``handcrafted``: the 5 whole-swarm features
  [speed, angular momentum, radial variance, scatter, group rotation];
- ``handcrafted-aware``: the 15 type-aware features [A(5), B(5), all(5)].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from swarmatlas.representations.base import RepresentationError, check_vectors

if TYPE_CHECKING:
    from swarmatlas.sim.simulate import SimulationBatch


@dataclass(frozen=True)
class HandcraftedRepresentation:
    """Select the agnostic ``(B, 5)`` or type-aware ``(B, 15)`` feature block of a batch."""

    name: str
    dim: int
    type_aware: bool
    requires: frozenset[str] = frozenset({"features"})

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        """``(B, dim) float64`` copy of the batch's features."""
        block = batch.aware if self.type_aware else batch.agnostic
        if block is None:
            raise RepresentationError(f"the simulation batch has no features for {self.name!r}")
        block = np.asarray(block)
        return check_vectors(self, block.copy(), block.shape[0])


HANDCRAFTED = HandcraftedRepresentation(name="handcrafted", dim=5, type_aware=False)
HANDCRAFTED_AWARE = HandcraftedRepresentation(name="handcrafted-aware", dim=15, type_aware=True)

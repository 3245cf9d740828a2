"""Hand-crafted behaviour features of Brown et al. (spec §6), read off the simulator's batch.

The simulator computes the features itself (mean of the last 100 ticks); these representations
only select the right block:

- ``handcrafted``: the 5 whole-swarm features
  [speed, angular momentum, radial variance, scatter, group rotation];
- ``handcrafted-aware``: the type-aware features, 5 per type then 5 of the whole swarm:
  ``5 (M + 1)`` numbers for a model of M types (the paper's 15 [A(5), B(5), all(5)]).

The whole-swarm block is always the last 5 columns of ``batch.aware``, whatever its width.
:func:`aware_for` gives the ``handcrafted-aware`` of a model's width.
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
    """Select the agnostic ``(B, 5)`` or type-aware ``(B, 5 (M + 1))`` feature block."""

    name: str
    dim: int
    type_aware: bool
    requires: frozenset[str] = frozenset({"features"})

    def embed(self, batch: SimulationBatch) -> np.ndarray:
        """``(B, dim) float64`` copy of the batch's features."""
        if batch.aware is None:
            raise RepresentationError(f"the simulation batch has no features for {self.name!r}")
        aware = np.asarray(batch.aware)
        block = aware if self.type_aware else aware[:, -5:]
        if block.ndim != 2 or block.shape[1] != self.dim:
            raise RepresentationError(
                f"{self.name!r} of this width takes {self.dim} features, the batch has "
                f"{block.shape[-1]}: build it for the batch's model (get_representation(..., "
                "model=))"
            )
        return check_vectors(self, block.copy(), block.shape[0])


HANDCRAFTED = HandcraftedRepresentation(name="handcrafted", dim=5, type_aware=False)
HANDCRAFTED_AWARE = HandcraftedRepresentation(name="handcrafted-aware", dim=15, type_aware=True)


def aware_for(n_types: int) -> HandcraftedRepresentation:
    """``handcrafted-aware`` for a model of ``n_types`` types: ``5 (M + 1)`` features (the
    registered one, of the paper's width 15, for M = 2)."""
    if n_types == 2:
        return HANDCRAFTED_AWARE
    return HandcraftedRepresentation(
        name="handcrafted-aware", dim=5 * (n_types + 1), type_aware=True
    )

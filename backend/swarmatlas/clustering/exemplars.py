"""``guided``: Guided discovery's way of choosing exemplars, applied to an archive with no person.

Not one of the paper's three methods (they stay as they are): an extra method for the automated
sweep (issue 18). The archive's vectors are standardised (each dimension to zero mean and unit
spread, as a session's scale does) and :func:`swarmatlas.learning.guided.choose_round` picks
``k`` of them with nothing seen and no interest model: typical members of dense regions, each far
from the earlier picks. The picks are the representatives (``medoids``); every archive member
belongs to the cluster of its nearest pick, so sizes say how much of the archive each stands for.
"""

from __future__ import annotations

import numpy as np

from swarmatlas.clustering.base import Clustering, canonical_labels, check_vectors

GUIDED = "guided"
#: Methods beyond the paper's three that the sweep may run (never by default).
EXTRA_METHODS: tuple[str, ...] = (GUIDED,)


def guided_clustering(vectors: np.ndarray, k: int, *, seed: int = 0) -> Clustering:
    """``k`` exemplars of ``vectors (n, D)`` and the nearest-exemplar partition.

    Raises:
        ClusterError: malformed vectors or ``k`` outside ``[2, n]``.
    """
    from swarmatlas.learning.guided import choose_round
    from swarmatlas.learning.suggest import Scale, pairwise

    x = check_vectors(vectors, k)
    z = Scale.of(x).apply(x)
    picks = np.array(
        [p.index for p in choose_round(z, np.empty((0, z.shape[1])), n=int(k), seed=seed)],
        dtype=np.int64,
    )
    nearest = np.empty(len(z), dtype=np.int64)
    for a in range(0, len(z), 4096):  # bounded memory
        nearest[a : a + 4096] = pairwise(z[a : a + 4096], z[picks]).argmin(axis=1)
    nearest[picks] = np.arange(len(picks))  # a pick is in its own cluster, even with a twin
    labels, mapping = canonical_labels(nearest)
    medoids = np.empty(len(picks), dtype=np.int64)
    medoids[mapping[np.arange(len(picks))]] = picks
    return Clustering(GUIDED, int(k), seed, labels, medoids)

"""``cluster`` an archive into k behaviours (``clustering.taxonomy``), each with a medoid."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from swarmatlas.defaults import PAPER
from swarmatlas.pyapi.inputs import check_seed
from swarmatlas.pyapi.search import Archive

if TYPE_CHECKING:
    from swarmatlas.pyapi.run import Runs


@dataclass(frozen=True, eq=False)
class Clusters:
    """A partition of an archive, with one representative member (medoid) per cluster.

    Attributes:
        method: the method family (``kmedoids``, ``hierarchical``, ``spectral``, ``guided``).
        k: clusters asked for.
        labels: ``(n,) int64`` each archive member's cluster (cluster 0 holds member 0, ...).
        medoids: ``(m,) int64`` archive index of each non-empty cluster's representative,
            in cluster order: k-medoids' own medoid, else the member nearest the cluster mean.
        sizes: ``(m,) int64`` members of each of those clusters.
        archive: the clustered :class:`~swarmatlas.pyapi.search.Archive`.
    """

    method: str
    k: int
    labels: np.ndarray
    medoids: np.ndarray
    sizes: np.ndarray
    archive: Archive = field(repr=False)

    @property
    def genomes(self) -> np.ndarray:
        """``(m, 9) float64`` the medoids' genomes."""
        return self.archive.genomes[self.medoids]

    @property
    def seeds(self) -> np.ndarray:
        """``(m,) int64`` the medoids' seeds."""
        return self.archive.seeds[self.medoids]

    def runs(self) -> Runs:
        """The medoids simulated again (their seeds, the archive's steps and agents)."""
        return self.archive.runs(self.medoids)

    def _repr_html_(self) -> str:
        from swarmatlas.pyapi.html import behaviour_map_svg, cluster_colour, gif_grid

        title = f"{self.method}, k = {self.k}: the archive coloured by cluster, medoids ringed"
        svg = behaviour_map_svg(
            self.archive.vectors,
            self.labels,
            categorical=True,
            title=title,
            highlight=self.medoids.tolist(),
        )
        items = [
            (run.gif(size=140, frame_every=20), f"cluster {c} · {int(n)} members · seed {run.seed}")
            for c, (run, n) in enumerate(zip(self.runs(), self.sizes, strict=True))
        ]
        colours = [cluster_colour(int(self.labels[i])) for i in self.medoids]
        return f"<div>{svg}</div>{gif_grid(items, colours=colours)}"


def cluster(
    archive: Archive, *, k: int = PAPER.clusters, method: str = PAPER.clustering, seed: int = 0
) -> Clusters:
    """Cluster an archive's behaviour vectors and pick one representative per cluster.

    Args:
        archive: an :class:`~swarmatlas.pyapi.search.Archive` (from :func:`novelty_search`
            or :func:`random_archive`).
        k: clusters, an integer in [2, len(archive)] (the paper: 20).
        method: ``kmedoids`` (the paper), ``hierarchical``, ``spectral``, ``guided`` or an
            explicit ``<family>-<variant>`` of ``swarmatlas.clustering.ALL_METHODS``.
        seed: the clustering's seed (k-medoids' and spectral's initialisation).

    Returns:
        :class:`Clusters` (``labels (n,) int64``, ``medoids (m,) int64`` archive indices).

    Raises:
        TypeError: ``archive`` is not an Archive.
        ValueError: unknown method (the message lists them), k out of range.
    """
    from swarmatlas.clustering import taxonomy

    if not isinstance(archive, Archive):
        raise TypeError(
            f"archive must be an Archive (from novelty_search(...).run() or "
            f"random_archive(...).run()), got {type(archive).__name__}"
        )
    result, members = taxonomy(archive.raw, method, k=k, seed=check_seed(seed))
    return Clusters(
        method=result.method,
        k=int(result.k),
        labels=result.labels.astype(np.int64),
        medoids=np.array([m.representative.index for m in members], dtype=np.int64),
        sizes=np.array([m.representative.size for m in members], dtype=np.int64),
        archive=archive,
    )

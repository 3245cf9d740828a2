"""The Python API (``import swarmatlas as sa``): runs, archives, clusters and taxonomies.

``swarmatlas/__init__.py`` re-exports these names lazily, so ``import swarmatlas`` loads none of
numpy, numba or the store until one of them is used.
"""

from swarmatlas.pyapi.clusters import Clusters, cluster
from swarmatlas.pyapi.inputs import behaviour, behaviours
from swarmatlas.pyapi.robust import robustness_report
from swarmatlas.pyapi.run import FEATURE_NAMES, Run, Runs, simulate, simulate_many
from swarmatlas.pyapi.search import Archive, Generation, Search, novelty_search, random_archive
from swarmatlas.pyapi.taxonomy import Taxonomy, TaxonomyRecord, open_taxonomy

__all__ = [
    "FEATURE_NAMES",
    "Archive",
    "Clusters",
    "Generation",
    "Run",
    "Runs",
    "Search",
    "Taxonomy",
    "TaxonomyRecord",
    "behaviour",
    "behaviours",
    "cluster",
    "novelty_search",
    "open_taxonomy",
    "random_archive",
    "robustness_report",
    "simulate",
    "simulate_many",
]

"""SwarmAtlas: discover the emergent behaviours of heterogeneous computation-free swarms.

The Python API, for notebooks and scripts (see ``docs/python-api.md``)::

    import swarmatlas as sa
    run = sa.simulate("Snake", seed=0)          # a Run; shows as its animation in Jupyter
    archive = sa.novelty_search(population=20, generations=3, steps=300).run()
    clusters = sa.cluster(archive, k=5)
    report = sa.robustness_report("Snake")      # seeds x sizes x noise x gains x delay

The names below are imported on first use, so ``import swarmatlas`` stays cheap (no numpy,
numba, torch or pandas until something needs them).
"""

from __future__ import annotations

# typing costs more to import than the rest of this module: mypy honours this name as well
TYPE_CHECKING = False

__version__ = "0.1.0"

#: The public surface: name -> the module of :mod:`swarmatlas.pyapi` defining it.
_API = {
    "FEATURE_NAMES": "run",
    "Archive": "search",
    "Clusters": "clusters",
    "Generation": "search",
    "Run": "run",
    "Runs": "run",
    "Search": "search",
    "Taxonomy": "taxonomy",
    "TaxonomyRecord": "taxonomy",
    "behaviour": "inputs",
    "behaviours": "inputs",
    "cluster": "clusters",
    "novelty_search": "search",
    "open_taxonomy": "taxonomy",
    "random_archive": "search",
    "robustness_report": "robust",
    "simulate": "run",
    "simulate_many": "run",
}
__all__ = ["__version__", *sorted(_API)]

if TYPE_CHECKING:
    from typing import Any

    from swarmatlas.pyapi import (  # noqa: F401
        FEATURE_NAMES,
        Archive,
        Clusters,
        Generation,
        Run,
        Runs,
        Search,
        Taxonomy,
        TaxonomyRecord,
        behaviour,
        behaviours,
        cluster,
        novelty_search,
        open_taxonomy,
        random_archive,
        robustness_report,
        simulate,
        simulate_many,
    )


def __getattr__(name: str) -> Any:
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'swarmatlas' has no attribute {name!r}")
    from importlib import import_module

    value = getattr(import_module(f"swarmatlas.pyapi.{module}"), name)
    globals()[name] = value  # the next access is a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_API})

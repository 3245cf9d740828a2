"""Discovery engines: novelty search (ask/tell), random archives, HIL-Rand, Swarm Chemistry."""

from swarmatlas.search.archive import Archive, ArchiveEntry, ArchiveError
from swarmatlas.search.chemistry import ChemistryError, ChemistryNode, ChemistryTree, SelectionError
from swarmatlas.search.novelty import (
    ConfigError,
    GenerationReport,
    NoveltyConfig,
    NoveltySearch,
    SearchError,
)
from swarmatlas.search.random_archive import (
    RandomSearch,
    build_random_archive,
    hil_rand_sequence,
    random_samples,
)

__all__ = [
    "Archive",
    "ArchiveEntry",
    "ArchiveError",
    "ChemistryError",
    "ChemistryNode",
    "ChemistryTree",
    "ConfigError",
    "GenerationReport",
    "NoveltyConfig",
    "NoveltySearch",
    "RandomSearch",
    "SearchError",
    "SelectionError",
    "build_random_archive",
    "hil_rand_sequence",
    "random_samples",
]

"""The paper's defaults, defined once.

Every module that needs one of these numbers (the genome's run size, novelty search, the
session modes, the API's request schemas and, through ``GET /api/options``, the browser's start
forms) reads it from :data:`PAPER`; none writes the number again. This module imports nothing of
SwarmAtlas, so anything may import it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperDefaults:
    """The settings of Mattson, Clark and Brown's experiments (see the reference spec)."""

    #: agents in a swarm and ticks per run (spec §4.2, §1)
    n_agents: int = 24
    steps: int = 1200
    #: novelty search (spec §7 and the decisions table)
    population: int = 100
    generations: int = 50
    novelty_k: int = 14
    crossover_rate: float = 0.7
    mutation_rate: float = 0.15
    tournament_size: int = 10
    tournament_p: float = 0.9
    #: behaviours shown per HIL-NS generation (the 3 most novel)
    top: int = 3
    #: HIL-Rand: uniform random genomes shown, and how many a page shows
    hil_rand_samples: int = 150
    page_size: int = 8
    #: Swarm Chemistry: tiles a generation
    chemistry_tiles: int = 8
    #: the random archive of the automated baseline, and its clustering
    random_samples: int = 5000
    clusters: int = 20
    clustering: str = "kmedoids"
    #: the behaviour representation every search uses unless told otherwise
    representation: str = "handcrafted-aware"


PAPER = PaperDefaults()

"""The bounds of a Guided session's options (the model is ``mode_options.GuidedOptions``) and
the fixed schedule its rounds follow.

A Guided session explores a pool of ``pool_size`` swarms in blocks of ``block`` (rounded down to
whole blocks), alternating a seeded random reservoir and a novelty search; round ``r`` chooses
among exactly the first :func:`blocks_for_round` blocks, whatever the machine's speed, so the
same seed and actions give the same rounds. The schedule asks for one block before the first
round and two more per round: a person looks at a round for seconds, in which the workers
explore several blocks, so a round rarely waits.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from swarmatlas.sessions.fields import JsonNumber

#: The representation a Guided session explores in unless told otherwise.
DEFAULT_GUIDED_REPRESENTATION = "ssl-aware"
#: Blocks explored before the first round, and more for each round after it.
FIRST_BLOCKS = 1
BLOCKS_PER_ROUND = 2

#: How a round is chosen: ``typical`` (:func:`~swarmatlas.learning.guided.choose_round`, the
#: default; rows stored before the option existed were chosen so) or ``coverage``
#: (:func:`~swarmatlas.learning.guided_cover.cover_round`). "More like this" always uses
#: ``choose_round``'s focus path.
Chooser = Literal["coverage", "typical"]

TILES = (1, 64)
POOL_SIZE = (100, 100_000)
BLOCK = (10, 1000)  # a novelty generation holds at most 1000
ROUNDS = (1, 500)


Number = JsonNumber
Tiles = Annotated[int, Field(ge=TILES[0], le=TILES[1], description="tiles a round shows"), Number]
PoolSize = Annotated[
    int,
    Field(
        ge=POOL_SIZE[0],
        le=POOL_SIZE[1],
        description="swarms explored in the background (rounded down to whole blocks)",
    ),
    Number,
]
Block = Annotated[
    int,
    Field(ge=BLOCK[0], le=BLOCK[1], description="swarms per exploration block (each is stored)"),
    Number,
]
Rounds = Annotated[
    int, Field(ge=ROUNDS[0], le=ROUNDS[1], description="rounds the session may show"), Number
]


def total_blocks(pool_size: int, block: int) -> int:
    """Blocks of the whole pool (at least one)."""
    return max(1, pool_size // block)


def blocks_for_round(round_index: int, total: int) -> int:
    """How many blocks round ``round_index`` (0-based) chooses among: 1, 3, 5, ... up to
    ``total``."""
    return min(total, FIRST_BLOCKS + BLOCKS_PER_ROUND * round_index)

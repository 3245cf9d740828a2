"""The bounds of a Guided session's options (the model is ``mode_options.GuidedOptions``) and
the fixed schedule its rounds follow.

A Guided session explores a pool of ``pool_size`` swarms in blocks of ``block`` (rounded down to
whole blocks), alternating a seeded random reservoir and a novelty search; round ``r`` chooses
among exactly the first :func:`blocks_for_round` blocks, whatever the machine's speed, so the
same seed and actions give the same rounds. The schedule asks for one block before the first
round and ``blocks_per_round`` more for each round after it (one by default: the workers explore a
block of 500 in under a second here, so the round a person asks for is chosen and rendered while
they look; two, the schedule of sessions stored before the option existed, made a round wait for
exploration at a quick person's pace). Exploration does not stop at the schedule: it runs on in
the background to the whole pool, which later rounds choose among.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from swarmatlas.sessions.fields import JsonNumber

#: The representation a Guided session explores in unless told otherwise.
DEFAULT_GUIDED_REPRESENTATION = "ssl-aware"
#: Blocks explored before the first round, and more for each round after it.
FIRST_BLOCKS = 1
BLOCKS_PER_ROUND = 1
#: What a session stored before ``blocks_per_round`` existed was made with (it replays so).
LEGACY_BLOCKS_PER_ROUND = 2

#: How a round is chosen: ``typical`` (:func:`~swarmatlas.learning.guided.choose_round`, the
#: default; rows stored before the option existed were chosen so) or ``coverage``
#: (:func:`~swarmatlas.learning.guided_cover.cover_round`). "More like this" always uses
#: ``choose_round``'s focus path.
Chooser = Literal["coverage", "typical"]

TILES = (1, 64)
POOL_SIZE = (100, 100_000)
BLOCK = (10, 1000)  # a novelty generation holds at most 1000
ROUNDS = (1, 500)
PER_ROUND = (1, 20)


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
BlocksPerRound = Annotated[
    int,
    Field(
        ge=PER_ROUND[0],
        le=PER_ROUND[1],
        description="exploration blocks each round adds to what it chooses among (round r "
        "chooses among the first 1 + r x this): 1 keeps a round immediate at a person's pace; "
        "more makes a round choose among more of the pool and wait for it to be explored",
    ),
    Number,
]


def total_blocks(pool_size: int, block: int) -> int:
    """Blocks of the whole pool (at least one)."""
    return max(1, pool_size // block)


def blocks_for_round(round_index: int, total: int, per_round: int = BLOCKS_PER_ROUND) -> int:
    """How many blocks round ``round_index`` (0-based) chooses among: ``1 + per_round * r`` up
    to ``total`` (1, 2, 3, ... by default)."""
    return min(total, FIRST_BLOCKS + per_round * round_index)

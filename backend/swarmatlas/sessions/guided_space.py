"""The space a Guided round is chosen in: the session's own scale and the person's labels.

Guided sees only what it explored and what the person did (issue 18's rule: never the gallery,
its genomes or its features). So its vectors are standardised by the mean and spread of the
session's first explored block (the random reservoir's first ``block`` swarms: a pure function
of the seed), not by the gallery's runs as the other modes' label suggestions are. Once the
taxonomy holds labels to learn from (2 labels with 2 discoveries each), the metric learned from
them (``Knowledge.metric`` in this scale: NCA blended with the identity, cached per labels'
version and scale) maps the standardised vectors. The space is captured in the round's spec,
so a restart replays it.
"""

from __future__ import annotations

import asyncio

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.learning import Scale
from swarmatlas.sessions.knowledge import Knowledge
from swarmatlas.sessions.learned import Space


def pool_scale(first_block: np.ndarray) -> Scale:
    """The session's scale: the mean and spread of its first explored block ``(B, D)``."""
    return Scale.of(np.asarray(first_block, dtype=np.float64))


async def guided_space(
    knowledge: Knowledge,
    *,
    taxonomy_id: int,
    representation: str,
    seed: int,
    first_block: np.ndarray,
    model: CapabilityModel = PAPER_MODEL,
) -> Space:
    """The space of the next round. Under a model other than the paper's: the raw vectors (the
    taxonomy's labelled examples are vectors of the paper's runs)."""
    if not model.is_paper:
        return Space()
    scale = pool_scale(first_block)
    await knowledge.refresh(taxonomy_id, representation)
    metric = await asyncio.to_thread(
        knowledge.metric, taxonomy_id, representation, seed=seed, scale=scale
    )
    return Space(scale, metric)

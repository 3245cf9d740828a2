"""The space a Guided round is chosen in: the session's own scale and the person's labels.

Guided sees only what it explored and what the person did (issue 18's rule: never the gallery,
its genomes or its features). So its vectors are standardised by the mean and spread of the
session's first explored block (the random reservoir's first ``block`` swarms: a pure function
of the seed), not by the gallery's runs as the other modes' label suggestions are. Once the
taxonomy holds labels to learn from (2 labels with 2 discoveries each), the metric learned from
them (:func:`swarmatlas.learning.metric.fit_metric`, NCA blended with the identity) maps the
standardised vectors. The space is captured in the round's spec, so a restart replays it.
"""

from __future__ import annotations

import asyncio
import threading

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.learning import Metric, Scale
from swarmatlas.learning.metric import fit_metric
from swarmatlas.sessions.knowledge import Knowledge
from swarmatlas.sessions.learned import Space

#: Fitted metrics by (taxonomy, representation, seed, the labels' version, the scale's bytes):
#: a metric is a pure function of them, so keeping the last few changes no round.
_METRICS: dict[tuple[object, ...], Metric | None] = {}
_KEEP = 16
_LOCK = threading.Lock()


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
    examples = await knowledge.refresh(taxonomy_id, representation)
    if not examples.labels:
        return Space(scale)
    key = (
        taxonomy_id,
        representation,
        seed,
        examples.version,
        scale.mean.tobytes(),
        scale.std.tobytes(),
    )
    with _LOCK:
        known = key in _METRICS
        metric = _METRICS.get(key)
    if not known:
        metric = await asyncio.to_thread(
            fit_metric, scale.apply(examples.vectors), examples.labels, seed=seed
        )
        with _LOCK:
            if len(_METRICS) >= _KEEP:
                _METRICS.pop(next(iter(_METRICS)))
            _METRICS[key] = metric
    return Space(scale, metric)

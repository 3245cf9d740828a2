"""How a HIL-NS session uses the person's labels: the space novelty is measured in and which
members of a generation are shown (options ``learn_from_labels`` and ``show``).

With the paper's options nothing here changes anything: novelty is measured on the vectors as
they are and the 3 most novel are shown. With ``learn_from_labels``, once the taxonomy holds 2
labels with 2 discoveries each, each generation is scored in the metric learned from the labels
that exist when it is scored (recorded with the generation, so a restart replays it exactly), and
members the metric puts near a "Random" discovery are not shown. With ``show: "new-to-you"``
the shown members are chosen greedily to be novel and far from everything shown before.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.learning import Metric, Scale, boring_mask, most_novel, new_to_you
from swarmatlas.search.base import Embed
from swarmatlas.sessions.knowledge import Examples, Knowledge
from swarmatlas.sessions.vocabulary import Learning
from swarmatlas.store.taxonomies import UNINTERESTING_LABEL


@dataclass(frozen=True)
class Space:
    """Standardisation (when needed) and a learned metric (when there is one)."""

    scale: Scale | None = None
    metric: Metric | None = None

    def points(self, vectors: np.ndarray) -> np.ndarray:
        """Vectors ``(N, D)`` where distances are measured."""
        v = np.asarray(vectors, dtype=np.float64)
        if self.scale is None:
            return v
        z = self.scale.apply(v)
        return z if self.metric is None else self.metric.apply(z)

    @property
    def novelty_embed(self) -> Embed | None:
        """What novelty search measures in: the learned space, or None (the paper's)."""
        return None if self.metric is None else self.points

    def to_json(self) -> dict[str, Any] | None:
        if self.scale is None:
            return None
        return {
            "scale": {"mean": self.scale.mean.tolist(), "std": self.scale.std.tolist()},
            "metric": None if self.metric is None else self.metric.to_json(),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any] | None) -> Space:
        if not data:
            return cls()
        scale = Scale(
            mean=np.asarray(data["scale"]["mean"], dtype=np.float64),
            std=np.asarray(data["scale"]["std"], dtype=np.float64),
        )
        metric = None if data.get("metric") is None else Metric.from_json(data["metric"])
        return cls(scale, metric)


async def current_space(
    knowledge: Knowledge,
    *,
    taxonomy_id: int,
    representation: str,
    seed: int,
    learn: bool,
    show: str,
    model: CapabilityModel = PAPER_MODEL,
) -> tuple[Space, Examples | None]:
    """The space of the next generation (and the labelled examples it came from). Under a
    model other than the paper's the raw vectors: the gallery's scale and the taxonomy's
    labelled examples are vectors of the paper's runs."""
    if (not learn and show == "most-novel") or not model.is_paper:
        return Space(), None
    scale, _ = await knowledge.prior(representation)
    if not learn:
        return Space(scale), None
    examples = await knowledge.refresh(taxonomy_id, representation)
    metric = await asyncio.to_thread(knowledge.metric, taxonomy_id, representation, seed=seed)
    return Space(scale, metric), examples


def choose(
    *,
    show: str,
    top: int,
    novelty: np.ndarray,
    vectors: np.ndarray,
    space: Space,
    seen: np.ndarray,
    examples: Examples | None,
) -> tuple[np.ndarray, int]:
    """Positions of the members to show, and how many of the ``top`` most novel were hidden
    for looking like "Random" discoveries."""
    points = space.points(vectors)
    allowed: np.ndarray | None = None
    hidden = 0
    if examples is not None and examples.labels:
        is_random = np.array(
            [label.lower() == UNINTERESTING_LABEL.lower() for label in examples.labels]
        )
        boring = boring_mask(points, space.points(examples.vectors), is_random)
        if boring.any():
            allowed = ~boring
            hidden = int(boring[most_novel(novelty, top)].sum())
    if show == "new-to-you":
        seen_points = space.points(seen) if len(seen) else np.zeros((0, points.shape[1]))
        return new_to_you(points, novelty, seen_points, top, allowed=allowed), hidden
    return most_novel(novelty, top, allowed=allowed), hidden


def learning_state(space: Space, hidden: int) -> Learning:
    """What the session screen says about the metric in use."""
    metric = space.metric
    if metric is None:
        return Learning(metric="paper", labels=0, discoveries=0, weight=0.0, hidden=hidden)
    return Learning(
        metric="nca",
        labels=metric.labels,
        discoveries=metric.examples,
        weight=round(metric.weight, 4),
        hidden=hidden,
    )

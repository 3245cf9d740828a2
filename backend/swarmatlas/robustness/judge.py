"""Whether a run still shows the discovery's behaviour: the taxonomy's own label model decides.

The judge is the nearest-label classifier that makes the label suggestions
(:func:`swarmatlas.learning.fit_label_model` on the taxonomy's labelled discoveries, in the
discovery's representation, standardised by the gallery's scale, as
:mod:`swarmatlas.sessions.knowledge` builds it in ``"own"`` mode). A run keeps the behaviour
when the model's most probable label for it is the discovery's label.

A classifier needs two labels to tell one from another. With fewer, the report says so and
falls back to a stated rule (``rule = "distance"``): a run keeps the behaviour when, in the
same standardised space, it is nearer the discovery's own nominal run than half the typical
gap between neighbouring gallery behaviours (the median, over the gallery's runs, of the
distance to the nearest run of another behaviour): the midpoint at which a classifier of two
neighbouring behaviours would change its mind.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from swarmatlas.learning import LabelModel, Scale, fit_label_model, pairwise

Rule = Literal["classifier", "distance"]


@dataclass(frozen=True)
class Judge:
    """Decides, for behaviour vectors, whether each still shows the discovery's behaviour.

    Attributes:
        rule: ``"classifier"`` (the taxonomy's label model) or ``"distance"`` (the fallback).
        label: the behaviour a run must keep (the discovery's label, or the model's label of
            the nominal run when the discovery has none; "" under the distance rule then).
        reason: a sentence saying which rule decides and why.
        threshold: the fallback's distance (standardised units), None for the classifier.
    """

    rule: Rule
    label: str
    reason: str
    scale: Scale
    model: LabelModel | None
    nominal: np.ndarray  # (D,) the discovery's own run, raw
    threshold: float | None

    def same(self, vectors: np.ndarray) -> np.ndarray:
        """``(R,) bool`` for behaviour vectors ``(R, D)``."""
        v = np.atleast_2d(np.asarray(vectors, dtype=np.float64))
        if self.model is not None:
            top = np.argmax(self.model.probabilities(v), axis=1)
            return np.asarray([self.model.labels[j] == self.label for j in top], dtype=bool)
        d = pairwise(self.scale.apply(v), self.scale.apply(self.nominal[None, :]))[:, 0]
        assert self.threshold is not None
        return np.asarray(d <= self.threshold, dtype=bool)

    def to_json(self) -> dict[str, object]:
        labels = [] if self.model is None else list(self.model.labels)
        return {
            "rule": self.rule,
            "label": self.label,
            "reason": self.reason,
            "labels": labels,
            "threshold": self.threshold,
        }


def gallery_gap(scale: Scale, vectors: np.ndarray, labels: Sequence[str]) -> float:
    """Half the median distance from a gallery run ``(N, D)`` to the nearest run of another
    behaviour, in the scaled space (the fallback's threshold)."""
    z = scale.apply(vectors)
    d = pairwise(z, z)
    names = np.asarray(labels)
    d[names[:, None] == names[None, :]] = np.inf
    return 0.5 * float(np.median(d.min(axis=1)))


def make_judge(
    *,
    scale: Scale,
    vectors: np.ndarray,
    labels: Sequence[str],
    nominal: np.ndarray,
    label: str | None,
    gap: float,
) -> Judge:
    """The judge of a discovery.

    Args:
        scale: the representation's gallery scale.
        vectors: ``(M, D)`` the taxonomy's labelled discoveries (the discovery among them when
            it has a label); labels: their ``M`` labels.
        nominal: ``(D,)`` the discovery's own run; label: its label ("" or None: none).
        gap: the fallback's threshold (:func:`gallery_gap`).
    """
    nominal = np.asarray(nominal, dtype=np.float64).reshape(-1)
    distinct = list(dict.fromkeys(labels))
    if len(distinct) >= 2:
        model = fit_label_model(vectors, list(labels), scale=scale)
        if label and label in distinct:
            reason = f"the taxonomy's label model ({len(distinct)} labels) names the run {label!r}"
            return Judge("classifier", label, reason, scale, model, nominal, None)
        guess = model.labels[int(np.argmax(model.probabilities(nominal[None, :])[0]))]
        reason = (
            f"the discovery has no label the taxonomy's model knows; the model names its own run "
            f"{guess!r}, and a run keeps the behaviour when the model names it {guess!r} too"
        )
        return Judge("classifier", guess, reason, scale, model, nominal, None)
    reason = (
        f"the taxonomy has {len(distinct)} label{'s' if len(distinct) != 1 else ''}: its label "
        "model needs at least 2 to tell behaviours apart, so a run keeps the behaviour when it "
        f"is within {gap:.3f} (half the typical gap between neighbouring gallery behaviours, "
        "standardised) of the discovery's own run"
    )
    # (an unlabelled discovery keeps "" as its label: the distance rule needs none)
    return Judge("distance", label or "", reason, scale, None, nominal, gap)

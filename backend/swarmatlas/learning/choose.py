"""Which behaviours of a generation to show: the most novel, or the most novel new to the person.

All inputs are points in one space (standardised vectors, maybe mapped by a learned metric).
"""

from __future__ import annotations

import numpy as np

from swarmatlas.learning.suggest import pairwise, typical_distance


def most_novel(novelty: np.ndarray, top: int, *, allowed: np.ndarray | None = None) -> np.ndarray:
    """Positions of the ``top`` highest novelties among ``allowed``, highest first (ties: the
    lower position). Nothing allowed: the single most novel of all."""
    nov = np.asarray(novelty, dtype=np.float64)
    order = np.argsort(-nov, kind="stable")
    if allowed is not None:
        kept = order[np.asarray(allowed, dtype=bool)[order]]
        order = kept if kept.size else order[:1]
    return order[:top].astype(np.int64)


def new_to_you(
    points: np.ndarray,
    novelty: np.ndarray,
    seen: np.ndarray,
    top: int,
    *,
    allowed: np.ndarray | None = None,
) -> np.ndarray:
    """Greedily the ``top`` members that are novel and far from what the person has seen.

    Args:
        points: ``(P, D)`` the generation's members.
        novelty: ``(P,)`` their novelty against the archive.
        seen: ``(S, D)`` what this person was shown or saved before (may be empty).
        allowed: ``(P,)`` which members may be shown (default all).

    Each pick maximises ``novelty / median(novelty) * (1 - exp(-d / d0))``, ``d`` the distance
    to the nearest seen point or earlier pick and ``d0`` the larger of the generation's typical
    nearest-neighbour distance and its members' median distance to what was seen; the picks
    join ``seen``. Ties go to the lower position.
    """
    p = np.asarray(points, dtype=np.float64)
    nov = np.asarray(novelty, dtype=np.float64)
    ok = np.ones(len(nov), dtype=bool) if allowed is None else np.asarray(allowed, dtype=bool)
    if not ok.any():
        ok = np.zeros(len(nov), dtype=bool)
        ok[int(np.argmax(nov))] = True
    scale = float(np.median(nov[nov > 0])) if (nov > 0).any() else 1.0
    nearest = (
        pairwise(p, np.asarray(seen, dtype=np.float64)).min(axis=1)
        if len(seen)
        else np.full(len(nov), np.inf)
    )
    # the distance scale: the generation's own spacing, or (larger, once something was seen) how
    # far its members typically are from what was seen, so that being nearer than most to what
    # the person saw costs something even when the whole generation has moved on
    d0 = typical_distance(p)
    near_seen = nearest[ok & np.isfinite(nearest)]
    if near_seen.size:
        d0 = max(d0, float(np.median(near_seen)))
    picks: list[int] = []
    for _ in range(min(top, int(ok.sum()))):
        gain = (nov / scale) * (1.0 - np.exp(-nearest / d0))
        gain[~ok] = -np.inf
        gain[picks] = -np.inf
        i = int(np.argmax(gain))  # argmax takes the first (lowest) of ties
        picks.append(i)
        nearest = np.minimum(nearest, pairwise(p, p[i : i + 1])[:, 0])
    return np.asarray(picks, dtype=np.int64)


def boring_mask(points: np.ndarray, labelled: np.ndarray, is_random: np.ndarray) -> np.ndarray:
    """``(P,)`` True for members whose nearest labelled example is a "Random" one, no farther
    than the labelled examples' typical nearest-neighbour distance: what the person called
    uninteresting. All False when no example is labelled Random."""
    lab = np.asarray(labelled, dtype=np.float64)
    rnd = np.asarray(is_random, dtype=bool)
    if lab.shape[0] == 0 or not rnd.any():
        return np.zeros(len(points), dtype=bool)
    d = pairwise(np.asarray(points, dtype=np.float64), lab)
    nearest = d.argmin(axis=1)
    radius = typical_distance(lab)
    return rnd[nearest] & (d[np.arange(len(points)), nearest] <= radius)

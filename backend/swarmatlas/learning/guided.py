"""Guided discovery: which explored swarms to show a person next, and why.

Pure (numpy and scikit-learn only). Every input is a point in one space: behaviour vectors
standardised by the session's scale and, once the person has labels, mapped by the metric learned
from them. The session (``sessions/guided.py``) owns the pool of explored swarms and what the
person did; this module only chooses and explains.

- :func:`fit_interest` trains the interest model: what the person saved (a real label) against
  what they passed over or marked "Random".
- :func:`choose_round` picks ``n`` members of the pool: typical members of dense regions (not
  extremes) far from everything the person has seen, weighted by the interest model; with a
  ``focus`` ("more like this") it picks near the focus instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarmatlas.learning.suggest import pairwise, typical_distance

#: Why a tile is shown: the centre of a region far from everything the person has seen.
REASON_UNEXPLORED = "unexplored"
#: Near a behaviour the person saved and asked more of ("more like this").
REASON_NEAR_SAVED = "near-saved"
#: The interest model rates it more likely than most to interest this person.
REASON_INTEREST = "interest"
REASONS: tuple[str, ...] = (REASON_UNEXPLORED, REASON_NEAR_SAVED, REASON_INTEREST)

#: Neighbours that define a member's local density.
DENSITY_NEIGHBOURS = 10
#: At most this many pool members are scored for density at once (a seeded subsample beyond).
DENSITY_SAMPLE = 4000


@dataclass(frozen=True)
class Pick:
    """One chosen pool member: its row, why it is shown (one of :data:`REASONS`), a sentence
    for the person, and the score it won with."""

    index: int
    reason: str
    detail: str
    score: float


@dataclass(frozen=True)
class InterestModel:
    """Logistic regression on points: ``predict(points (P, D)) -> (P,)`` in (0, 1)."""

    coef: np.ndarray  # (D,)
    intercept: float

    def predict(self, points: np.ndarray) -> np.ndarray:
        z = np.asarray(points, dtype=np.float64) @ self.coef + self.intercept
        return 1.0 / (1.0 + np.exp(-np.clip(z, -30.0, 30.0)))


def fit_interest(points: np.ndarray, interesting: np.ndarray, *, seed: int) -> InterestModel | None:
    """Fit the interest model on what the person judged.

    Args:
        points: ``(N, D)`` the judged swarms.
        interesting: ``(N,)`` bool, True for a save with a real label.
        seed: the fit's seed (the solver is deterministic; kept for the contract).

    Returns None until both kinds were seen (nothing to learn from one kind).
    """
    from sklearn.linear_model import LogisticRegression

    y = np.asarray(interesting, dtype=bool)
    if y.all() or not y.any():
        return None
    model = LogisticRegression(C=1.0, class_weight="balanced", random_state=seed, max_iter=500)
    model.fit(np.asarray(points, dtype=np.float64), y)
    return InterestModel(model.coef_[0].astype(np.float64), float(model.intercept_[0]))


def local_density(points: np.ndarray, *, seed: int) -> np.ndarray:
    """``(P,)`` density of each point in (0, 1]: its mean distance to its
    :data:`DENSITY_NEIGHBOURS` nearest neighbours (among a seeded subsample of at most
    :data:`DENSITY_SAMPLE` points), inverted and divided by the largest."""
    from sklearn.neighbors import NearestNeighbors

    p = np.asarray(points, dtype=np.float64)
    if len(p) <= 1:
        return np.ones(len(p))
    ref = p
    if len(p) > DENSITY_SAMPLE:
        rows = np.random.default_rng([seed, 71]).choice(len(p), DENSITY_SAMPLE, replace=False)
        ref = p[np.sort(rows)]
    k = min(DENSITY_NEIGHBOURS + 1, len(ref))
    dist, _ = NearestNeighbors(n_neighbors=k).fit(ref).kneighbors(p)
    mean = dist[:, 1:].mean(axis=1) if k > 1 else dist[:, 0]
    inv = 1.0 / (mean + 1e-12)
    return inv / inv.max()


def choose_round(
    points: np.ndarray,
    seen: np.ndarray,
    *,
    n: int = 8,
    interest: np.ndarray | None = None,
    focus: np.ndarray | None = None,
    allowed: np.ndarray | None = None,
    seed: int = 0,
) -> list[Pick]:
    """Greedily ``n`` pool members to show next.

    Args:
        points: ``(P, D)`` the explored pool.
        seen: ``(S, D)`` everything the person was shown, saved or marked (may be empty).
        n: how many to pick.
        interest: ``(P,)`` the interest model's probabilities, or None (no model yet).
        focus: ``(F, D)`` points to look near ("more like this"), or None.
        allowed: ``(P,)`` bool, which members may be picked (default all).
        seed: the seed of the density subsample.

    Each pick maximises ``density * (1 - exp(-d / d0)) * weight``: ``d`` the distance to the
    nearest seen point or earlier pick, ``d0`` the pool's typical nearest-neighbour distance,
    ``weight`` the interest probability (0.5 without a model); with a focus, ``density`` is
    replaced by ``exp(-f / d0)``, ``f`` the distance to the nearest focus point. Ties go to the
    lower row. Fewer than ``n`` allowed members: all of them.
    """
    p = np.asarray(points, dtype=np.float64)
    ok = np.ones(len(p), dtype=bool) if allowed is None else np.asarray(allowed, dtype=bool).copy()
    if not ok.any() or n <= 0:
        return []
    d0 = typical_distance(p[np.flatnonzero(ok)[:2000]])
    seen_pts = np.asarray(seen, dtype=np.float64).reshape(-1, p.shape[1])
    nearest = pairwise(p, seen_pts).min(axis=1) if len(seen_pts) else np.full(len(p), np.inf)
    weight = np.full(len(p), 0.5) if interest is None else np.asarray(interest, dtype=np.float64)
    if focus is not None and len(focus):
        f = pairwise(p, np.asarray(focus, dtype=np.float64)).min(axis=1)
        base, reason = np.exp(-f / d0), REASON_NEAR_SAVED
    else:
        base, reason = local_density(p, seed=seed), REASON_UNEXPLORED
    picks: list[Pick] = []
    for _ in range(min(n, int(ok.sum()))):
        far = 1.0 - np.exp(-nearest / d0)
        score = np.where(ok, base * far * weight, -np.inf)
        i = int(np.argmax(score))
        why = reason
        if interest is not None and reason == REASON_UNEXPLORED and weight[i] > 0.5:
            why = REASON_INTEREST
        picks.append(Pick(i, why, _detail(why, nearest[i], d0, weight[i]), float(score[i])))
        ok[i] = False
        nearest = np.minimum(nearest, np.linalg.norm(p - p[i], axis=1))
    return picks


def _detail(reason: str, nearest: float, d0: float, weight: float) -> str:
    far = "nothing seen yet" if not np.isfinite(nearest) else f"{nearest / d0:.1f}x spacing away"
    if reason == REASON_NEAR_SAVED:
        return f"near a behaviour you saved; {far} from what you have seen"
    if reason == REASON_INTEREST:
        return f"the interest model rates it {weight:.0%}; {far} from what you have seen"
    return f"the centre of a region you have not seen ({far})"

"""Guided discovery's coverage chooser: one exemplar per region of the explored pool that
nothing the person has seen covers.

Pure (numpy only). Measured offline with three simulated people (``benchmarks/
bench_guided_offline.py``), how dense ("typical") a member is barely predicts whether it shows a
nameable behaviour; covering the explored pool does: a weighted k-means of a subsample of the
pool in which everything seen is a FIXED centre and the round's ``n`` picks are the FREE ones.
A free centre then settles in a region of explored swarms nearer to it than to anything seen,
and its pick is the allowed member nearest it. The interest model's probability weights every
member, so regions like what the person passed over pull no centre.

A round costs a few matrix products of the subsample (``COVER_SAMPLE`` x D) against the seen and
the free centres, and one of the free centres against the pool: no per-pool preparation.
"""

from __future__ import annotations

import numpy as np

from swarmatlas.learning.guided import REASON_INTEREST, REASON_UNEXPLORED, Pick

#: The k-means runs on a seeded subsample of at most this many pool members.
COVER_SAMPLE = 6000
#: Lloyd iterations after the k-means++ start.
COVER_ITERS = 10
#: The interest weight is ``probability ** INTEREST_POWER`` (0: the model is ignored).
INTEREST_POWER = 1.0


def _sq_dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(A, B)`` squared distances between the rows of ``a (A, D)`` and ``b (B, D)``."""
    d = (a * a).sum(axis=1)[:, None] + (b * b).sum(axis=1)[None, :] - 2.0 * (a @ b.T)
    return np.maximum(d, 0.0)


def _nearest_sq(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(A,)`` each row of ``a``'s squared distance to the nearest row of ``b`` (inf when
    ``b`` is empty), 512 rows of ``b`` at a time."""
    out = np.full(len(a), np.inf)
    for s in range(0, len(b), 512):
        out = np.minimum(out, _sq_dist(a, b[s : s + 512]).min(axis=1))
    return out


def _seed_centres(
    y: np.ndarray, wy: np.ndarray, dfix: np.ndarray, n: int, rng: np.random.Generator
) -> np.ndarray:
    """k-means++ start of ``n`` free centres ``(n, D)`` given the fixed ones: row j is drawn
    with probability proportional to ``wy * cur`` (``cur`` its squared distance to the nearest
    fixed or already drawn centre, 1 where nothing is drawn yet)."""
    cur = dfix.copy()
    rows = []
    for _ in range(n):
        p = wy * np.where(np.isinf(cur), 1.0, cur)
        total = p.sum()
        if not total > 0:  # every weighted row sits on a centre: any weighted row will do
            p = wy if wy.sum() > 0 else np.ones(len(y))
            total = p.sum()
        j = int(rng.choice(len(y), p=p / total))
        rows.append(j)
        cur = np.minimum(cur, _sq_dist(y, y[j : j + 1])[:, 0])
    return y[rows].copy()


def _lloyd(
    y: np.ndarray, wy: np.ndarray, dfix: np.ndarray, centres: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """:data:`COVER_ITERS` Lloyd iterations of the free ``centres (n, D)``; rows nearer a fixed
    centre than any free one are assigned to none. Returns the centres and each row's free
    centre ``(Y,)`` (-1: a fixed one). A centre with no (weighted) rows stays where it is."""
    c = centres.copy()
    owner = np.full(len(y), -1, dtype=np.int64)
    for it in range(COVER_ITERS + 1):
        d = _sq_dist(y, c)
        nearest = d.argmin(axis=1)
        mine = d[np.arange(len(y)), nearest] < dfix
        owner = np.where(mine, nearest, -1)
        if it == COVER_ITERS:
            break
        for k in range(len(c)):
            rows = owner == k
            mass = wy[rows].sum()
            if mass > 0:
                c[k] = (y[rows] * wy[rows, None]).sum(axis=0) / mass
    return c, owner


def cover_round(
    points: np.ndarray,
    seen: np.ndarray,
    *,
    n: int,
    rng: np.random.Generator,
    weight: np.ndarray | None = None,
    allowed: np.ndarray | None = None,
) -> list[Pick]:
    """``n`` pool members covering the regions of ``points`` that nothing seen covers.

    Args:
        points: ``(P, D)`` the explored pool, in the session's space.
        seen: ``(S, D)`` everything the person was shown, saved or marked (may be empty).
        n: how many to pick (fewer allowed members: all of them).
        rng: the round's generator (the subsample and the k-means++ draws).
        weight: ``(P,)`` the interest model's probabilities (None: every member 1); used as
            ``weight ** INTEREST_POWER``.
        allowed: ``(P,)`` bool, which members may be picked (default all).

    Returns the picks in the order of their centres; ``score`` is the region's weighted mass
    (its rows' weights, scaled from the subsample to the pool), ``reason``
    :data:`REASON_INTEREST` when the pick's interest probability is above 0.5 (there is a
    model), else :data:`REASON_UNEXPLORED`.
    """
    p = np.asarray(points, dtype=np.float64)
    ok = np.ones(len(p), dtype=bool) if allowed is None else np.asarray(allowed, dtype=bool).copy()
    n = min(int(n), int(ok.sum()))
    if n <= 0:
        return []
    prob = None if weight is None else np.asarray(weight, dtype=np.float64)
    w = np.ones(len(p)) if prob is None else np.maximum(prob, 0.0) ** INTEREST_POWER
    sample = rng.choice(len(p), min(COVER_SAMPLE, len(p)), replace=False)
    y, wy = p[sample], w[sample]
    fixed = np.asarray(seen, dtype=np.float64).reshape(-1, p.shape[1])
    dfix = _nearest_sq(y, fixed)
    centres, owner = _lloyd(y, wy, dfix, _seed_centres(y, wy, dfix, n, rng))
    to_pool = len(p) / len(y)
    picks: list[Pick] = []
    d = _sq_dist(centres, p)
    for k in range(n):
        row = np.where(ok, d[k], np.inf)
        i = int(np.argmin(row))
        ok[i] = False
        rows = owner == k
        size = float(rows.sum()) * to_pool
        mass = float(wy[rows].sum()) * to_pool
        why = REASON_INTEREST if prob is not None and prob[i] > 0.5 else REASON_UNEXPLORED
        rate = None if prob is None else float(prob[i])
        picks.append(Pick(i, why, _detail(why, size, size / len(p), rate), mass))
    return picks


def _detail(reason: str, size: float, share: float, rate: float | None) -> str:
    """A sentence for the person about the pick's region (``rate``: the interest model's
    probability of the pick, None without a model)."""
    text = (
        f"the centre of a region you have not seen: about {size:,.0f} explored swarms "
        f"({share:.1%} of the pool), none near anything you were shown"
    )
    if reason == REASON_INTEREST and rate is not None:
        text += f"; the interest model rates it {rate:.0%}"
    return text
